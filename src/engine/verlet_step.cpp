#include "engine/verlet_step.hpp"

#include <algorithm>
#include <cmath>

#include "engine/thread_share.hpp"

namespace impactdem::bed {
namespace {

// v += Δt/(2m) F,  ω += Δt/(2I) τ
inline void kick_one(BedState& s, Index i) {
  s.v[i] += s.kick_v[i] * s.f[i];
  s.w[i] += s.kick_w[i] * s.t[i];
}

// x += Δt v; F, τ start over; returns |x − x_ref|²
inline double drift_one(BedState& s, const ForceField& field, double dt, double new_radius, Index i) {
  s.x[i] += dt * s.v[i];
  if (new_radius >= 0.0) s.radius[i] = new_radius;
  s.f[i] = field.gravity_on ? Vec3(s.mass[i] * field.gravity) : Vec3::Zero();
  s.t[i].setZero();
  return (s.x[i] - s.x_ref[i]).squaredNorm();
}

// The grain's height into the pass's extremes.
inline void reach(const BedState& s, Index i, double& lowest, double& highest) {
  const double z = s.x[i].z();
  lowest = std::min(lowest, z);
  highest = std::max(highest, z);
}

DriftResult finish(double max_d2, int bad, double lowest, double highest) {
  DriftResult r;
  r.max_displacement2 = max_d2;
  r.finite = !bad && std::isfinite(max_d2);
  r.lowest = lowest;
  r.highest = highest;
  return r;
}

}  // namespace

DriftResult kick_and_drift(BedState& s, const ForceField& field, double dt, double new_radius, int threads) {
  const Index n = s.size();
  double max_d2 = 0.0, lowest = 1e300, highest = -1e300;
  int bad = 0;
#pragma omp parallel num_threads(threads) reduction(max : max_d2, highest) reduction(min : lowest) reduction(| : bad)
  {
    const IndexRange mine = thread_share(n);
    for (Index i = mine.begin; i < mine.end; ++i) {
      kick_one(s, i);
      const double d2 = drift_one(s, field, dt, new_radius, i);
      // max is exact, so the reduction does not depend on the thread count
      max_d2 = std::max(max_d2, d2);
      bad |= !(d2 < 1e300);
      reach(s, i, lowest, highest);
    }
  }
  return finish(max_d2, bad, lowest, highest);
}

void sum_and_kick(BedState& s, const ParticleForceSum& forces, int threads) {
  const Index n = s.size();
#pragma omp parallel num_threads(threads)
  {
    const IndexRange mine = thread_share(n);
    for (Index i = mine.begin; i < mine.end; ++i) {
      forces.add(i);
      kick_one(s, i);
    }
  }
}

DriftResult sum_kick_kick_drift(BedState& s, const ParticleForceSum& forces, const ForceField& field, double dt,
                                double new_radius, int threads) {
  const Index n = s.size();
  double max_d2 = 0.0, lowest = 1e300, highest = -1e300;
  int bad = 0;
#pragma omp parallel num_threads(threads) reduction(max : max_d2, highest) reduction(min : lowest) reduction(| : bad)
  {
    const IndexRange mine = thread_share(n);
    for (Index i = mine.begin; i < mine.end; ++i) {
      forces.add(i);
      kick_one(s, i);  // end of step n
      kick_one(s, i);  // start of step n+1
      const double d2 = drift_one(s, field, dt, new_radius, i);
      max_d2 = std::max(max_d2, d2);
      bad |= !(d2 < 1e300);
      reach(s, i, lowest, highest);
    }
  }
  return finish(max_d2, bad, lowest, highest);
}

}  // namespace impactdem::bed
