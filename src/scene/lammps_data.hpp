#pragma once
// A LAMMPS data file of atom_style sphere in SI units: the input of
// `[bed] from_lammps`, read and checked with the scene (docs/bed.md "A bed
// from LAMMPS"). The header's "N atoms", "K atom types" and the box lines
// "lo hi xlo xhi" (y, z alike), then
//   Atoms # sphere     id type diameter density x y z [ix iy iz]   [m, kg/m³, m]
//   Velocities         id vx vy vz wx wy wz                        [m/s, 1/s]   (optional)
// Atom type 1 is a grain, type 2 the projectile (at most one). Comments (#)
// and blank lines are skipped; image flags are read past (a periodic
// position is the same grain in any image); other sections are refused:
// this is the format `export-lammps` writes and LAMMPS's `write_data` of an
// atom_style sphere run.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "physics/vec3.hpp"

namespace impactdem {

struct LammpsAtom {
  long id = 0;
  int type = 0;
  double diameter = 0.0;  // [m]
  double density = 0.0;   // [kg/m³]
  Vec3 x = Vec3::Zero(), v = Vec3::Zero(), w = Vec3::Zero();
};

struct LammpsData {
  double lo[3] = {0.0, 0.0, 0.0}, hi[3] = {0.0, 0.0, 0.0};  // the box [m]
  int atom_types = 0;
  std::vector<LammpsAtom> atoms;  // in increasing id
  bool has_velocities = false;
  std::uint64_t hash = 0;  // FNV-1a 64 of the file's bytes: which file made a bed (runs/bed_match.cpp)
};

// Reads and checks the file: ids unique, every atom's type in 1…K and at
// most one of type 2, diameters and densities > 0, every number finite,
// z inside [zlo, zhi], a velocity line for every atom when the section is
// there. Throws std::runtime_error naming file:line and what
// is wrong.
LammpsData read_lammps_data(const std::filesystem::path& path);

}  // namespace impactdem
