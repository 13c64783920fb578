#pragma once
// The restitution that fixed-step velocity Verlet can give for one contact at
// step Δt (docs/verlet.md derives it). Verlet evaluates the damping sign with
// the half-step velocity, so the loading branch stays on until the first
// half-step point after the true turning point: a delay δ ∈ (0, Δt]. Over δ
// the stiffer (1+γ)k branch pushes the spheres apart and returns extra work
// ≈ γ k ξ_max² ω+² δ², so
//   e² = e₀² + 2γ (ω+ δ)²/(1+γ),   e₀ = sqrt((1−γ)/(1+γ)),  ω+ = sqrt((1+γ)k/m*)
// The band is δ from 0 to Δt, widened by Verlet's own O((ωΔt)²) phase error
// on each branch (allowance (ω+Δt)²/4 relative, twice the leading term of
// Verlet's frequency error (ωΔt)²/24 on each of the two branches, rounded up).
#include <cmath>

#include "physics/closed_forms.hpp"

namespace impactdem {

struct VerletBand {
  double lo, hi;
};

inline VerletBand verlet_restitution_band(const ContactParams& p, double m_eff, double dt) {
  const double e0 = closed_form::restitution(p);
  const double wdt = closed_form::loading_frequency(p, m_eff) * dt;
  const double allowance = 0.25 * wdt * wdt;
  // e² = e₀² + 2γ(ω+Δt)²/(1+γ) at the longest delay δ = Δt
  const double e_late = std::sqrt(e0 * e0 + 2.0 * p.gamma_n * wdt * wdt / (1.0 + p.gamma_n));
  return {e0 * (1.0 - allowance), e_late * (1.0 + allowance)};
}

}  // namespace impactdem
