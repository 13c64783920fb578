#pragma once
// The energy guard (docs/model.md "Validity"). Every contact of the model
// dissipates or stores energy (docs/model.md "Energy"), so in a dissipative
// scene the mechanical energy
//   E = Σ ½ m v² + ½ I ω² − m g·x + the contacts' elastic energy
// cannot grow. A growth past a tolerance means the integrator adds energy
// (a Δt, k_n or solver tolerance the scene cannot take), and the run stops:
//   the guard holds while E is finite and E − E_ref ≤ tolerance · S,
// E_ref the reference (E₀, or for the fixed-step few-body loop E at the last
// contact-free step) and S the scale that normalises the growth. Every path
// counts the same E, rotation included; where S grows with the motion it
// grows by the kinetic energy Σ ½ m v² + ½ I ω², rotation included too.
// The tolerance of each path is named below, with where it comes from.
#include <algorithm>
#include <cmath>

#include "physics/contact_params.hpp"
#include "physics/vec3.hpp"

namespace impactdem {

// Fixed-step few-body schemes, between contacts: free flight under constant
// gravity is exact to rounding in every scheme with exact_free_flight.
inline constexpr double kFreeFlightEnergyTolerance = 1e-9;
// Fixed-step few-body schemes, inside contacts: velocity Verlet's discrete
// energy oscillates by O((ωΔt)²) of what the contact exchanges; an
// instability grows past 10 % of the scale within a few steps.
inline constexpr double kContactEnergyTolerance = 0.1;
// ARKODE (docs/arkode.md "5. Step-size cap and guards"): the reference path must be
// accurate, so one part per million, whatever the solver tolerances.
// Measured: Dormand–Prince (the default) never above 10⁻¹⁵ (every
// contact-suite case at rtol 10⁻³…10⁻¹², every validation scene at rtol up
// to 1); Heun–Euler 2(1) on an undamped bounce 3·10⁻⁸ at rtol 10⁻³,
// 6·10⁻⁵ at 0.1.
inline constexpr double kArkodeEnergyGrowthTolerance = 1e-6;
// The impact phase (docs/impact.md "Impact guards"): on stable impacts E
// never exceeded E₀ at any step, and Verlet's oscillation (the largest rise
// above the lowest E so far) was 2·10⁻⁵ of the scale at Δt = 5 µs and
// 6.4·10⁻³ at 0.98 Δt_crit; unstable Δt (1.1–2.3 Δt_crit) passed 1 % within
// 2–2400 steps.
inline constexpr double kImpactEnergyGrowthTolerance = 1e-2;
// The bed's settling (docs/bed.md "Protocol"), against E at the start of
// settling and the scale |E|.
inline constexpr double kSettlingEnergyGrowthTolerance = 1e-2;

// A scene can dissipate when its contacts damp (γ_n > 0) or slide (μ > 0);
// only then is E sure not to grow, and only then does the guard run.
inline bool is_dissipative(const ContactParams& c) { return c.gamma_n > 0.0 || c.mu > 0.0; }

// ½ m v² + ½ I ω² of one body [J]: the kinetic energy every guard counts.
inline double body_kinetic_energy(double mass, double inertia, const Vec3& v, const Vec3& w) {
  return 0.5 * mass * v.squaredNorm() + 0.5 * inertia * w.squaredNorm();
}

// E_ref and S of one run; the tolerance is the caller's (one path may use
// two, as the fixed-step loop does in and out of contact).
class EnergyGuard {
 public:
  EnergyGuard(double reference, double scale) : reference_(reference), scale_(scale) {}
  // At the start of a few-body run: E_ref = E₀, S = max(|E₀|, K₀) [J].
  static EnergyGuard at_start(double e0, double kinetic0) { return {e0, std::max(std::abs(e0), kinetic0)}; }
  // The growth allowed above E_ref: tolerance · S [J].
  double allowed_growth(double tolerance) const { return tolerance * scale_; }
  // E finite and E − E_ref ≤ tolerance · S.
  bool holds(double e, double tolerance) const {
    return std::isfinite(e) && e - reference_ <= allowed_growth(tolerance);
  }
  // S = max(S, K): the scale follows the largest kinetic energy seen.
  void widen_scale(double kinetic) { scale_ = std::max(scale_, kinetic); }
  // E_ref = E (the fixed-step loop at a contact-free step).
  void rebase(double e) { reference_ = e; }
  double reference() const { return reference_; }
  double scale() const { return scale_; }

 private:
  double reference_, scale_;
};

}  // namespace impactdem
