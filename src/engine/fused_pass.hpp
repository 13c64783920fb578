#pragma once
// The pair pass and the rest of a step in one sweep (docs/performance.md):
// each thread evaluates the slots of its particles chunk by chunk (kernel,
// engine/pair_kernel.hpp) and *finishes* every particle —
// force sum, closing kick, and unless it is the last step of advance() the
// next opening kick and drift (verlet_step.hpp) — as soon as every slot that
// touches it has been evaluated, while those slots' results and the
// particle's own state are still in cache, instead of one pass over all
// slots and then one over all particles.
//
// A particle may be finished once the slots that read its x, v, ω, R or
// hold its forces are all evaluated: finishing moves it to the next step,
// and a later slot would read the wrong state. Those slots are its row — the
// pairs stored with it, partners of higher index — and slots in the rows of
// lower-index particles (neighbor_list.hpp), so the thread finishes each
// particle right after evaluating its row, while the slots of its
// lower-index neighbours (within about one cell layer in memory,
// cell_grid.cpp) are still in cache. The particles at the head of a
// thread's range share slots with the tail of the range below (the rows
// of its last max_span particles): each thread evaluates that tail first
// and flags it (release/acquire), and the thread above finishes its head as
// soon as every lower tail is flagged, early in its own sweep — instead of
// after the barrier, which would leave the lower thread idle while the upper
// one finishes a whole cell layer (docs/performance.md, "The fused pass").
// Only a particle whose row runs into the next thread's slots, and
// particle 0 (the padding's self-pairs), wait for the barrier that ends
// the sweep.
//
// The finishing itself is particle_finish.hpp's (a baseline and an AVX-512
// version of the same loop), called for runs of particles.
//
// Every particle is finished by the same expressions as the two-pass form
// (evaluate_pairs, then sum_and_kick or sum_kick_kick_drift) from the same
// slot results and state, so the bits are the same for any chunk size,
// thread count and team split (tests/unit_fused_pass.cpp); only the
// moment each particle is finished differs. The split is thread_share's
// equal counts, or a TeamBalance's (team_balance.hpp), which follows the
// threads' busy times.
#include "engine/neighbor_list.hpp"
#include "engine/pair_forces.hpp"
#include "engine/pair_kernel.hpp"
#include "engine/team_balance.hpp"
#include "engine/verlet_step.hpp"

namespace impactdem::bed {

// How the pass finishes each particle after its force sum.
struct ParticleFinish {
  bool drift = true;                     // false: the closing kick only
  double dt = 0.0;                       // of the drift [s]
  double new_radius = kRadiiUnchanged;   // ≥ 0: the drift sets every radius (growth)

  // The closing kick only, F and τ kept: the last step of advance().
  static ParticleFinish kick_only() { return {false, 0.0, kRadiiUnchanged}; }
  // The closing kick, then the next step's opening kick and drift over dt.
  static ParticleFinish kicks_and_drift(double dt, double new_radius = kRadiiUnchanged) {
    return {true, dt, new_radius};
  }
};

// How the pass runs: the kernel and the springs' Δt, the particles' finish,
// and the threads' split.
struct FusedPassSettings {
  PairKernel kernel = nullptr;
  double dt_spring = 0.0;  // Δt_spring [s] (0 at the start of a phase)
  ParticleFinish finish;
  int threads = 1;
  Index chunk = 512;  // particles per kernel call
  // the threads' split of the particles, adjusted from the pass's timing
  // (null: equal counts)
  TeamBalance* balance = nullptr;
};

struct FusedResult {
  DriftResult drift;            // of the drift, when finish.drift (else the defaults)
  double deepest_overlap = 0.0; // largest grain–grain ξ_n of the slots evaluated [m] (max: exact)
};

// Evaluates every slot of `list` into `out` (resized to it) and finishes
// every particle, as `settings` say. F and τ must hold what comes before the
// pair sums (m g or 0, projectile reactions).
FusedResult fused_pass(BedState& s, NeighborList& list, const ForceField& field, PairForces& out,
                       const FusedPassSettings& settings);

}  // namespace impactdem::bed
