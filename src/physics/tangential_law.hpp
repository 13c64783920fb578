#pragma once
// Cundall–Strack tangential spring (Cundall & Strack 1979; paper eqs. 7–8;
// SPEC §1). The spring ξ_s [m] starts at zero when a contact starts, follows
//   dξ_s/dt = v_s          (v_s: tangential slip velocity of i relative to j)
// is kept in the current tangent plane as n̂ turns (rotated, length kept),
// and is deleted when the contact ends. Force on i:
//   trial F_s = −k_s ξ_s
//   if |F_s| > μ|F_n|:  F_s = −μ|F_n| ξ̂_s,  ξ_s cut to length μ|F_n|/k_s (slip)
// |F_n| is the total normal force, damping included (eq. 7).
#include <cmath>

#include "physics/contact_params.hpp"
#include "physics/vec3.hpp"

namespace impactdem {

// Rotate ξ_s into the plane ⟂ n̂ keeping its length: project out the normal
// component, then rescale to the old length.
inline void rotate_spring_into_plane(Vec3& spring, const Vec3& n) {
  const double len2 = spring.squaredNorm();
  if (len2 == 0.0) return;
  // ξ' = ξ − (ξ·n̂) n̂
  spring -= spring.dot(n) * n;
  const double proj2 = spring.squaredNorm();
  // ξ ← ξ' |ξ|/|ξ'|  (if ξ was parallel to n̂ there is no tangential part left)
  spring = proj2 > 0.0 ? Vec3(spring * std::sqrt(len2 / proj2)) : Vec3::Zero();
}

struct TangentialResult {
  Vec3 force;      // F_s on i [N]
  bool slipping;   // the Coulomb cap was active
};

// One fixed-step update (the Verlet and bed paths): rotate, accumulate
// ξ_s += v_s Δt, then the trial force and the Coulomb cap.
inline TangentialResult tangential_force_step(const ContactParams& p, Vec3& spring,
                                              const Vec3& n, const Vec3& v_slip, double dt,
                                              double normal_force_abs) {
  rotate_spring_into_plane(spring, n);
  // ξ_s += v_s Δt
  spring += v_slip * dt;
  // trial F_s = −k_s ξ_s
  Vec3 force = -p.ks * spring;
  const double cap = p.mu * normal_force_abs;
  const double f2 = force.squaredNorm();
  if (f2 > cap * cap) {
    // slip: F_s = −μ|F_n| ξ̂_s and |ξ_s| = μ|F_n|/k_s
    const double scale = cap / std::sqrt(f2);
    force *= scale;
    spring *= scale;
    return {force, true};
  }
  return {force, false};
}

// Coulomb cap on the spring force [N] (eq. 8): |F_s| ≤ μ|F_n|. The cap on the
// spring length is then μ|F_n|/k_s. (The ARKODE path's slip mode and its
// stick→slip root use this; tangential_force_step inlines the same product.)
inline double coulomb_cap(const ContactParams& p, double normal_force_abs) {
  // F_cap = μ |F_n|
  return p.mu * normal_force_abs;
}

// Continuous-time rate of the spring for the ARKODE reference path.
//   sticking:  dξ_s/dt = v_s − (ξ_s·dn̂/dt) n̂
//   slipping:  |ξ_s| = c(t) = μ|F_n|/k_s is held, so the radial part of v_s
//              is replaced by the rate of the cap:
//              dξ_s/dt = v_s − (ξ̂_s·v_s) ξ̂_s + ċ ξ̂_s − (ξ_s·dn̂/dt) n̂
// The term −(ξ_s·ṅ) n̂ keeps ξ_s ⟂ n̂ without changing |ξ_s| (ξ_s·n̂ = 0).
inline Vec3 spring_rate(const Vec3& spring, const Vec3& n, const Vec3& n_dot, const Vec3& v_slip,
                        bool slipping, double cap_rate) {
  Vec3 rate = v_slip - spring.dot(n_dot) * n;
  if (slipping) {
    const double len = spring.norm();
    if (len > 0.0) {
      const Vec3 dir = spring / len;
      rate += (cap_rate - dir.dot(v_slip)) * dir;
    }
  }
  return rate;
}

}  // namespace impactdem
