#pragma once
// What the contact laws other than the paper's share (docs/model.md "Contact
// laws"): assembling the force and torques from F_n and F_s as
// physics/contact_force.hpp does, the stability limit of a damped mode, and
// the damping ratio of a restitution coefficient.
//   F_i = F_n n̂ + F_s,  u = n̂ × F_s,  τ_i = −R_i u,  τ_j = −R_j u
#include <cmath>
#include <numbers>
#include <string>

#include "physics/contact_force.hpp"
#include "physics/contact_history.hpp"
#include "physics/stability.hpp"

namespace impactdem {

template <class T>
IMPACTDEM_LANES_INLINE ContactForceT<T> assemble_contact(const Kinematics<T>& k, const T& normal,
                                                         const TangentialStep<T>& t) {
  ContactForceT<T> c;
  c.normal = normal;
  c.force_i = normal * k.normal + t.force;
  c.n_cross_fs = cross(k.normal, t.force);
  c.torque_i = (-k.radius_i) * c.n_cross_fs;
  c.torque_j = (-k.radius_j) * c.n_cross_fs;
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
