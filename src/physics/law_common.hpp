#pragma once
// What the contact laws other than the paper's share (docs/model.md "Contact
// laws"): assembling the force and torques from F_n and F_s, the stability
// limit of a damped mode, and the damping ratio of a restitution coefficient.
//   F_i = F_n n̂ + F_s,  u = n̂ × F_s
//   pair:  τ_i = −(R_i − ξ/2) u,  τ_j = −(R_j − ξ/2) u   (lever to the middle of the overlap)
//   wall:  τ_i = −R_i u
// as LAMMPS pair granular and fix wall/gran (29 Sep 2021) have them; the slip
// velocity's lever is R in both (physics/contact_kinematics.hpp). The paper
// law's lever is R for both (physics/contact_force.hpp). The bed's kernels
// store n_cross_fs = (1 − ξ/(2R_i)) u and multiply by −R_i per grain
// (engine/pair_forces.hpp): the bed's grains share one radius, so one slot
// serves both sides of a contact.
#include <cmath>
#include <numbers>
#include <string>

#include "physics/contact_force.hpp"
#include "physics/contact_history.hpp"
#include "physics/stability.hpp"

namespace impactdem {

// The shares of R in the torque levers: 1 − ξ/(2R_i) and 1 − ξ/(2R_j) for a
// pair, 1 and 0 at a wall (R_j = 0: no torque of its own).
template <class T>
struct LeverShares {
  T i, j;
};
template <class T>
IMPACTDEM_LANES_INLINE LeverShares<T> lever_shares(const T& overlap, const T& radius_i, const T& radius_j) {
  const Mask<T> pair = radius_j > T(0.0);
  const T half = T(0.5) * overlap;
  return {select(pair, T(1.0) - half / radius_i, T(1.0)),
          select(pair, T(1.0) - half / select(pair, radius_j, T(1.0)), T(0.0))};
}

template <class T>
IMPACTDEM_LANES_INLINE ContactForceT<T> assemble_contact(const Kinematics<T>& k, const T& normal,
                                                         const TangentialStep<T>& t) {
  ContactForceT<T> c;
  c.normal = normal;
  c.force_i = normal * k.normal + t.force;
  const V3<T> u = cross(k.normal, t.force);
  const LeverShares<T> share = lever_shares(k.overlap, k.radius_i, k.radius_j);
  c.n_cross_fs = share.i * u;
  c.torque_i = (-k.radius_i) * c.n_cross_fs;
  c.torque_j = (-k.radius_j) * (share.j * u);
  c.slipping = t.slipping;
  return c;
}

// ζ of a linear spring–dashpot whose binary restitution is e:
//   e = exp(−π ζ/√(1 − ζ²))  ⇔  ζ = −ln e/√(π² + ln² e),  ζ = 0 at e = 1.
IMPACTDEM_LANES_INLINE double damping_ratio_of_restitution(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

// One mode of a contact for the stability limit: x'' = −ω² x − 2ζω x'.
struct ContactMode {
  double omega2 = 0.0;        // ω² [1/s²]
  double damping_ratio = 0.0; // ζ
  std::string name;
};

// Velocity Verlet (central difference) with the damping force at the half
// step is stable for Δt < (2/ω)(√(1 + ζ²) − ζ) (Belytschko, Liu & Moran 2000,
// §6.3); written as Δt_crit = 2/ω_eff with ω_eff = ω(√(1 + ζ²) + ζ). The
// stiffest of the modes sets ω_max = ω_eff. ζ = 0 gives the paper law's 2/ω.
inline StabilityLimit stability_of_modes(const ContactMode& a, const ContactMode& b) {
  auto effective = [](const ContactMode& m) {
    const double w = std::sqrt(m.omega2);
    return w * (std::sqrt(1.0 + m.damping_ratio * m.damping_ratio) + m.damping_ratio);
  };
  const double wa = effective(a), wb = effective(b);
  StabilityLimit s;
  s.omega_max = std::max(wa, wb);
  s.dt_critical = 2.0 / s.omega_max;
  s.dt_safe = 0.1 * s.dt_critical;
  s.mode = wb > wa ? b.name : a.name;
  return s;
}

}  // namespace impactdem
