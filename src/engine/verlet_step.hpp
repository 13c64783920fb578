#pragma once
// The per-particle parts of the velocity-Verlet step (the project's scheme,
// the same as the few-body path):
//   kick   v += Δt/2 · F/m,  ω += Δt/2 · τ/I     (as v += [Δt/(2m)] F)
//   drift  x += Δt v
// After its opening kick a particle's F and τ are free, so the drift pass
// also starts the next force sum (F = m g or 0, τ = 0; pair_forces.hpp).
//
// The closing passes start with the particle's force sum (walls and pair
// slots, ParticleForceSum): once a particle's F is complete nothing else
// waits for it, so its closing kick — and, unless a sample falls between,
// the next step's opening kick and drift — follow in the same pass. The
// fused and the split forms run the same expressions in the same order, so
// they give the same bits (tests/unit_bed_determinism.cpp checks it).
#include <algorithm>

#include "engine/bed_state.hpp"
#include "engine/pair_forces.hpp"

namespace impactdem::bed {

struct DriftResult {
  double max_displacement2 = 0.0;  // max |x − x_ref|² [m²]
  bool finite = true;              // no NaN/Inf in the positions
  // The lowest and highest centre after the drift, for the per-step wall
  // overlap guard (bed_engine.cpp): they bound every floor overlap R − z and
  // lid overlap z + R − H from above, at two instructions a grain on values
  // already in registers. (min/max are exact: thread-count independent.)
  double lowest = 1e300;    // min z [m]
  double highest = -1e300;  // max z [m]
};

// One particle's half kick: v += Δt/(2m) F,  ω += Δt/(2I) τ
inline void kick_one(BedState& s, Index i) {
  s.v[i] += s.kick_v[i] * s.f[i];
  s.w[i] += s.kick_w[i] * s.t[i];
}

// One particle's drift x += Δt v (and radius, if ≥ 0); F, τ start over;
// returns |x − x_ref|²
inline double drift_one(BedState& s, const ForceField& field, double dt, double new_radius, Index i) {
  s.x[i] += dt * s.v[i];
  if (new_radius >= 0.0) s.radius[i] = new_radius;
  s.f[i] = field.gravity_on ? Vec3(s.mass[i] * field.gravity) : Vec3::Zero();
  s.t[i].setZero();
  return (s.x[i] - s.x_ref[i]).squaredNorm();
}

// One particle's height into a pass's extremes (DriftResult::lowest, highest).
inline void reach(const BedState& s, Index i, double& lowest, double& highest) {
  const double z = s.x[i].z();
  lowest = std::min(lowest, z);
  highest = std::max(highest, z);
}

// The result of a drift pass from its reductions.
DriftResult drift_result(double max_d2, int bad, double lowest, double highest);

// Opening half kick and drift, then F, τ reset for the next force sum;
// `new_radius` ≥ 0 sets every radius (growth).
DriftResult kick_and_drift(BedState& s, const ForceField& field, double dt, double new_radius, int threads);

// Force sum (of the pair pass's results into s, engine/pair_forces.hpp), then
// the closing half kick of the step.
void sum_and_kick(BedState& s, const ParticleForceSum& forces, int threads);
// Force sum, closing kick, opening kick and drift (and the reset) in one pass.
DriftResult sum_kick_kick_drift(BedState& s, const ParticleForceSum& forces, const ForceField& field, double dt,
                                double new_radius, int threads);

}  // namespace impactdem::bed
