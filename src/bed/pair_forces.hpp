#pragma once
// Force evaluation of the bed: one pass over the owners of the half list,
// each pair evaluated once (foundation evaluator, i = owner = lower id),
//   F_i += F_ij,  τ_i += τ_i,ij        (owner: summed locally, added once)
//   F_j −= F_ij,  τ_j += τ_j,ij        (partner: added in place)
// Threads never write the same particle at once and every sum has an order
// fixed by the list alone, whatever the thread count: the owners are taken
// band by band (CellGrid::slabs(), bands ≥ 2 r_c thick in y, an even
// number): first all even bands in parallel, then all odd ones, each band
// by one thread in index order. A particle's partners lie in its own or one
// neighbouring band, so within a phase only one thread touches it. No
// atomics, no per-thread copies (docs/bed.md, "Determinism").
//
// The caller initialises F (gravity) and τ (zero) before the pass — the
// kick-drift pass does it (verlet_step.hpp) — and walls are added by the
// owner loop, floor then lid, before the particle's pairs.
#include "bed/bed_state.hpp"
#include "bed/cell_grid.hpp"
#include "bed/neighbor_list.hpp"
#include "bed/periodic_box.hpp"
#include "bed/wall_forces.hpp"
#include "physics/contact_params.hpp"

namespace impactdem::bed {

struct ForceField {
  ContactParams contact;
  PeriodicBox box;
  Vec3 gravity = Vec3(0.0, 0.0, -9.8);
  bool gravity_on = false;
  bool floor_on = true;
  bool lid_on = false;  // lid at z = box.height
};

// F_i = m_i g (gravity on) or 0, τ_i = 0: the start of every force sum.
void reset_forces(BedState& s, const ForceField& field, int threads);

// Adds walls and contacts to F, τ (after reset_forces). dt_spring is the
// Δt by which the tangential springs advance (0 at the start of a phase).
void compute_forces(BedState& s, NeighborList& list, const CellGrid& grid, const ForceField& field,
                    double dt_spring, int threads);

}  // namespace impactdem::bed
