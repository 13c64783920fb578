// The depth-linear drag model of src/study/drag_fit.hpp against answers that
// do not come from its code: a hand-computed depth, the energy balance, an
// independent integration of m z̈ = m g − k z, and the parameter error of a
// weighted fit worked out from the implicit derivative of D(k).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "study/drag_fit.hpp"

using namespace impactdem;

namespace {

constexpr double g = 9.8;

// Stopping depth of m z̈ = m g − k z from z = 0, ż = u0 > 0 by velocity
// Verlet with a fine step, the turning point found by linear interpolation of
// ż between the two steps around its sign change.
double integrated_depth(double m, double k, double u0) {
  const double dt = 1e-7;
  double z = 0.0, v = u0, a = g - k / m * z;
  for (;;) {
    const double z1 = z + v * dt + 0.5 * a * dt * dt;
    const double a1 = g - k / m * z1;
    const double v1 = v + 0.5 * (a + a1) * dt;
    if (v1 <= 0.0 && z1 > 0.0) return z + (z1 - z) * v / (v - v1);
    z = z1, v = v1, a = a1;
  }
}

}  // namespace

TEST(DepthLinearDrag, DepthMatchesAHandComputedValueAndTheEnergyBalance) {
  // m = 11.3 g, k = 2 N/m, u0 = 1.73 m/s: mg = 0.11074 N, m²g² = 0.0122633,
  // k m u0² = 0.0676395, D = (0.11074 + √0.0799028)/2 = 0.196706 m.
  const double m = 0.0113, k = 2.0, u0 = 1.73;
  const double d = depth_linear_drag_depth(m, g, k, u0);
  EXPECT_NEAR(d, 0.196706, 1e-6);
  // ½ k D² = ½ m u0² + m g D
  EXPECT_NEAR(0.5 * k * d * d, 0.5 * m * u0 * u0 + m * g * d, 1e-12);
  // Released at rest: twice the static depth mg/k.
  EXPECT_NEAR(depth_linear_drag_depth(m, g, k, 0.0), 2.0 * m * g / k, 1e-15);
}

TEST(DepthLinearDrag, RecoversKFromAnIndependentIntegrationAtTheFiveSpeeds) {
  const double m = 0.0113, k_true = 1.4;
  const std::vector<double> u0{0.0, 0.8, 1.19, 1.49, 1.73};
  std::vector<double> d;
  for (double u : u0) d.push_back(u > 0.0 ? integrated_depth(m, k_true, u) : 2.0 * m * g / k_true);
  const DepthLinearDragFit f = fit_depth_linear_drag(m, g, u0, d);
  ASSERT_TRUE(f.converged);
  EXPECT_FALSE(f.weighted);
  EXPECT_NEAR(f.k, k_true, 1e-5 * k_true);
  EXPECT_LT(f.rms, 1e-7);
  EXPECT_EQ(f.n, 5);
}

TEST(DepthLinearDrag, WeightedErrorOfKIsTheOneFromTheDerivativeOfD) {
  // Exact points with equal σ: the fit sits on k_true, and GSL's covariance
  // gives σ_k = σ / √(Σ (∂D_i/∂k)²). From ½ k D² = ½ m u0² + m g D:
  // ½ D² + (k D − m g) ∂D/∂k = 0, so ∂D/∂k = −D² / (2 (k D − m g)).
  const double m = 0.0083, k_true = 0.9, sigma = 2e-3;
  const std::vector<double> u0{0.8, 1.19, 1.49, 1.73};
  std::vector<double> d, s(u0.size(), sigma);
  double sum = 0.0;
  for (double u : u0) {
    const double di = integrated_depth(m, k_true, u);
    d.push_back(di);
    const double dd = -di * di / (2.0 * (k_true * di - m * g));
    sum += dd * dd;
  }
  const DepthLinearDragFit f = fit_depth_linear_drag(m, g, u0, d, s);
  ASSERT_TRUE(f.converged);
  EXPECT_TRUE(f.weighted);
  EXPECT_NEAR(f.k, k_true, 1e-5);
  EXPECT_NEAR(f.k_stderr, sigma / std::sqrt(sum), 1e-3 * sigma / std::sqrt(sum));
  EXPECT_LT(f.chi2_reduced, 1e-6);  // exact points: χ² ≈ 0
}

TEST(DepthLinearDrag, RefusesTooFewOrNonPositiveDepths) {
  EXPECT_THROW(fit_depth_linear_drag(0.01, g, {1.0}, {0.1}), std::invalid_argument);
  EXPECT_THROW(fit_depth_linear_drag(0.01, g, {1.0, 1.5}, {0.1, 0.0}), std::invalid_argument);
  EXPECT_THROW(fit_depth_linear_drag(0.01, g, {1.0, 1.5}, {0.1, 0.2}, {0.01}), std::invalid_argument);
}
