/* The paper law's pieces both styles use (impactdem docs/model.md):
   the hysteretic normal force and the Coulomb cap of the spring. SI units. */
#ifndef LMP_IMPACTDEM_PAPER_LAW_H
#define LMP_IMPACTDEM_PAPER_LAW_H

#include <cmath>

namespace LAMMPS_NS {
namespace impactdem_paper {

// F_n = k_n xi_n (1 + gamma_n sgn(dxi_n/dt)) [N], along n (from j to i);
// dxi_n/dt > 0 on approach, sgn 0 = 0
inline double normal_force(double kn, double gamma_n, double overlap, double overlap_rate)
{
  const double sgn = overlap_rate > 0.0 ? 1.0 : (overlap_rate < 0.0 ? -1.0 : 0.0);
  return kn * overlap * (1.0 + gamma_n * sgn);
}

// F_s = -k_s xi_s, cut to mu |F_n| with the spring (when it may change);
// n components (3 for a pair, 2 on the floor's plane)
inline void capped_spring_force(double ks, double mu, double fn, double *spring, double *fs, int n, bool advance)
{
  double fs2 = 0.0;
  for (int d = 0; d < n; ++d) {
    fs[d] = -ks * spring[d];
    fs2 += fs[d] * fs[d];
  }
  const double cap = mu * std::fabs(fn);
  if (fs2 <= cap * cap) return;
  const double scale = cap / std::sqrt(fs2);
  for (int d = 0; d < n; ++d) {
    fs[d] *= scale;
    if (advance) spring[d] *= scale;
  }
}

}    // namespace impactdem_paper
}    // namespace LAMMPS_NS

#endif
