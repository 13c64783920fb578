#pragma once
// Finishing particles in the fused pass (engine/fused_pass.hpp): what a
// particle's step needs once its slots are evaluated — its force sum
// (ParticleForceSum), the closing kick and, when the pass drifts, the next
// step's opening kick and drift (KickDrift). The
// loop is compiled twice: for the baseline, and with
// __attribute__((target("avx512f"))) for CPUs that have it, where a slot's
// 64-byte record is added as one 512-bit vector instead of four 128-bit
// ones (the sums are half of the finish's instructions, and the finish is
// bound by its instruction count: docs/performance.md, "The fused pass"). Lane by lane
// the additions are the same, in the same order, so both give the same
// bits. Everything else the loop calls is inlined into each version or is
// the baseline's own out-of-line code (the rare wall contact): no code
// compiled for AVX-512 can be reached from elsewhere.
#include "engine/pair_forces.hpp"
#include "engine/verlet_step.hpp"

namespace impactdem::bed {

// Finishes particles from..to−1 (or which[from..to−1] when `which` is not
// null): force sum and closing kick, then with `drift` the opening kick and
// drift of the next step, folding the drifts into e.
using FinishParticles = void (*)(const ParticleForceSum& force_sum, const KickDrift& kick_drift, bool drift,
                                 const Index* which, Index from, Index to, DriftExtremes& e);

// The widest version this CPU runs.
FinishParticles finish_particles_for_this_cpu();

}  // namespace impactdem::bed
