#include "engine/verlet_step.hpp"

#include <algorithm>
#include <cmath>

#include "engine/thread_share.hpp"

namespace impactdem::bed {

DriftResult drift_result(const DriftExtremes& e) {
  DriftResult r;
  r.max_displacement2 = e.max_d2;
  r.finite = !e.bad && std::isfinite(e.max_d2);
  r.lowest = e.lowest;
  r.highest = e.highest;
  return r;
}

DriftResult kick_and_drift(BedState& s, const ForceField& field, double dt, double new_radius, int threads) {
  const Index n = s.size();
  DriftExtremes e;
#pragma omp parallel num_threads(threads) reduction(extremes : e)
  {
    const KickDrift kd(s, field, dt, new_radius);  // each thread's own copy (verlet_step.hpp)
    const IndexRange mine = thread_share(n);
    for (Index i = mine.begin; i < mine.end; ++i) {
      kd.kick(i);
      kd.drift(i, e);
    }
  }
  return drift_result(e);
}

void sum_and_kick(BedState& s, const ParticleForceSum& forces, int threads) {
  const Index n = s.size();
#pragma omp parallel num_threads(threads)
  {
    const ParticleForceSum sum = forces;
    const KickDrift kd = KickDrift::kicks_only(s);
    const IndexRange mine = thread_share(n);
    for (Index i = mine.begin; i < mine.end; ++i) {
      sum.add(i);
      kd.kick(i);
    }
  }
}

DriftResult sum_kick_kick_drift(BedState& s, const ParticleForceSum& forces, const ForceField& field, double dt,
                                double new_radius, int threads) {
  const Index n = s.size();
  DriftExtremes e;
#pragma omp parallel num_threads(threads) reduction(extremes : e)
  {
    const ParticleForceSum sum = forces;
    const KickDrift kd(s, field, dt, new_radius);
    const IndexRange mine = thread_share(n);
    for (Index i = mine.begin; i < mine.end; ++i) {
      const ParticleForceSum::Totals total = sum.total(i);
      kd.kick_kick_drift(i, total.force, total.torque, e);  // end of step n, start of step n+1
    }
  }
  return drift_result(e);
}

}  // namespace impactdem::bed
