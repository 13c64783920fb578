#include "bed/bed_observables.hpp"
#include "provenance/fnv1a.hpp"
#include "physics/contact_energy.hpp"
#include "physics/contact_laws.hpp"

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace impactdem::bed {
namespace {

constexpr Index kBlock = 4096;  // fixed reduction blocks (not per thread)

// The elastic energy of one contact with the law `Law` [J]: its normal and
// tangential stored energies (the paper's: ½(1−γ_n) k_n ξ_n² + ½ k_s |ξ_s|²).
template <class Law>
double contact_energy(const typename Law::Params& p, const PairScale& scale, double overlap, const Vec3& spring,
                      double max_overlap) {
  if constexpr (std::is_same_v<Law, PaperLaw>) {
    return normal_elastic_energy(p, overlap) + tangential_elastic_energy(p, spring);
  } else {
    impactdem::ContactHistory h;
    h.spring = spring;
    h.max_overlap = max_overlap;
    return Law::normal_energy(p, scale, overlap, h) + Law::tangential_energy(p, scale, overlap, spring);
  }
}

double at_or_zero(const std::vector<double>& a, Index i) { return a.empty() ? 0.0 : a[i]; }

template <class Law>
void add_wall_energy(const typename Law::Params& p, const FlatWall& wall, const BedState& s, Index i,
                     const Vec3& spring, double max_overlap, BedObservables& o) {
  const double xi = s.radius[i] - (s.x[i] - wall.point).dot(wall.normal);
  if (xi <= 0.0) return;
  // a wall: m* = m_i, R* = R_i
  o.elastic += contact_energy<Law>(p, PairScale{s.mass[i], s.radius[i]}, xi, spring, max_overlap);
  o.max_overlap = std::max(o.max_overlap, xi);
}

template <class Law>
BedObservables observe_with(const typename Law::Params& p, const BedState& s, const NeighborList& list,
                            const ForceField& field, const Vec3& gravity, int threads) {
  const Index n = s.size();
  const Index blocks = (n + kBlock - 1) / kBlock;
  std::vector<BedObservables> part(blocks);
  const FlatWall floor = floor_wall(), lid = lid_wall(field.box.height);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (Index b = 0; b < blocks; ++b) {
    BedObservables o;
    for (Index i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
      // ½ m v², ½ I ω², −m g·x
      o.kinetic_translational += 0.5 * s.mass[i] * s.v[i].squaredNorm();
      o.kinetic_rotational += 0.5 * s.inertia[i] * s.w[i].squaredNorm();
      o.potential += -s.mass[i] * gravity.dot(s.x[i]);
      o.max_speed = std::max(o.max_speed, s.v[i].norm());
      if (field.floor_on && s.floor_touch[i]) {
        ++o.wall_contacts;
        add_wall_energy<Law>(p, floor, s, i, s.floor_spring[i], at_or_zero(s.floor_max_overlap, i), o);
      }
      if (field.lid_on && s.lid_touch[i]) {
        ++o.wall_contacts;
        add_wall_energy<Law>(p, lid, s, i, s.lid_spring[i], at_or_zero(s.lid_max_overlap, i), o);
      }
      for (Index q = list.offset[i]; q < list.offset[i + 1]; ++q) {
        if (!list.touching[q]) continue;
        const Index j = list.other(q, i);
        const double xi = s.radius[i] + s.radius[j] - field.box.separation(s.x[i], s.x[j]).norm();
        ++o.contacts;
        if (xi <= 0.0) continue;
        const PairScale scale = pair_scale(s.mass[i], s.mass[j], s.radius[i], s.radius[j]);
        o.elastic += contact_energy<Law>(p, scale, xi, list.spring_at(q), at_or_zero(list.max_overlap, q));
        o.max_overlap = std::max(o.max_overlap, xi);
      }
    }
    part[b] = o;
  }
  BedObservables total;
  for (const BedObservables& o : part) {
    total.kinetic_translational += o.kinetic_translational;
    total.kinetic_rotational += o.kinetic_rotational;
    total.potential += o.potential;
    total.elastic += o.elastic;
    total.contacts += o.contacts;
    total.wall_contacts += o.wall_contacts;
    total.max_overlap = std::max(total.max_overlap, o.max_overlap);
    total.max_speed = std::max(total.max_speed, o.max_speed);
  }
  return total;
}

}  // namespace

BedObservables observe(const BedState& s, const NeighborList& list, const ForceField& field,
                       const Vec3& gravity, int threads) {
  return visit_law(field.contact, field.law, [&](auto l, const auto& p) {
    return observe_with<decltype(l)>(p, s, list, field, gravity, threads);
  });
}

std::vector<std::int32_t> contact_counts(const BedState& s, const NeighborList& list) {
  const Index n = s.size();
  std::vector<std::int32_t> c(n, 0);
  for (Index i = 0; i < n; ++i) {
    c[i] += s.floor_touch[i] + s.lid_touch[i];
    for (Index q = list.offset[i]; q < list.offset[i + 1]; ++q) {
      if (!list.touching[q]) continue;
      ++c[i];
      ++c[list.other(q, i)];
    }
  }
  return c;
}

std::uint64_t state_hash(const BedState& s, const NeighborList& list) {
  std::uint64_t h = fnv1a(nullptr, 0);
  const Index n = s.size();
  for (Index id = 0; id < n; ++id) {
    const Index i = s.index_of_id[id];
    for (const Vec3* a : {&s.x[i], &s.v[i], &s.w[i], &s.f[i], &s.t[i], &s.x_ref[i], &s.floor_spring[i],
                          &s.lid_spring[i]})
      h = fnv1a(a->data(), 3 * sizeof(double), h);
    h = fnv1a(&s.radius[i], sizeof(double), h);
    h = fnv1a(&s.floor_touch[i], 1, h);
    h = fnv1a(&s.lid_touch[i], 1, h);
  }
  const ContactHistory c = list.history(s.id);
  h = fnv1a(c.offset.data(), c.offset.size() * sizeof(Index), h);
  h = fnv1a(c.partner_id.data(), c.partner_id.size() * sizeof(Index), h);
  h = fnv1a(c.spring.data(), c.spring.size() * sizeof(Vec3), h);
  // a law's plastic state ξ_m (empty for the laws without it)
  h = fnv1a(c.max_overlap.data(), c.max_overlap.size() * sizeof(double), h);
  for (const auto* a : {&s.floor_max_overlap, &s.lid_max_overlap})
    for (Index id = 0; id < static_cast<Index>(a->size()); ++id) h = fnv1a(&(*a)[s.index_of_id[id]], sizeof(double), h);
  return h;
}

double contact_stored_energy(const ForceField& field, const PairScale& scale, double overlap, const Vec3& spring,
                             double max_overlap) {
  return visit_law(field.contact, field.law, [&](auto l, const auto& p) {
    return contact_energy<decltype(l)>(p, scale, overlap, spring, max_overlap);
  });
}

}  // namespace impactdem::bed
