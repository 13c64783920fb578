#pragma once
// A bed as a LAMMPS data file (atom_style sphere, units si), the input of
// the peer benchmark (/work/shared/bench) and of `[bed] from_lammps`
// (scene/lammps_data.hpp): header with the atom count, the atom types (1:
// grains; 2: the projectile, when there is one), the box (periodic x and y
// over [0, L); z from the floor to well above the highest grain), then
// "Atoms # sphere" with one line per grain "id type diameter density x y z"
// (ids 1-based, in impactdem id order; the projectile last) and "Velocities"
// with "id vx vy vz wx wy wz". Positions are wrapped into the box, and every
// number is printed with 17 significant digits, so it reads back bit for bit.
#include <string>

#include "engine/bed_state.hpp"
#include "engine/periodic_box.hpp"
#include "engine/projectile.hpp"

namespace impactdem::bed {

// `density` [kg/m³] of every grain (LAMMPS derives the mass from it); the
// projectile, when given, as atom type 2 of `projectile_density` [kg/m³]
// (the scene's, so that its mass reads back to the same bits).
std::string lammps_data(const BedState& s, const PeriodicBox& box, double density, const std::string& title,
                        const Projectile* projectile = nullptr, double projectile_density = 0.0);

// z of the data file's upper box face: 1.25 × (highest grain top) + 10 R,
// room for grains that jump (a fixed LAMMPS boundary drops atoms beyond it).
double lammps_box_top(const BedState& s);

}  // namespace impactdem::bed
