#pragma once
// The full contact evaluator for the fixed-step paths (few-particle Verlet
// and the bed engine): normal law + Cundall–Strack spring + torques.
//   F_i = F_n n̂ + F_s,   F_j = −F_i
//   τ_i = r_c,i × F_s,   τ_j = r_c,j × (−F_s)
#include "physics/contact_kinematics.hpp"
#include "physics/contact_params.hpp"
#include "physics/normal_law.hpp"
#include "physics/tangential_law.hpp"

namespace impactdem {

struct ContactForce {
  Vec3 force_i;     // on i [N]; on j it is −force_i
  Vec3 torque_i;    // [N m]
  Vec3 torque_j;    // [N m]
  double normal;    // F_n [N]
  bool slipping;
};

// Requires k.overlap > 0. `spring` is the contact's history, updated in place.
// With μ = 0 the tangential work is skipped entirely (SPEC: a scene pays only
// for the physics it uses).
inline ContactForce evaluate_contact(const ContactParams& p, const ContactKinematics& k,
                                     Vec3& spring, double dt) {
  ContactForce c;
  c.normal = normal_force(p, k.overlap, k.overlap_rate);
  c.force_i = c.normal * k.normal;
  if (p.mu == 0.0) {
    spring.setZero();
    c.torque_i.setZero();
    c.torque_j.setZero();
    c.slipping = false;
    return c;
  }
  const TangentialResult t = tangential_force_step(p, spring, k.normal, k.v_slip, dt,
                                                   std::abs(c.normal));
  c.force_i += t.force;
  c.torque_i = k.lever_i.cross(t.force);
  c.torque_j = k.lever_j.cross(-t.force);
  c.slipping = t.slipping;
  return c;
}

}  // namespace impactdem
