#pragma once
// The elastic energy a contact stores (docs/model.md "Energy").
//   normal:      ½ (1 − γ_n) k_n ξ_n²   (ξ_n > 0: what unloading gives back;
//                loading dissipates 2 γ_n k_n ξ_n ξ̇_n, unloading nothing)
//   tangential:  ½ k_s |ξ_s|²          (a sticking spring is conservative)
// [J]; ξ in m, k in N/m. The operation order is that of every caller before
// this helper existed (bitwise the same energies).
#include "physics/contact_params.hpp"
#include "physics/vec3.hpp"

namespace impactdem {

// ½ (1 − γ_n) k_n ξ_n², for an overlap ξ_n > 0 [m]
inline double normal_elastic_energy(const ContactParams& p, double overlap) {
  return 0.5 * (1.0 - p.gamma_n) * p.kn * overlap * overlap;
}

// ½ k_s |ξ_s|², for the tangential spring ξ_s [m]
inline double tangential_elastic_energy(const ContactParams& p, const Vec3& spring) {
  return 0.5 * p.ks * spring.squaredNorm();
}

}  // namespace impactdem
