#include "bench/bench_stack.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "physics/sphere.hpp"

namespace impactdem::bed {
namespace {

// The top (sign +1) or bottom (sign −1) surface of a set of spheres on a
// periodic lateral grid: h[g] = max (or min) over the spheres that cover
// point g of z ± √(R² − ρ²).
struct SurfaceGrid {
  int nx = 1, ny = 1;
  double hx = 1.0, hy = 1.0;
  std::vector<double> h;
  SurfaceGrid(const PeriodicBox& box, double spacing, double init)
      : nx(std::max(1, static_cast<int>(std::ceil(box.lx / spacing)))),
        ny(std::max(1, static_cast<int>(std::ceil(box.ly / spacing)))),
        hx(box.lx / nx), hy(box.ly / ny), h(static_cast<std::size_t>(nx) * ny, init) {}
  void add(const Vec3& c, double r, double sign) {
    const int gx0 = static_cast<int>(std::floor((c.x() - r) / hx)), gx1 = static_cast<int>(std::ceil((c.x() + r) / hx));
    const int gy0 = static_cast<int>(std::floor((c.y() - r) / hy)), gy1 = static_cast<int>(std::ceil((c.y() + r) / hy));
    for (int gy = gy0; gy <= gy1; ++gy)
      for (int gx = gx0; gx <= gx1; ++gx) {
        const double dx = gx * hx - c.x(), dy = gy * hy - c.y(), rho2 = dx * dx + dy * dy;
        if (rho2 >= r * r) continue;
        double& cell = h[static_cast<std::size_t>((gy % ny + ny) % ny) * nx + (gx % nx + nx) % nx];
        const double z = c.z() + sign * std::sqrt(r * r - rho2);
        cell = sign > 0 ? std::max(cell, z) : std::min(cell, z);
      }
  }
};

}  // namespace

StackFit fit_above(const BedState& t, const std::vector<Index>& lower, double lower_lift,
                   const std::vector<Index>& upper, const PeriodicBox& box) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  double rmax = 0.0, top = -inf, bottom = inf;
  for (const Index i : lower) {
    rmax = std::max(rmax, t.radius[i]);
    top = std::max(top, t.x[i].z() + lower_lift);
  }
  for (const Index j : upper) {
    rmax = std::max(rmax, t.radius[j]);
    bottom = std::min(bottom, t.x[j].z());
  }
  std::vector<Index> lo_band, up_band;
  for (const Index i : lower)
    if (t.x[i].z() + lower_lift > top - 4.0 * rmax) lo_band.push_back(i);
  for (const Index j : upper)
    if (t.x[j].z() < bottom + 4.0 * rmax) up_band.push_back(j);
  StackFit fit;
  double lift = top - bottom - 2.0 * rmax;
  for (const Index i : lo_band)
    for (const Index j : up_band) {
      const Vec3 d = box.separation(t.x[j], t.x[i]);
      const double reach = t.radius[i] + t.radius[j], rho2 = d.x() * d.x() + d.y() * d.y();
      if (rho2 < reach * reach) lift = std::max(lift, t.x[i].z() + lower_lift - t.x[j].z() + std::sqrt(reach * reach - rho2));
    }
  fit.lift = lift + 1e-3 * rmax;  // a clearance of 10⁻³ R: no contact at the start

  SurfaceGrid lo(box, 0.5 * rmax, -inf), up(box, 0.5 * rmax, inf);
  for (const Index i : lo_band) lo.add(t.x[i] + Vec3(0.0, 0.0, lower_lift), t.radius[i], +1.0);
  for (const Index j : up_band) up.add(t.x[j] + Vec3(0.0, 0.0, fit.lift), t.radius[j], -1.0);
  double sum = 0.0;
  long points = 0;
  for (std::size_t g = 0; g < lo.h.size(); ++g)
    if (std::isfinite(lo.h[g]) && std::isfinite(up.h[g])) {
      sum += up.h[g] - lo.h[g];
      ++points;
    }
  fit.mean_gap = points > 0 ? sum / static_cast<double>(points) : 0.0;
  return fit;
}

TileStack stack_tile(const BedState& tile, const PeriodicBox& box, std::int64_t copies, double quantile) {
  const Index n = tile.size();
  if (copies < 2) throw std::invalid_argument("stack_tile: " + std::to_string(copies) + " copies (need >= 2)");
  if (!(quantile >= 0.5 && quantile <= 1.0))
    throw std::invalid_argument("stack_tile: stack quantile " + std::to_string(quantile) + " is outside [0.5, 1]");
  TileStack r;
  r.crust = static_cast<Index>(std::llround((1.0 - quantile) * static_cast<double>(n)));
  if (static_cast<std::int64_t>(r.crust) * copies > n)
    throw std::invalid_argument("stack_tile: " + std::to_string(copies) + " crusts of " + std::to_string(r.crust) +
                                " grains are more than the tile's " + std::to_string(n) +
                                "; raise the stack quantile");
  // the tile by height, ties by index
  std::vector<Index> by_z(n);
  std::iota(by_z.begin(), by_z.end(), 0);
  std::sort(by_z.begin(), by_z.end(), [&](Index a, Index b) {
    return tile.x[a].z() < tile.x[b].z() || (tile.x[a].z() == tile.x[b].z() && a < b);
  });
  std::vector<Index> bed(by_z.begin(), by_z.end() - r.crust);
  std::sort(bed.begin(), bed.end());  // index order: the tile's own memory order
  const std::vector<Index> crust(by_z.end() - r.crust, by_z.end());
  const std::vector<Index> cap(by_z.end() - static_cast<std::ptrdiff_t>(copies * r.crust), by_z.end());

  r.copy_fit = fit_above(tile, bed, 0.0, bed, box);
  const double top_lift = static_cast<double>(copies - 1) * r.copy_fit.lift;
  r.cap_fit = fit_above(tile, bed, top_lift, cap, box);

  // φ_b over the band 6 R_max above the floor to 6 R_max below the crust's
  // cut (grains counted by their centres; the band is many grains thick)
  double rmax = 0.0;
  for (Index i = 0; i < n; ++i) rmax = std::max(rmax, tile.radius[i]);
  const double area = box.lx * box.ly;
  const double band_lo = 6.0 * rmax, band_hi = tile.x[bed.empty() ? 0 : by_z[n - r.crust - 1]].z() - 6.0 * rmax;
  double band_volume = 0.0, bed_volume = 0.0;
  for (Index i = 0; i < n; ++i) {
    const double vi = spheres_volume(1.0, tile.radius[i]);
    if (tile.x[i].z() >= band_lo && tile.x[i].z() < band_hi) band_volume += vi;
  }
  for (const Index i : bed) bed_volume += spheres_volume(1.0, tile.radius[i]);
  if (!(band_hi > band_lo))
    throw std::invalid_argument("stack_tile: the tile is too thin for a bulk band (" + std::to_string(band_hi - band_lo) + " m)");
  r.bulk_fraction = band_volume / (area * (band_hi - band_lo));
  // a copy, from the floor, fills bed_volume/(φ_b A); the cap's bottom is
  // the plane of its lowest centre
  const double filled = bed_volume / (r.bulk_fraction * area);
  const double d_copy = std::max(0.0, r.copy_fit.lift - filled);
  const double cap_bottom = tile.x[cap.front()].z();
  const double d_cap = std::max(0.0, r.cap_fit.lift - (top_lift + filled - cap_bottom));
  r.closing.resize(static_cast<std::size_t>(copies) + 1);
  for (int c = 0; c < copies; ++c) r.closing[c] = c * d_copy;
  r.closing[copies] = (copies - 1) * d_copy + d_cap;

  r.state.resize(static_cast<Index>(copies * n));
  r.part.resize(static_cast<std::size_t>(copies * n));
  Index k = 0;
  auto put = [&](Index id, Index i, double lift, int part) {
    r.state.id[k] = id;
    r.state.x[k] = tile.x[i] + Vec3(0.0, 0.0, lift);
    r.state.radius[k] = tile.radius[i];
    r.state.mass[k] = tile.mass[i];
    r.state.inertia[k] = tile.inertia[i];
    r.part[k] = part;
    ++k;
  };
  for (int c = 0; c < copies; ++c)
    for (const Index i : bed) put(static_cast<Index>(c * n + tile.id[i]), i, c * r.copy_fit.lift, c);
  std::size_t m = 0;  // the cap takes the crust ids, copy by copy
  for (int c = 0; c < copies; ++c)
    for (const Index f : crust) put(static_cast<Index>(c * n + tile.id[f]), cap[m++], r.cap_fit.lift, static_cast<int>(copies));
  r.state.x_ref = r.state.x;
  r.state.update_index_of_id();
  return r;
}

}  // namespace impactdem::bed
