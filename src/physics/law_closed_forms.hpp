#pragma once
// Closed-form results of an isolated binary contact (no gravity, head-on)
// for the laws of the family (docs/model.md "Contact laws"); the paper law's
// are physics/closed_forms.hpp. m* = m_i m_j/(m_i + m_j) (wall: m_i),
// R* = R_i R_j/(R_i + R_j) (wall: R_i), v₀ the approach speed [m/s]. The
// contact time is that of the overlap, from ξ_n = 0 to ξ_n = 0 again.
#include <cmath>
#include <numbers>

#include "physics/contact_laws.hpp"

namespace impactdem::closed_form {

// Spring–dashpot: the damped oscillator ξ'' + 2ζω₀ξ' + ω₀²ξ = 0 from ξ = 0,
// ξ' = v₀, until ξ = 0 again (attraction kept):
//   ω₀ = √(k_n/m*), ω_d = ω₀√(1 − ζ²), T = π/ω_d, e = exp(−ζω₀T)
//   ξ_max at t_m = atan2(√(1 − ζ²), ζ)/ω_d:  ξ_max = (v₀/ω_d) e^{−ζω₀t_m} sin(ω_d t_m)
namespace spring_dashpot {
inline double natural_frequency(const SpringDashpotParams& p, double m_eff) { return std::sqrt(p.kn / m_eff); }
inline double damped_frequency(const SpringDashpotParams& p, double m_eff) {
  const double z = damping_ratio_of_restitution(p.restitution);
  return natural_frequency(p, m_eff) * std::sqrt(1.0 - z * z);
}
inline double contact_duration(const SpringDashpotParams& p, double m_eff) {
  return std::numbers::pi / damped_frequency(p, m_eff);
}
inline double restitution(const SpringDashpotParams& p, double m_eff) {
  const double z = damping_ratio_of_restitution(p.restitution);
  return std::exp(-z * natural_frequency(p, m_eff) * contact_duration(p, m_eff));
}
inline double max_overlap(const SpringDashpotParams& p, double v0, double m_eff) {
  const double z = damping_ratio_of_restitution(p.restitution);
  const double wd = damped_frequency(p, m_eff);
  const double tm = std::atan2(std::sqrt(1.0 - z * z), z) / wd;
  return v0 / wd * std::exp(-z * natural_frequency(p, m_eff) * tm) * std::sin(wd * tm);
}
}  // namespace spring_dashpot

// Walton–Braun: loading quarter period at ω₁ = √(k₁/m*) to ξ_max = v₀/ω₁,
// unloading quarter period at ω₂ = √(k₂/m*) to ξ₀ = ξ_max(1 − k₁/k₂), leaving at
// e v₀ with e = √(k₁/k₂); then free flight from ξ₀ to 0:
//   T = (π/2)(1/ω₁ + 1/ω₂) + ξ₀/(e v₀)
namespace walton_braun {
inline double restitution(const WaltonBraunParams& p) { return std::sqrt(p.k_load / p.k_unload); }
inline double max_overlap(const WaltonBraunParams& p, double v0, double m_eff) {
  return v0 / std::sqrt(p.k_load / m_eff);
}
inline double plastic_overlap(const WaltonBraunParams& p, double v0, double m_eff) {
  return max_overlap(p, v0, m_eff) * (1.0 - p.k_load / p.k_unload);
}
inline double force_duration(const WaltonBraunParams& p, double m_eff) {
  return 0.5 * std::numbers::pi * (std::sqrt(m_eff / p.k_load) + std::sqrt(m_eff / p.k_unload));
}
inline double contact_duration(const WaltonBraunParams& p, double v0, double m_eff) {
  return force_duration(p, m_eff) + plastic_overlap(p, v0, m_eff) / (restitution(p) * v0);
}
}  // namespace walton_braun

// Elastic Hertz (e = 1): energy ½m*v₀² = (8/15)E*√R* ξ_max^{5/2}, and the
// contact time of the quarter-period integral (Johnson 1985, §11.4):
//   ξ_max = (15 m* v₀²/(16 E* √R*))^{2/5}
//   T = 2.8683 (m*²/(R* E*² v₀))^{1/5}
namespace hertz {
inline double max_overlap(const HertzMindlinParams& p, double v0, double m_eff, double r_eff) {
  const double es = HertzMindlinLaw::effective_modulus(p);
  return std::pow(15.0 * m_eff * v0 * v0 / (16.0 * es * std::sqrt(r_eff)), 0.4);
}
inline double elastic_contact_duration(const HertzMindlinParams& p, double v0, double m_eff, double r_eff) {
  const double es = HertzMindlinLaw::effective_modulus(p);
  return 2.8683 * std::pow(m_eff * m_eff / (r_eff * es * es * v0), 0.2);
}
// The exact constant of T: 2 (ξ_max/v₀) ∫₀¹ (1 − x^{5/2})^{−1/2} dx with the
// integral (2/5) B(2/5, 1/2), times (15/16)^{2/5}: 2.86833… (the 2.8683 of
// the literature).
inline double elastic_time_constant() {
  const double beta = std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  return 2.0 * 0.4 * beta * std::pow(15.0 / 16.0, 0.4);
}
inline double exact_elastic_contact_duration(const HertzMindlinParams& p, double v0, double m_eff, double r_eff) {
  const double es = HertzMindlinLaw::effective_modulus(p);
  return elastic_time_constant() * std::pow(m_eff * m_eff / (r_eff * es * es * v0), 0.2);
}
// Restitution of Tsuji's damping by its own definition: with ξ = L x,
// t = T τ (T² = m*/(K √L), L = v₀T, K = (4/3)E*√R*) the law is
//   x'' = −x^{3/2} − α x^{1/4} x',  x(0) = 0, x'(0) = 1,
// free of v₀, m* and R*: e = −x'(τ_end) at x = 0 again. Integrated here by
// classical RK4 at Δτ = 2×10⁻⁶ (the error falls as Δτ^{2.4} from the
// x^{1/4} at the ends: below 10⁻¹⁰), the crossing interpolated linearly.
// Tsuji's polynomial α(e) does not return e: α(0.5) gives 0.61608.
inline double tsuji_restitution(double alpha) {
  auto acc = [alpha](double x, double v) {
    const double a = std::abs(x);
    return -(x > 0.0 ? 1.0 : -1.0) * a * std::sqrt(a) - alpha * std::sqrt(std::sqrt(a)) * v;
  };
  const double h = 2e-6;
  double x = 0.0, v = 1.0;
  for (long n = 0; n < 100000000; ++n) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
    const double vn = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    if (xn < 0.0 && n > 0) return -(v + x / (x - xn) * (vn - v));
    x = xn;
    v = vn;
  }
  return std::nan("");
}
// Static overlap under a load W: (4/3)E*√R* ξ^{3/2} = W.
inline double static_overlap(const HertzMindlinParams& p, double load, double r_eff) {
  return std::pow(load / (4.0 / 3.0 * HertzMindlinLaw::effective_modulus(p) * std::sqrt(r_eff)), 2.0 / 3.0);
}
}  // namespace hertz

}  // namespace impactdem::closed_form
