#include "runs/impact_guards.hpp"

#include <cmath>
#include <cstdio>

#include "bed/bed_observables.hpp"

namespace impactdem {

ImpactEnergy impact_energy(const bed::BedObservables& grains, const bed::Projectile& p, const bed::BedState& s,
                           const bed::ForceField& field, const Vec3& gravity) {
  ImpactEnergy e;
  e.bed_potential = grains.potential;
  // ½ m v² + ½ I ω², −m g·x
  e.kinetic = grains.kinetic() + 0.5 * p.mass * p.v.squaredNorm() + 0.5 * p.inertia * p.w.squaredNorm();
  e.potential = grains.potential - p.mass * gravity.dot(p.x);
  e.elastic = grains.elastic;
  // the projectile's contacts, as the engine last evaluated them (projectile.cpp)
  // with the scene's law: m* = m_p m_j/(m_p + m_j), R* = R_p R_j/(R_p + R_j); the floor m* = m_p, R* = R_p
  auto xi_m = [&](std::size_t c) { return p.max_overlap.empty() ? 0.0 : p.max_overlap[c]; };
  for (std::size_t c = 0; c < p.candidate_id.size(); ++c) {
    if (!p.touching[c]) continue;
    const bed::Index j = p.candidate_index[c];
    const double xi = p.radius + s.radius[j] - field.box.separation(p.x, s.x[j]).norm();
    const PairScale scale{p.mass * s.mass[j] / (p.mass + s.mass[j]), p.radius * s.radius[j] / (p.radius + s.radius[j])};
    if (xi > 0.0) e.elastic += bed::contact_stored_energy(field, scale, xi, p.spring[c], xi_m(c));
  }
  const double floor_xi = p.radius - p.x.z();  // floor at z = 0
  if (p.floor_touch && floor_xi > 0.0)
    e.elastic += bed::contact_stored_energy(field, PairScale{p.mass, p.radius}, floor_xi, p.floor_spring,
                                            p.floor_max_overlap);
  return e;
}

std::optional<RunFailure> ImpactEnergyGuard::check(std::int64_t k, double t, const ImpactEnergy& e) const {
  if (guard_.holds(e.total(), kImpactEnergyGrowthTolerance)) return std::nullopt;
  const double growth = e.total() - guard_.reference();
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "impact step %lld: the energy of projectile + bed grew from %.6g J to %.6g J (by %.3g of its "
                "movable scale %.3g J; tolerance %.2g): unstable time step or contact stiffness?",
                static_cast<long long>(k), guard_.reference(), e.total(), growth / guard_.scale(), guard_.scale(),
                kImpactEnergyGrowthTolerance);
  return RunFailure{buf, t};
}

}  // namespace impactdem
