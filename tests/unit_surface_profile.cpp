// The surface profile of the bed report: sphere–slab volumes, the
// packing-fraction profile and the free-surface height on a bed of known
// height and packing.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "bed/bed_random.hpp"
#include "bed/surface_profile.hpp"
#include "physics/sphere.hpp"

using namespace impactdem;
using namespace impactdem::bed;

TEST(SurfaceProfile, SphereSlabVolumesAddUpToTheSphere) {
  const double r = 1e-3, c = 0.0123;
  double sum = 0.0;
  for (int k = 0; k < 100; ++k) sum += sphere_slab_volume(c, r, k * 0.3e-3, (k + 1) * 0.3e-3);
  // exact up to rounding of ~10 terms: relative 1e-13
  EXPECT_NEAR(sum, sphere_volume(r), 1e-13 * sum);
  // a hemisphere
  EXPECT_NEAR(sphere_slab_volume(c, r, c, 1.0), 0.5 * sphere_volume(r), 1e-22);
  EXPECT_EQ(sphere_slab_volume(c, r, c + r, 1.0), 0.0);
}

TEST(SurfaceProfile, SimpleCubicColumnHasKnownHeightAndFraction) {
  // Simple cubic packing of spheres of radius R with spacing 2R: φ = π/6,
  // layers fill [0, 2R·layers] exactly, so h_s = 2R·layers within a slab.
  const double R = 1e-3;
  const int per = 10, layers = 60;
  BedState s;
  s.resize(per * per * layers);
  Index k = 0;
  for (int l = 0; l < layers; ++l)
    for (int i = 0; i < per; ++i)
      for (int j = 0; j < per; ++j, ++k) {
        s.id[k] = k;
        s.x[k] = Vec3((2 * i + 1) * R, (2 * j + 1) * R, (2 * l + 1) * R);
        s.radius[k] = R;
      }
  s.update_index_of_id();
  const PeriodicBox box{2 * R * per, 2 * R * per, 1.0};
  const PackingProfile p = packing_profile(s, box, 0.5 * R);
  const SurfaceEstimate e = surface_height(p, s, box, R);
  EXPECT_NEAR(e.bulk_fraction, std::numbers::pi / 6.0, 0.01);  // layering averages out over whole layers
  EXPECT_NEAR(e.height, 2 * R * layers, 0.5 * R);
  EXPECT_NEAR(e.global_fraction, std::numbers::pi / 6.0, 0.01);
}

TEST(SurfaceProfile, RandomLooseColumnFindsItsTop) {
  // Grains uniform in [R, h − R] (no layering): the half-bulk crossing sits
  // at h within a grain radius, and a few splashed grains far above do not
  // move it.
  const double R = 1e-3, h = 0.05;
  BedRandom r(1);
  const int n = 20000;
  BedState s;
  s.resize(n + 3);
  for (int k = 0; k < n + 3; ++k) {
    s.id[k] = k;
    s.x[k] = Vec3(0.03 * r.uniform(), 0.03 * r.uniform(), k < n ? R + (h - 2 * R) * r.uniform() : 0.2 + 0.01 * k / n);
    s.radius[k] = R;
  }
  s.update_index_of_id();
  const PeriodicBox box{0.03, 0.03, 1.0};
  const SurfaceEstimate e = surface_height(packing_profile(s, box, 0.5 * R), s, box, R);
  EXPECT_NEAR(e.height, h - R, 1.5 * R);
}
