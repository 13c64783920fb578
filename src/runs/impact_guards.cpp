#include "runs/impact_guards.hpp"

#include <cmath>
#include <cstdio>

#include "physics/contact_energy.hpp"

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
  for (std::size_t c = 0; c < p.candidate_id.size(); ++c) {
    if (!p.touching[c]) continue;
    const bed::Index j = p.candidate_index[c];
    const double xi = p.radius + s.radius[j] - field.box.separation(p.x, s.x[j]).norm();
    if (xi > 0.0) e.elastic += normal_elastic_energy(field.contact, xi) + tangential_elastic_energy(field.contact, p.spring[c]);
  }
  const double floor_xi = p.radius - p.x.z();  // floor at z = 0
  if (p.floor_touch && floor_xi > 0.0)
    e.elastic += normal_elastic_energy(field.contact, floor_xi) + tangential_elastic_energy(field.contact, p.floor_spring);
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
