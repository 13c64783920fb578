#pragma once
// Packing-fraction profile φ(z) and free-surface height of a bed.
//
// φ(z) is the laterally averaged solid fraction in horizontal slabs of
// thickness Δz: every sphere contributes its exact volume inside each slab
// (spherical-segment volumes), divided by the slab volume Lx Ly Δz.
//
// Surface height h_s (docs/bed.md "Free-surface height": the method is stated there): the height where
// φ(z) falls to half its bulk value φ_b, the highest crossing, linearly
// interpolated between slab centres. The bulk value is the mean of φ over
// [5R, h − 5R] (clear of the floor layering and of the surface); h starts
// as 2·(mean grain height) — exact for a uniform column — and is replaced
// once by the h_s it gives (one fixed-point refinement).
#include <vector>

#include "engine/bed_state.hpp"
#include "engine/periodic_box.hpp"

namespace impactdem::bed {

struct PackingProfile {
  double dz = 0.0;            // slab thickness [m]
  std::vector<double> phi;    // slab k covers [k Δz, (k+1) Δz)
  double z_center(std::size_t k) const { return (static_cast<double>(k) + 0.5) * dz; }
};

PackingProfile packing_profile(const BedState& s, const PeriodicBox& box, double dz);

struct SurfaceEstimate {
  double height = 0.0;            // h_s [m]
  double bulk_fraction = 0.0;     // φ_b over [bulk_lo, bulk_hi]
  double bulk_lo = 0.0, bulk_hi = 0.0;
  double global_fraction = 0.0;   // Σ V_grain / (Lx Ly h_s)
};

SurfaceEstimate surface_height(const PackingProfile& p, const BedState& s, const PeriodicBox& box,
                               double grain_radius);

// Volume of the sphere (centre height c, radius r) inside the slab [a, b]:
//   V = π [(r² u − u³/3)] from u₁ = max(a − c, −r) to u₂ = min(b − c, r)
double sphere_slab_volume(double c, double r, double a, double b);

}  // namespace impactdem::bed
