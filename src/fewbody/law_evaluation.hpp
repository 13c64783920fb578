#pragma once
// The selected contact law on one few-body contact (physics/contact_laws.hpp):
// the one call the fixed-step paths (Verlet, the schemes of src/schemes/)
// make. The paper law goes straight to evaluate_contact (physics/contact_force.hpp),
// so every fixed-step path evaluates it with the same operations, in the
// same order, as the bed's kernels (bitwise the same forces).
#include "fewbody/system.hpp"
#include "physics/contact_force.hpp"
#include "physics/contact_laws.hpp"

namespace impactdem {

inline ContactForce evaluate_law(const FewBodySystem& sys, const ContactId& id, const ContactKinematics& k,
                                 ContactHistory& h, double dt) {
  if (sys.law.model == ContactModel::paper) return evaluate_contact(sys.contact, k, h.spring, dt);
  return visit_law(sys.contact, sys.law, [&](auto law, const auto& p) {
    ContactHistoryT<double> hl{to_v3(h.spring), h.max_overlap};
    const ContactForceT<double> c = decltype(law)::evaluate(p, to_lanes(k), sys.pair_scale(id), hl, dt);
    h.spring = to_vec3(hl.spring);
    h.max_overlap = hl.max_overlap;
    return ContactForce{to_vec3(c.force_i), to_vec3(c.torque_i), to_vec3(c.torque_j), c.normal, c.slipping};
  });
}

}  // namespace impactdem
