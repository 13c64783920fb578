// The geometry of the bench's stacked bed (bench/bench_stack.hpp): the lift
// that makes two sets of spheres just touch, the mean gap it leaves, and a
// stack of copies of a small tile — no overlap anywhere, every id once, the
// velocities that close each interface at the same speed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "physics/sphere.hpp"
#include "bench/bench_stack.hpp"

namespace impactdem::bed {
namespace {

constexpr double kR = 1.0;  // the geometry has no units of its own: radius 1

void put(BedState& s, Index k, const Vec3& x) {
  s.id[k] = k;
  s.x[k] = x;
  s.radius[k] = kR;
  s.mass[k] = 1.0;
  s.inertia[k] = 0.4;
}

TEST(BenchStack, LiftOfTwoSpheresIsTheirContactHeightPlusTheClearance) {
  // lower sphere at the origin's column, upper one ρ to the side: they touch
  // when their centres are √((2R)² − ρ²) apart in z
  PeriodicBox box{20.0, 20.0, 10.0};
  BedState s;
  s.resize(2);
  const double rho = 1.2;
  put(s, 0, Vec3(5.0, 5.0, 1.0));
  put(s, 1, Vec3(5.0 + rho, 5.0, 1.0));
  const StackFit fit = fit_above(s, {0}, 0.0, {1}, box);
  EXPECT_NEAR(fit.lift, std::sqrt(4.0 - rho * rho) + 1e-3, 1e-14);
}

TEST(BenchStack, LiftSeesThePeriodicImage) {
  // 0.1 from either side of x = 0 is 0.2 apart through the period
  PeriodicBox box{20.0, 20.0, 10.0};
  BedState s;
  s.resize(2);
  put(s, 0, Vec3(0.1, 5.0, 1.0));
  put(s, 1, Vec3(19.9, 5.0, 1.0));
  const StackFit fit = fit_above(s, {0}, 0.0, {1}, box);
  EXPECT_NEAR(fit.lift, std::sqrt(4.0 - 0.04) + 1e-3, 1e-12);
}

TEST(BenchStack, MeanGapOfSquareLayersOnTheSurfaceGrid) {
  // A square layer of spacing 2R on a square layer: every upper sphere sits
  // 2R + ε above a lower one. The surface grid (spacing R/2) samples each
  // disc at ρ² = 0 (once), R²/4 (4 times), R²/2 (4 times), and the gap at a
  // point is 2R + ε − 2√(R² − ρ²).
  PeriodicBox box{8.0, 8.0, 10.0};
  BedState s;
  s.resize(32);
  std::vector<Index> lower, upper;
  Index k = 0;
  for (int layer = 0; layer < 2; ++layer)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        put(s, k, Vec3(2.0 * i, 2.0 * j, 1.0 + 2.0 * layer));
        (layer == 0 ? lower : upper).push_back(k++);
      }
  const StackFit fit = fit_above(s, lower, 0.0, upper, box);
  const double eps = 1e-3;
  EXPECT_NEAR(fit.lift, eps, 1e-14);  // already touching: only the clearance
  const double sampled = (1.0 + 4.0 * std::sqrt(0.75) + 4.0 * std::sqrt(0.5)) / 9.0;
  EXPECT_NEAR(fit.mean_gap, 2.0 + eps - 2.0 * sampled, 1e-12);
}

// A small tile: a jittered cubic lattice (spacing 2.2 R, jitter ±0.09 R per
// axis, so no two spheres overlap), 8 × 8 × 10 grains, ids shuffled.
BedState small_tile(PeriodicBox& box) {
  const int m = 8, layers = 10;
  const double a = 2.2;
  box = PeriodicBox{m * a, m * a, 20.0};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> jitter(-0.09, 0.09);
  BedState s;
  s.resize(m * m * layers);
  std::vector<Index> ids(s.size());
  for (Index k = 0; k < s.size(); ++k) ids[k] = k;
  std::shuffle(ids.begin(), ids.end(), rng);
  Index k = 0;
  for (int l = 0; l < layers; ++l)
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j, ++k) {
        put(s, k, Vec3(a * i + jitter(rng), a * j + jitter(rng), 1.0 + 0.1 + a * l + jitter(rng)));
        s.id[k] = ids[k];
      }
  return s;
}

TEST(BenchStack, CopiesNeverOverlapAndTheWorstPairJustTouches) {
  PeriodicBox box;
  const BedState tile = small_tile(box);
  const Index n = tile.size();
  const int k = 3;
  const TileStack st = stack_tile(tile, box, k, 0.9);
  const BedState& s = st.state;
  ASSERT_EQ(s.size(), k * n);
  EXPECT_EQ(st.crust, 64);  // round(0.1 × 640)

  // every id 0 … k n − 1 exactly once
  std::vector<Index> ids(s.id.begin(), s.id.end());
  std::sort(ids.begin(), ids.end());
  for (Index i = 0; i < k * n; ++i) ASSERT_EQ(ids[i], i);

  // no overlap anywhere; between neighbouring parts the closest pair is
  // within the clearance (10⁻³ R along z, less along the line of centres)
  double closest_between_parts = 1e300;
  for (Index i = 0; i < s.size(); ++i)
    for (Index j = i + 1; j < s.size(); ++j) {
      const double gap = box.separation(s.x[i], s.x[j]).norm() - 2.0 * kR;
      ASSERT_GT(gap, 0.0) << "grains " << i << " (part " << st.part[i] << ") and " << j << " (part " << st.part[j]
                          << ") overlap";
      if (st.part[i] != st.part[j]) closest_between_parts = std::min(closest_between_parts, gap);
    }
  EXPECT_LE(closest_between_parts, 1e-3);

  // at rest; the cap holds k c grains; copy c comes down by c D
  Index cap = 0;
  for (Index i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s.v[i], Vec3::Zero());
    cap += st.part[i] == k;
  }
  EXPECT_EQ(cap, k * st.crust);
  ASSERT_EQ(st.closing.size(), static_cast<std::size_t>(k + 1));
  EXPECT_EQ(st.closing[0], 0.0);
  EXPECT_GE(st.closing[1], 0.0);
  for (int c = 2; c < k; ++c) EXPECT_EQ(st.closing[c], c * st.closing[1]);
  EXPECT_GE(st.closing[k], st.closing[k - 1]);
  EXPECT_GT(st.copy_fit.mean_gap, 0.0);
}

TEST(BenchStack, BulkFractionOfALatticeIsItsOwn) {
  // Square layers (spacing a = 2.2 R) stacked b = 4 R apart from z = 4 R:
  // φ = (4/3)π R³ / (a² b). With the top layer as the crust (q = 0.9 of 10
  // layers) the bed's top is at 36 R and the bulk band [6 R, 30 R) holds
  // exactly the six layers 8 R … 28 R over 24 R = 6 b.
  const int m = 8, layers = 10;
  const double a = 2.2, b = 4.0;
  PeriodicBox box{m * a, m * a, 50.0};
  BedState s;
  s.resize(m * m * layers);
  Index k = 0;
  for (int l = 0; l < layers; ++l)
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j, ++k) put(s, k, Vec3(a * i, a * j, 4.0 + b * l));
  const TileStack st = stack_tile(s, box, 2, 0.9);
  EXPECT_NEAR(st.bulk_fraction, sphere_volume(1.0) / (a * a * b), 1e-12);
}

TEST(BenchStack, RefusesMoreCrustThanTheTileHolds) {
  PeriodicBox box;
  const BedState tile = small_tile(box);
  // 10 % crust × 11 copies = 110 % of the tile
  EXPECT_THROW(stack_tile(tile, box, 11, 0.9), std::invalid_argument);
  EXPECT_THROW(stack_tile(tile, box, 1, 0.9), std::invalid_argument);
}

}  // namespace
}  // namespace impactdem::bed
