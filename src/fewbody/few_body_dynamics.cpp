#include "fewbody/few_body_dynamics.hpp"

#include "fewbody/law_evaluation.hpp"

namespace impactdem {
namespace {

Vec3 get3(const schemes::Vector& v, std::size_t i) { return Vec3(v[i], v[i + 1], v[i + 2]); }
void put3(schemes::Vector& v, std::size_t i, const Vec3& x) {
  v[i] = x.x();
  v[i + 1] = x.y();
  v[i + 2] = x.z();
}
void add3(schemes::Vector& v, std::size_t i, const Vec3& x) {
  v[i] += x.x();
  v[i + 1] += x.y();
  v[i + 2] += x.z();
}

}  // namespace

FewBodyDynamics::FewBodyDynamics(const FewBodySystem& sys)
    : sys_(sys), springs_(law_friction(sys.contact, sys.law) > 0.0),
      plastic_(sys.law.model == ContactModel::walton_braun), stride_((springs_ ? 3 : 0) + (plastic_ ? 1 : 0)) {
  const int n = static_cast<int>(sys.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (sys.acts({i, j, -1})) ids_.push_back({i, j, -1});
  for (int i = 0; i < n; ++i)
    for (int w = 0; w < static_cast<int>(sys.walls.size()); ++w)
      if (sys.acts({i, -1, w})) ids_.push_back({i, -1, w});
}

// Layout: particle p has x at 6p, θ at 6p+3 (in q) and v at 6p, ω at 6p+3 (in u).
ContactKinematics FewBodyDynamics::kinematics(const schemes::Vector& q, const schemes::Vector& u,
                                              std::size_t c) const {
  const ContactId& id = ids_[c];
  const std::size_t i = 6 * static_cast<std::size_t>(id.i);
  if (id.wall >= 0) {
    const WallSpec& w = sys_.walls[id.wall];
    return sphere_wall_kinematics(get3(q, i), sys_.radius[id.i], get3(u, i), get3(u, i + 3), w.point, w.normal);
  }
  const std::size_t j = 6 * static_cast<std::size_t>(id.j);
  return sphere_sphere_kinematics(get3(q, i) - get3(q, j), sys_.radius[id.i], sys_.radius[id.j], get3(u, i),
                                  get3(u, j), get3(u, i + 3), get3(u, j + 3));
}

ContactHistory FewBodyDynamics::history(const schemes::Vector& s, std::size_t c) const {
  ContactHistory h;
  if (springs_) h.spring = get3(s, stride_ * c);
  if (plastic_) h.max_overlap = s[stride_ * c + stride_ - 1];
  return h;
}

void FewBodyDynamics::put_history(schemes::Vector& s, std::size_t c, const ContactHistory& h) const {
  if (springs_) put3(s, stride_ * c, h.spring);
  if (plastic_) s[stride_ * c + stride_ - 1] = h.max_overlap;
}

void FewBodyDynamics::evaluate(const schemes::Vector& q, const schemes::Vector& u, schemes::Vector& s,
                               schemes::Vector& a, schemes::Vector& r) {
  const std::size_t n = sys_.size();
  a.assign(6 * n, 0.0);
  r.assign(spring_dof(), 0.0);
  for (std::size_t p = 0; p < n; ++p) put3(a, 6 * p, sys_.mass[p] * sys_.gravity);  // F = m g + Σ contacts
  const bool history = spring_dof() > 0;
  for (std::size_t c = 0; c < ids_.size(); ++c) {
    const ContactKinematics k = kinematics(q, u, c);
    ContactHistory h = history ? this->history(s, c) : ContactHistory{};
    if (k.overlap <= 0.0) {
      if (history) put_history(s, c, ContactHistory{});  // the contact is open: no history
      continue;
    }
    // Δt = 0: rotate into the tangent plane and cap; the scheme integrates ξ_s' = v_s
    const ContactForce cf = evaluate_law(sys_, ids_[c], k, h, 0.0);
    const ContactId& id = ids_[c];
    add3(a, 6 * id.i, cf.force_i);
    add3(a, 6 * id.i + 3, cf.torque_i);
    if (id.j >= 0) {
      add3(a, 6 * id.j, -cf.force_i);
      add3(a, 6 * id.j + 3, cf.torque_j);
    }
    if (history) {
      put_history(s, c, h);
      if (springs_) put3(r, stride_ * c, k.v_slip);  // ξ_s' = v_s (ξ_m' = 0)
    }
  }
  for (std::size_t p = 0; p < n; ++p)
    for (int d = 0; d < 3; ++d) {
      if (sys_.is_fixed(static_cast<int>(p))) {  // infinite mass: v' = ω' = 0
        a[6 * p + d] = a[6 * p + 3 + d] = 0.0;
        continue;
      }
      a[6 * p + d] /= sys_.mass[p];         // v' = F/m
      a[6 * p + 3 + d] /= sys_.inertia[p];  // ω' = τ/I
    }
}

void FewBodyDynamics::spring_rate(const schemes::Vector& q, const schemes::Vector& u, const schemes::Vector&,
                                  schemes::Vector& r) {
  r.assign(spring_dof(), 0.0);
  if (!springs_) return;
  for (std::size_t c = 0; c < ids_.size(); ++c) {
    const ContactKinematics k = kinematics(q, u, c);
    if (k.overlap > 0.0) put3(r, stride_ * c, k.v_slip);
  }
}

schemes::Phase FewBodyDynamics::to_phase(const FewBodyState& st) const {
  schemes::Phase p;
  p.q.assign(dof(), 0.0);  // θ = 0 at the start
  p.u.assign(dof(), 0.0);
  p.s.assign(spring_dof(), 0.0);
  for (std::size_t i = 0; i < sys_.size(); ++i) {
    put3(p.q, 6 * i, st.x[i]);
    put3(p.u, 6 * i, st.v[i]);
    put3(p.u, 6 * i + 3, st.w[i]);
  }
  return p;
}

FewBodyState FewBodyDynamics::to_state(const schemes::Phase& p) const {
  FewBodyState st;
  for (std::size_t i = 0; i < sys_.size(); ++i) {
    st.x.push_back(get3(p.q, 6 * i));
    st.v.push_back(get3(p.u, 6 * i));
    st.w.push_back(get3(p.u, 6 * i + 3));
  }
  return st;
}

ContactHistories FewBodyDynamics::histories(const schemes::Phase& p) const {
  ContactHistories out;
  for (std::size_t c = 0; c < ids_.size() && stride_ * c < p.s.size(); ++c) {
    const ContactHistory h = history(p.s, c);
    if (!h.empty()) out.emplace_back(ids_[c], h);
  }
  return out;
}

}  // namespace impactdem
