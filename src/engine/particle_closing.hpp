#pragma once
// The closing of particles in the fused pass (engine/fused_pass.hpp): per
// particle its force sum (ParticleForceSum), the closing kick and — when the
// pass drifts — the next step's opening kick and drift (KickDrift). The
// loop is compiled twice: for the baseline, and with
// __attribute__((target("avx512f"))) for CPUs that have it, where a slot's
// 64-byte record is added as one 512-bit vector instead of four 128-bit
// ones (the sums are half of the closing's instructions, and the closing is
// bound by its instruction count: docs/performance.md, "The fused pass").
// Lane by lane the additions are the same, in the same order, so both give
// the same bits. Everything else the loop calls is inlined into each
// version or is the baseline's own out-of-line code (the rare wall
// contact): no code compiled for AVX-512 can be reached from elsewhere.
#include "engine/pair_forces.hpp"
#include "engine/verlet_step.hpp"

namespace impactdem::bed {

// Closes particles from..to−1 (or which[from..to−1] when `which` is not
// null), folding their drifts into e.
using CloseParticles = void (*)(const ParticleForceSum& sum, const KickDrift& kd, bool drift, const Index* which,
                                Index from, Index to, DriftExtremes& e);

// The widest version this CPU runs.
CloseParticles particle_closer();

}  // namespace impactdem::bed
