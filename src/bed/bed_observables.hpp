#pragma once
// Whole-bed observables at a step boundary. Sums are taken over fixed blocks
// of particles (each block summed in index order, the block sums in block
// order), so they are bitwise the same for any thread count.
#include <cstdint>
#include <vector>

#include "engine/bed_state.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/pair_forces.hpp"
#include "physics/contact_history.hpp"

namespace impactdem::bed {

struct BedObservables {
  double kinetic_translational = 0.0;  // Σ ½ m v² [J]
  double kinetic_rotational = 0.0;     // Σ ½ I ω² [J]
  double potential = 0.0;              // Σ −m g·x, g of the scene even while gravity is off [J]
  double elastic = 0.0;                // Σ ½(1−γ_n) k_n ξ_n² + ½ k_s |ξ_s|² (grains and walls) [J]
  std::int64_t contacts = 0;           // grain–grain contacts
  std::int64_t wall_contacts = 0;      // grain–floor and grain–lid contacts
  double max_overlap = 0.0;            // largest ξ_n of any contact [m]
  double max_speed = 0.0;              // largest |v| [m/s]
  double kinetic() const { return kinetic_translational + kinetic_rotational; }
};

BedObservables observe(const BedState& s, const NeighborList& list, const ForceField& field,
                       const Vec3& gravity, int threads);

// The elastic energy of one contact of overlap ξ_n > 0 with the field's law
// [J] (the law unit's normal and tangential stored energies; the paper's
// ½(1−γ_n) k_n ξ_n² + ½ k_s |ξ_s|²): the pair's m* and R*, its spring ξ_s and
// largest overlap ξ_m (0 where the law keeps none). For contacts outside the
// grains' list: the projectile's (runs/impact_guards.cpp).
double contact_stored_energy(const ForceField& field, const PairScale& scale, double overlap, const Vec3& spring,
                             double max_overlap);

// Contacts per particle (grain–grain and wall), by index.
std::vector<std::int32_t> contact_counts(const BedState& s, const NeighborList& list);

// FNV-1a 64 of the full dynamic state in id order: x, v, ω, F, τ, x_ref, radii,
// wall springs and flags, and the contact history (owner id, partner id, ξ_s).
std::uint64_t state_hash(const BedState& s, const NeighborList& list);


}  // namespace impactdem::bed
