#pragma once
// The LAMMPS input deck of an impact scene (`export-lammps --deck`;
// docs/validation.md "Same law, two engines"): it reads the data file of
// lammps_data() — grains of type 1, the projectile of type 2 — and runs the
// scene's law, floor, gravity, integrator and Δt for [impact] steps:
//
//   pair_style granular, pair_coeff I J hooke k_n η_n0(IJ) damping mass_velocity
//     tangential linear_history k_t x_γt μ    (LAMMPS `pair granular`, per its docs)
//   fix wall/gran granular … zplane 0 NULL     (the floor, one fix per type: η_n0 of m* = m)
//   fix gravity, fix nve/sphere (velocity Verlet), timestep Δt
//   dump: id x y z every `dump_every` steps; thermo: the projectile's z
//
// η_n0 = c/m* = 2ζ√(k_n/m*) with ζ of the restitution (physics/law_spring_dashpot.hpp):
// LAMMPS's mass_velocity damping is η_n0 m*, the dashpot c of the law for
// that pair's m* — exact for one grain mass. The paper law (model = "paper")
// has the project's own styles (lammps/src, docs/lammps.md), for a LAMMPS
// built with them:
//   pair_style impactdem/paper k_n k_s γ_n μ, pair_coeff * *
//   fix wall/impactdem/paper k_n k_s γ_n μ zplane 0 NULL
// Another model is refused by name.
#include <cstdint>
#include <string>

#include "scene/scene.hpp"

namespace impactdem {

struct LammpsDeckInputs {
  std::string data_file;        // as the deck's read_data names it
  double grain_mass = 0.0;      // [kg]
  double projectile_mass = 0.0; // [kg]
  std::int64_t projectile_id = 0;  // its atom id in the data file
  std::int64_t steps = 0;
  std::int64_t dump_every = 0;  // 0: no dump
  std::string dump_file = "dump.atoms";
};

// Throws std::invalid_argument for a scene whose law has no LAMMPS twin.
std::string lammps_impact_deck(const Scene& scene, const LammpsDeckInputs& in);

}  // namespace impactdem
