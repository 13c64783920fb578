#include "fewbody/system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "physics/closed_forms.hpp"
#include "physics/contact_energy.hpp"
#include "physics/contact_kinematics.hpp"
#include "physics/sphere.hpp"
#include "guards/overlap_guard.hpp"

namespace impactdem {

FewBodySystem make_system(const Scene& scene) {
  FewBodySystem sys;
  sys.contact = scene.contact;
  sys.law = scene.law;
  sys.gravity = scene.gravity;
  sys.walls = scene.walls;
  for (const auto& p : scene.particles) {
    // m = (4/3) π R³ ρ,  I = (2/5) m R²
    const double m = sphere_mass(p.radius, p.density);
    sys.radius.push_back(p.radius);
    sys.mass.push_back(m);
    sys.inertia.push_back(sphere_inertia(m, p.radius));
    sys.fixed.push_back(p.fixed ? 1 : 0);
  }
  return sys;
}

FewBodyState make_initial_state(const Scene& scene) {
  FewBodyState s;
  for (const auto& p : scene.particles) {
    s.x.push_back(p.position);
    s.v.push_back(p.velocity);
    s.w.push_back(p.angular_velocity);
  }
  return s;
}

double FewBodySystem::lightest_effective_mass() const {
  double m_eff = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(size()); ++i) {
    if (!walls.empty() && !is_fixed(i)) m_eff = std::min(m_eff, mass[i]);
    for (int j = i + 1; j < static_cast<int>(size()); ++j)
      if (acts({i, j, -1})) m_eff = std::min(m_eff, pair_scale({i, j, -1}).m_eff);
  }
  if (!std::isfinite(m_eff)) m_eff = *std::min_element(mass.begin(), mass.end());  // lone particle
  return m_eff;
}

double kinetic_energy(const FewBodySystem& sys, const FewBodyState& s) {
  double k = 0.0;
  for (std::size_t i = 0; i < sys.size(); ++i) k += body_kinetic_energy(sys.mass[i], sys.inertia[i], s.v[i], s.w[i]);
  return k;
}

double FewBodySystem::largest_effective_radius() const {
  double r_eff = 0.0;
  for (std::size_t i = 0; i < size(); ++i) {
    if (!walls.empty()) r_eff = std::max(r_eff, radius[i]);
    for (std::size_t j = i + 1; j < size(); ++j)
      r_eff = std::max(r_eff, radius[i] * radius[j] / (radius[i] + radius[j]));
  }
  if (r_eff == 0.0 && size() > 0) r_eff = *std::max_element(radius.begin(), radius.end());  // lone particle
  return r_eff;
}

StiffestContact FewBodySystem::stiffest_contact() const {
  const double r_min = size() > 0 ? *std::min_element(radius.begin(), radius.end()) : 0.0;
  return {lightest_effective_mass(), largest_effective_radius(), overlap_limit(r_min)};
}

PairScale FewBodySystem::pair_scale(const ContactId& id) const {
  if (id.j < 0) return {mass[id.i], radius[id.i]};  // wall: m* = m_i, R* = R_i
  const double r_eff = radius[id.i] * radius[id.j] / (radius[id.i] + radius[id.j]);
  // a fixed particle's mass is infinite: m* = m_i m_j/(m_i + m_j) → the other's
  if (is_fixed(id.i)) return {mass[id.j], r_eff};
  if (is_fixed(id.j)) return {mass[id.i], r_eff};
  return {closed_form::effective_mass(mass[id.i], mass[id.j]), r_eff};
}

namespace {

const ContactHistory* find_history(const ContactHistories& histories, const ContactId& id) {
  for (const auto& [h_id, h] : histories)
    if (h_id == id) return &h;
  return nullptr;
}

double contact_overlap(const FewBodySystem& sys, const FewBodyState& s, const ContactId& id) {
  if (id.j < 0) return sys.radius[id.i] - (s.x[id.i] - sys.walls[id.wall].point).dot(sys.walls[id.wall].normal);
  return sys.radius[id.i] + sys.radius[id.j] - (s.x[id.i] - s.x[id.j]).norm();
}

// The law's stored energy: Σ normal (every overlapping contact) + Σ tangential (every history).
double law_contact_energy(const FewBodySystem& sys, const FewBodyState& s, const ContactHistories& histories) {
  return visit_law(sys.contact, sys.law, [&](auto law, const auto& p) {
    using Law = decltype(law);
    double e = 0.0;
    const ContactHistory none;
    auto normal = [&](const ContactId& id) {
      const double xi = contact_overlap(sys, s, id);
      if (xi <= 0.0) return;
      const ContactHistory* h = find_history(histories, id);
      e += Law::normal_energy(p, sys.pair_scale(id), xi, h ? *h : none);
    };
    for (int i = 0; i < static_cast<int>(sys.size()); ++i) {
      for (int j = i + 1; j < static_cast<int>(sys.size()); ++j) normal({i, j, -1});
      for (int w = 0; w < static_cast<int>(sys.walls.size()); ++w) normal({i, -1, w});
    }
    for (const auto& [id, h] : histories)
      e += Law::tangential_energy(p, sys.pair_scale(id), contact_overlap(sys, s, id), h.spring);
    return e;
  });
}

}  // namespace

double mechanical_energy(const FewBodySystem& sys, const FewBodyState& s, const ContactHistories& histories) {
  const ContactParams& p = sys.contact;
  const bool paper = sys.law.model == ContactModel::paper;
  double e = 0.0;
  for (std::size_t i = 0; i < sys.size(); ++i) {
    // ½ m v² + ½ I ω² − m g·x
    e += 0.5 * sys.mass[i] * s.v[i].squaredNorm() + 0.5 * sys.inertia[i] * s.w[i].squaredNorm() -
         sys.mass[i] * sys.gravity.dot(s.x[i]);
    if (!paper) continue;
    for (std::size_t j = i + 1; j < sys.size(); ++j) {
      const double xi = sys.radius[i] + sys.radius[j] - (s.x[i] - s.x[j]).norm();
      if (xi > 0.0) e += normal_elastic_energy(p, xi);
    }
    for (const auto& w : sys.walls) {
      const double xi = sys.radius[i] - (s.x[i] - w.point).dot(w.normal);
      if (xi > 0.0) e += normal_elastic_energy(p, xi);
    }
  }
  if (!paper) return e + law_contact_energy(sys, s, histories);
  for (const auto& [id, h] : histories) e += tangential_elastic_energy(p, h.spring);
  return e;
}

}  // namespace impactdem
