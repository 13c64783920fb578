#include "bed/surface_profile.hpp"
#include "physics/sphere.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace impactdem::bed {

double sphere_slab_volume(double c, double r, double a, double b) {
  const double u1 = std::max(a - c, -r), u2 = std::min(b - c, r);
  if (!(u2 > u1)) return 0.0;
  auto prim = [r](double u) { return r * r * u - u * u * u / 3.0; };
  return std::numbers::pi * (prim(u2) - prim(u1));
}

PackingProfile packing_profile(const BedState& s, const PeriodicBox& box, double dz) {
  PackingProfile p;
  p.dz = dz;
  double top = 0.0;
  for (Index i = 0; i < s.size(); ++i) top = std::max(top, s.x[i].z() + s.radius[i]);
  const std::size_t slabs = std::min<std::size_t>(static_cast<std::size_t>(std::ceil(top / dz)) + 1, 4000000);
  p.phi.assign(slabs, 0.0);
  // id order: the sums do not depend on the particles' order in memory
  for (Index id = 0; id < s.size(); ++id) {
    const Index i = s.index_of_id[id];
    const double c = s.x[i].z(), r = s.radius[i];
    const long k0 = std::max(0L, static_cast<long>(std::floor((c - r) / dz)));
    const long k1 = std::min(static_cast<long>(slabs) - 1, static_cast<long>(std::floor((c + r) / dz)));
    for (long k = k0; k <= k1; ++k)
      p.phi[k] += sphere_slab_volume(c, r, static_cast<double>(k) * dz, static_cast<double>(k + 1) * dz);
  }
  const double slab_volume = box.lx * box.ly * dz;
  for (double& v : p.phi) v /= slab_volume;
  return p;
}

namespace {

double mean_over(const PackingProfile& p, double lo, double hi) {
  double sum = 0.0;
  long n = 0;
  for (std::size_t k = 0; k < p.phi.size(); ++k) {
    const double z = p.z_center(k);
    if (z >= lo && z <= hi) {
      sum += p.phi[k];
      ++n;
    }
  }
  return n > 0 ? sum / static_cast<double>(n) : 0.0;
}

// Highest z where φ falls through `level` (interpolated between slab centres).
double crossing(const PackingProfile& p, double level) {
  for (std::size_t k = p.phi.size(); k-- > 0;) {
    if (p.phi[k] >= level) {
      if (k + 1 >= p.phi.size()) return p.z_center(k);
      const double above = p.phi[k + 1];
      return p.z_center(k) + (p.phi[k] - level) / (p.phi[k] - above) * p.dz;
    }
  }
  return 0.0;
}

}  // namespace

SurfaceEstimate surface_height(const PackingProfile& p, const BedState& s, const PeriodicBox& box,
                               double grain_radius) {
  SurfaceEstimate e;
  if (s.size() == 0 || p.phi.empty()) return e;
  double zsum = 0.0, volume = 0.0;
  for (Index id = 0; id < s.size(); ++id) {
    const Index i = s.index_of_id[id];
    zsum += s.x[i].z();
    volume += sphere_volume(s.radius[i]);
  }
  double h = 2.0 * zsum / static_cast<double>(s.size());
  for (int pass = 0; pass < 2; ++pass) {
    double lo = 5.0 * grain_radius, hi = h - 5.0 * grain_radius;
    if (hi - lo < 4.0 * p.dz) {  // shallow bed: the middle half instead
      lo = 0.25 * h;
      hi = 0.75 * h;
    }
    e.bulk_lo = lo;
    e.bulk_hi = hi;
    e.bulk_fraction = mean_over(p, lo, hi);
    h = crossing(p, 0.5 * e.bulk_fraction);
  }
  e.height = h;
  e.global_fraction = h > 0.0 ? volume / (box.lx * box.ly * h) : 0.0;
  return e;
}

}  // namespace impactdem::bed
