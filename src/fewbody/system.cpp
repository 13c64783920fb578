#include "fewbody/system.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "physics/closed_forms.hpp"
#include "physics/contact_energy.hpp"
#include "physics/contact_kinematics.hpp"
#include "physics/sphere.hpp"

namespace impactdem {

FewBodySystem make_system(const Scene& scene) {
  FewBodySystem sys;
  sys.contact = scene.contact;
  sys.gravity = scene.gravity;
  sys.walls = scene.walls;
  for (const auto& p : scene.particles) {
    // m = (4/3) π R³ ρ,  I = (2/5) m R²
    const double m = sphere_mass(p.radius, p.density);
    sys.radius.push_back(p.radius);
    sys.mass.push_back(m);
    sys.inertia.push_back(sphere_inertia(m, p.radius));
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
  for (std::size_t i = 0; i < size(); ++i) {
    if (!walls.empty()) m_eff = std::min(m_eff, mass[i]);
    for (std::size_t j = i + 1; j < size(); ++j)
      m_eff = std::min(m_eff, closed_form::effective_mass(mass[i], mass[j]));
  }
  if (!std::isfinite(m_eff)) m_eff = *std::min_element(mass.begin(), mass.end());  // lone particle
  return m_eff;
}

double kinetic_energy(const FewBodySystem& sys, const FewBodyState& s) {
  double k = 0.0;
  for (std::size_t i = 0; i < sys.size(); ++i) k += body_kinetic_energy(sys.mass[i], sys.inertia[i], s.v[i], s.w[i]);
  return k;
}

double mechanical_energy(const FewBodySystem& sys, const FewBodyState& s,
                         const std::vector<std::pair<ContactId, Vec3>>& springs) {
  const ContactParams& p = sys.contact;
  double e = 0.0;
  for (std::size_t i = 0; i < sys.size(); ++i) {
    // ½ m v² + ½ I ω² − m g·x
    e += 0.5 * sys.mass[i] * s.v[i].squaredNorm() + 0.5 * sys.inertia[i] * s.w[i].squaredNorm() -
         sys.mass[i] * sys.gravity.dot(s.x[i]);
    for (std::size_t j = i + 1; j < sys.size(); ++j) {
      const double xi = sys.radius[i] + sys.radius[j] - (s.x[i] - s.x[j]).norm();
      if (xi > 0.0) e += normal_elastic_energy(p, xi);
    }
    for (const auto& w : sys.walls) {
      const double xi = sys.radius[i] - (s.x[i] - w.point).dot(w.normal);
      if (xi > 0.0) e += normal_elastic_energy(p, xi);
    }
  }
  for (const auto& [id, spring] : springs) e += tangential_elastic_energy(p, spring);
  return e;
}

}  // namespace impactdem
