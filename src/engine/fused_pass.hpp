#pragma once
// The pair pass and the closing pass of a step in one sweep
// (docs/performance.md, "The fused pass"): each thread evaluates the slots
// of its particles chunk by chunk (kernel, engine/pair_kernel.hpp) and
// closes every particle — force sum, closing kick, and unless it is the
// last step of advance() the next opening kick and drift (verlet_step.hpp)
// — as soon as every slot that touches it has been evaluated, while those
// slots' results and the particle's own state are still in cache, instead
// of one pass over all slots and then one over all particles.
//
// A particle may be closed once the slots that read its x, v, ω, R or
// hold its forces are all evaluated: closing moves it to the next step, and
// a later slot would read the wrong state. Those slots are its row — the
// pairs stored with it, partners of higher index — and slots in the rows of
// lower-index particles (neighbor_list.hpp), so the thread closes each
// particle right after evaluating its row, while the slots of its
// lower-index neighbours (within about one cell layer in memory,
// cell_grid.cpp) are still in cache. The particles at the head of a
// thread's range share slots with the tail of the range below (the rows
// of its last max_span particles): each thread evaluates that tail first
// and flags it (release/acquire), and the thread above closes its head as
// soon as every lower tail is flagged, early in its own sweep, so the lower
// thread does not sit idle at the barrier while the upper one closes a
// whole cell layer (at 20k grains, a tenth of a thread's particles).
// Only a particle whose row runs into the next thread's slots, and
// particle 0 (the padding's self-pairs), wait for the barrier that ends
// the sweep.
//
// The closing itself is particle_closing.hpp's (a baseline and an AVX-512
// version of the same loop), called for runs of particles.
//
// Every particle is closed by the same expressions as the two-pass form
// (evaluate_pairs, then sum_and_kick or sum_kick_kick_drift) from the same
// slot results and state, so the bits are the same for any chunk size,
// thread count and team split (tests/unit_fused_pass.cpp); only the
// moment each particle is closed differs. The split is thread_share's
// equal counts, or a TeamBalance's (team_balance.hpp), which follows the
// threads' busy times.
#include "engine/neighbor_list.hpp"
#include "engine/pair_forces.hpp"
#include "engine/pair_kernel.hpp"
#include "engine/team_balance.hpp"
#include "engine/verlet_step.hpp"

namespace impactdem::bed {

struct FusedClosing {
  bool drift = true;          // false: closing kick only (the last step of advance())
  double dt = 0.0;            // [s]
  double new_radius = -1.0;   // ≥ 0: the drift sets every radius (growth)
};

struct FusedResult {
  DriftResult drift;            // of the drift, when closing.drift (else the defaults)
  double deepest_overlap = 0.0; // largest grain–grain ξ_n of the slots evaluated [m] (max: exact)
};

// Evaluates every slot of `list` into `out` (resized to it) with Δt_spring
// = dt_spring, and closes every particle as `closing` says. F and τ must
// hold what comes before the pair sums (m g or 0, projectile reactions).
// `chunk`: particles per kernel call. `balance`: the threads' split of the
// particles, adjusted from the pass's timing (null: equal counts).
FusedResult fused_pass(BedState& s, NeighborList& list, const ForceField& field, double dt_spring, PairKernel kernel,
                       PairForces& out, const FusedClosing& closing, int threads, Index chunk = 512,
                       TeamBalance* balance = nullptr);

}  // namespace impactdem::bed
