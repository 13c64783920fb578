#pragma once
// Closed-form results of the hysteretic linear law for an isolated binary
// contact (docs/model.md "Normal force"), beside the law so tests and the validation suite use
// them. m* = m_i m_j/(m_i + m_j); against a wall m* = m_i.
#include <cmath>
#include <numbers>

#include "physics/contact_params.hpp"

namespace impactdem::closed_form {

inline double effective_mass(double mi, double mj) { return mi * mj / (mi + mj); }

// Loading and unloading angular frequencies ω± = sqrt((1±γ_n) k_n/m*) [1/s].
inline double loading_frequency(const ContactParams& p, double m_eff) {
  return std::sqrt((1.0 + p.gamma_n) * p.kn / m_eff);
}
inline double unloading_frequency(const ContactParams& p, double m_eff) {
  return std::sqrt((1.0 - p.gamma_n) * p.kn / m_eff);
}

// e = sqrt((1−γ_n)/(1+γ_n)): loading quarter-period with ω+, unloading with
// ω−, energy ½(1+γ)kξ² in and ½(1−γ)kξ² out at the same ξ_max.
inline double restitution(const ContactParams& p) {
  return std::sqrt((1.0 - p.gamma_n) / (1.0 + p.gamma_n));
}

// ξ_max = v₀ sqrt(m*/((1+γ_n) k_n)) [m]
inline double max_overlap(const ContactParams& p, double v0, double m_eff) {
  return v0 / loading_frequency(p, m_eff);
}

// T = (π/2)[sqrt(m*/((1+γ)k)) + sqrt(m*/((1−γ)k))] [s]: two quarter periods.
inline double contact_duration(const ContactParams& p, double m_eff) {
  return 0.5 * std::numbers::pi *
         (1.0 / loading_frequency(p, m_eff) + 1.0 / unloading_frequency(p, m_eff));
}

// Rest overlap band under a steady load W [N]: any ξ in
// [W/((1+γ)k_n), W/((1−γ)k_n)] is a Filippov equilibrium.
struct Band {
  double lo, hi;
};
inline Band rest_band(const ContactParams& p, double load) {
  return {load / ((1.0 + p.gamma_n) * p.kn), load / ((1.0 - p.gamma_n) * p.kn)};
}

// Restitution of an impact at speed v₀ while a steady load W presses the
// contact (a sphere bouncing on a floor: W = m g). Loading oscillates about
// c+ = W/((1+γ)k_n) at ω+, unloading about c− = W/((1−γ)k_n) at ω−:
//   ξ_max = c+ + sqrt(c+² + (v₀/ω+)²)
//   v_sep = ω− sqrt((ξ_max − c−)² − c−²)     (separation iff ξ_max > 2c−)
// e_W = v_sep/v₀ → e as W → 0. Returns 0 when the sphere does not separate.
inline double restitution_under_load(const ContactParams& p, double m_eff, double load, double v0) {
  const double c_plus = load / ((1.0 + p.gamma_n) * p.kn);
  const double c_minus = load / ((1.0 - p.gamma_n) * p.kn);
  const double v_over_w = v0 / loading_frequency(p, m_eff);
  const double xi_max = c_plus + std::sqrt(c_plus * c_plus + v_over_w * v_over_w);
  const double a = xi_max - c_minus;
  if (a <= c_minus) return 0.0;
  return unloading_frequency(p, m_eff) * std::sqrt(a * a - c_minus * c_minus) / v0;
}

// Solid sphere sliding on a floor (no spin at t=0, friction μ, gravity g):
// v(t) = v₀ − μ g t until t* = 2v₀/(7μg), then rolling at 5v₀/7.
inline double rolling_onset_time(double v0, double mu, double g) { return 2.0 * v0 / (7.0 * mu * g); }
inline double rolling_speed(double v0) { return 5.0 * v0 / 7.0; }

// Roll-off: a sphere (K = I/(m r²) = 2/5) released from rest at θ₀ from the
// top of a fixed sphere rolls without slipping until the normal force
// vanishes. Energy, m g (R + r)(cos θ₀ − cos θ) = ½ m v²(1 + K), and N = 0,
// m g cos θ = m v²/(R + r), give cos θ_s = 2 cos θ₀/(3 + K), for any R/r.
inline double roll_off_separation_angle(double theta0) { return std::acos(2.0 * std::cos(theta0) / 3.4); }

// Oblique impact of a solid sphere (no initial spin) on a wall in gross
// sliding (rigid-body Coulomb): tangential impulse J_t = μ(1+e) m v_n, so
//   v_t' = v_t − μ(1+e) v_n,   ω' R = (5/2) μ (1+e) v_n.
// Gross sliding holds while v_t > (7/2) μ (1+e) v_n.
inline double sliding_impact_tangential_speed(const ContactParams& p, double vt, double vn) {
  return vt - p.mu * (1.0 + restitution(p)) * vn;
}
inline double sliding_impact_spin_times_radius(const ContactParams& p, double vn) {
  return 2.5 * p.mu * (1.0 + restitution(p)) * vn;
}
inline double gross_sliding_threshold(const ContactParams& p) {
  return 3.5 * p.mu * (1.0 + restitution(p));
}

}  // namespace impactdem::closed_form
