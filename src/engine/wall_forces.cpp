#include "engine/wall_forces.hpp"

#include "physics/contact_laws.hpp"

namespace impactdem::bed {

// As the paper's add_wall_contact: in contact iff ξ_n = R − (x − p)·n̂ > 0,
// the law's evaluate<double> with m* = m_i, R* = R_i; a contact that ends
// deletes its history (spring and ξ_m).
void add_wall_contact(const ContactParams& paper, const LawSelection& law, const FlatWall& wall, const WallBody& b,
                      double dt, Vec3& spring, double* max_overlap, std::uint8_t& touch, Vec3& f, Vec3& t) {
  if ((b.x - wall.point).dot(wall.normal) < b.radius) {
    const Kinematics<double> k = sphere_wall_kinematics(to_v3(b.x), b.radius, to_v3(b.v), to_v3(b.w),
                                                        to_v3(wall.point), to_v3(wall.normal));
    if (k.overlap > 0.0) {
      visit_law(paper, law, [&](auto l, const auto& p) {
        using Law = decltype(l);
        ContactHistoryT<double> h{to_v3(spring), max_overlap ? *max_overlap : 0.0};
        const ContactForceT<double> c = Law::evaluate(p, k, PairScale{b.mass, b.radius}, h, dt);
        spring = to_vec3(h.spring);
        if (max_overlap) *max_overlap = h.max_overlap;
        f += to_vec3(c.force_i);
        t += to_vec3(c.torque_i);
      });
      touch = 1;
      return;
    }
  }
  if (touch) {
    spring.setZero();
    if (max_overlap) *max_overlap = 0.0;
    touch = 0;
  }
}

}  // namespace impactdem::bed
