#pragma once
// The bed's particle state as structure of arrays: one contiguous array per
// quantity, indexed by the particle's current *index*. Indices change when
// the engine sorts the particles spatially (cache locality); a particle's
// *id* never changes, and everything that must survive a reordering (contact
// history, output order) is keyed by id. Vector quantities are arrays of
// packed xyz triplets: the pair kernel always reads all three components of
// a partner, so one cache line per partner instead of three (docs/bed.md).
//
// Units: SI. x [m], v [m/s], w [1/s], f [N], t [N m], radius [m], mass [kg],
// inertia [kg m²].
#include <cstdint>
#include <vector>

#include "physics/vec3.hpp"

namespace impactdem::bed {

using Index = std::int32_t;  // particle index or id; beds stay below 2³¹ grains

struct BedState {
  std::vector<Index> id;            // id of the particle at each index
  std::vector<Vec3> x, v, w;        // position, velocity, angular velocity
  std::vector<Vec3> f, t;           // total force and torque of the last evaluation
  std::vector<double> radius;       // current radius (grows during the growth phase)
  std::vector<double> mass;         // from the target radius (docs/bed.md "Protocol")
  std::vector<double> inertia;      // I = (2/5) m R²
  std::vector<Vec3> x_ref;          // position at the last neighbour-list build
  // Wall contacts: one tangential spring per particle and wall, with a flag
  // that says whether the particle touched that wall at the last evaluation.
  std::vector<Vec3> floor_spring, lid_spring;
  std::vector<std::uint8_t> floor_touch, lid_touch;
  // ξ_m of each wall contact [m] (0 when not touching), only for a law that
  // keeps it (physics/contact_laws.hpp; Walton–Braun): empty otherwise.
  std::vector<double> floor_max_overlap, lid_max_overlap;
  // Derived, not state: Δt/(2m), Δt/(2I) for the half kicks; id → index.
  std::vector<double> kick_v, kick_w;
  std::vector<Index> index_of_id;

  Index size() const { return static_cast<Index>(id.size()); }
  void resize(Index n);
  // new[k] = old[order[k]] for every per-particle array; index_of_id follows.
  void permute(const std::vector<Index>& order, int threads);
  void set_time_step(double dt);
  // Moves the big arrays into buffers backed by huge pages (engine/huge_pages.hpp).
  void prefer_huge_pages();
  void update_index_of_id();
  // Heap bytes held by the arrays (capacity, not size).
  std::size_t bytes() const;
};

}  // namespace impactdem::bed
