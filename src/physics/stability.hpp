#pragma once
// Critical time step of velocity Verlet (and, below, of any scheme) for the stiffest contact mode
// (docs/model.md "Stability"). Verlet on a harmonic oscillator is stable for ω Δt < 2, so
//   Δt_crit = 2/ω_max,  ω_max² = max((1+γ_n)k_n/m*, 3.5 k_s/m*)
// with m* the lightest effective mass of any contact the scene can form. The
// factor 3.5 = 1 + m*R²/I for solid spheres (I = 2/5 m R²): the tangential
// spring moves the contact point through translation and rotation together.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/contact_params.hpp"

namespace impactdem {

struct StabilityLimit {
  double omega_max;   // [1/s]
  double dt_critical; // 2/ω_max [s]
  double dt_safe;     // recommended: Δt_crit/10, ≥ 30 steps per period [s]
  std::string mode;   // "normal loading" or "tangential spring"
};

// The one refusal of an unstable Δt (few-body scenes and beds alike): the
// message names Δt, Δt_crit and a safe Δt. Set [integrator]
// allow_unstable_dt = true to run anyway.
class StabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline StabilityLimit stability_limit(const ContactParams& p, double lightest_m_eff) {
  const double w2_normal = (1.0 + p.gamma_n) * p.kn / lightest_m_eff;
  const double w2_tangential = p.mu > 0.0 ? 3.5 * p.ks / lightest_m_eff : 0.0;
  StabilityLimit s;
  s.omega_max = std::sqrt(std::max(w2_normal, w2_tangential));
  s.dt_critical = 2.0 / s.omega_max;
  s.dt_safe = 0.1 * s.dt_critical;
  s.mode = w2_tangential > w2_normal ? "tangential spring" : "normal loading";
  return s;
}

// The same for a scheme whose stability limit on x'' = −ω²x is ω Δt < K
// (docs/integrators.md: K = 2 for velocity Verlet, 2√2 for RK4, …):
//   Δt_crit = K/ω_max, Δt_safe = Δt_crit/10. K = 0 (explicit Euler, unstable
// at every Δt) gives Δt_crit = 0.
inline StabilityLimit stability_limit(const ContactParams& p, double lightest_m_eff, double k_critical) {
  StabilityLimit s = stability_limit(p, lightest_m_eff);
  s.dt_critical = k_critical / s.omega_max;
  s.dt_safe = 0.1 * s.dt_critical;
  return s;
}

}  // namespace impactdem
