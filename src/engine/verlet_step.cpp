#include "engine/verlet_step.hpp"

#include <algorithm>
#include <cmath>

#include "engine/thread_share.hpp"

namespace impactdem::bed {

DriftResult drift_result(double max_d2, int bad, double lowest, double highest) {
  DriftResult r;
  r.max_displacement2 = max_d2;
  r.finite = !bad && std::isfinite(max_d2);
  r.lowest = lowest;
  r.highest = highest;
  return r;
}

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
  return drift_result(max_d2, bad, lowest, highest);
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
  return drift_result(max_d2, bad, lowest, highest);
}

}  // namespace impactdem::bed
