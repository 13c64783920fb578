// GSL fits against data with known answers: synthetic lines and A + B/ρ
// curves with Gaussian noise, and a Katsuragi–Durian trajectory integrated
// independently (classical RK4, fine fixed step) from known k and d₁.
#include <gtest/gtest.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <cmath>

#include "study/fits.hpp"

using namespace impactdem;

namespace {
struct Rng {
  gsl_rng* r = gsl_rng_alloc(gsl_rng_mt19937);
  explicit Rng(unsigned long seed) { gsl_rng_set(r, seed); }
  ~Rng() { gsl_rng_free(r); }
  double normal(double sigma) { return gsl_ran_gaussian(r, sigma); }
};
}  // namespace

TEST(Fits, ExactLineIsRecoveredExactly) {
  const std::vector<double> x{5.3e-3, 6.3e-3, 7.3e-3, 8.3e-3, 9.3e-3};
  std::vector<double> y;
  for (double m : x) y.push_back(0.02 + 15.0 * m);
  const LinearFit f = fit_line(x, y);
  EXPECT_NEAR(f.slope, 15.0, 1e-9);
  EXPECT_NEAR(f.intercept, 0.02, 1e-12);
  EXPECT_NEAR(f.r2, 1.0, 1e-12);
  EXPECT_EQ(f.n, 5);
}

TEST(Fits, NoisyLineWithinItsStandardError) {
  // Over 200 seeded noisy lines the slope error is within 3σ at least 99%
  // of the time, and the reported σ matches the closed form
  // σ_slope = σ/sqrt(Σ(x − x̄)²) to within 20% on average.
  const std::vector<double> x{5.3e-3, 6.3e-3, 7.3e-3, 8.3e-3, 9.3e-3, 10.3e-3, 11.3e-3};
  const double slope = 12.0, intercept = 0.05, sigma = 2e-3;
  double sxx = 0.0, mean = 0.0;
  for (double v : x) mean += v / x.size();
  for (double v : x) sxx += (v - mean) * (v - mean);
  const double sigma_slope = sigma / std::sqrt(sxx);
  Rng rng(42);
  int within = 0;
  double mean_reported = 0.0;
  const int trials = 200;
  for (int k = 0; k < trials; ++k) {
    std::vector<double> y;
    for (double v : x) y.push_back(intercept + slope * v + rng.normal(sigma));
    const LinearFit f = fit_line(x, y);
    within += std::abs(f.slope - slope) < 3.0 * sigma_slope;
    mean_reported += f.slope_stderr / trials;
    EXPECT_EQ(f.residuals.size(), x.size());
  }
  EXPECT_GE(within, 0.99 * trials - 1);
  EXPECT_NEAR(mean_reported / sigma_slope, 1.0, 0.2);
}

TEST(Fits, InverseDensityCurve) {
  const std::vector<double> rho{125, 150, 200, 250, 300, 400, 500};  // kg/m³
  const double A = 0.05, B = 30.0;                                  // m, m·kg/m³
  Rng rng(7);
  std::vector<double> d;
  for (double r : rho) d.push_back(A + B / r + rng.normal(1e-3));
  const InverseDensityFit f = fit_inverse_density(rho, d);
  EXPECT_NEAR(f.A, A, 4.0 * f.A_stderr);
  EXPECT_NEAR(f.B, B, 4.0 * f.B_stderr);
  EXPECT_GT(f.B, 0.0);
  EXPECT_GT(f.r2, 0.95);
}

namespace {
// Independent integrator for the synthetic data: RK4 at a fixed 1 µs step.
std::vector<double> rk4_kd(double m, double g, double k, double d1, double u0, const std::vector<double>& t) {
  auto acc = [&](double z, double v) { return g - k / m * z - v * v / d1; };
  std::vector<double> out;
  double z = 0.0, v = u0, time = 0.0;
  const double h = 1e-6;
  for (double ti : t) {
    while (time < ti - 1e-12) {
      const double step = std::min(h, ti - time);
      const double k1z = v, k1v = acc(z, v);
      const double k2z = v + 0.5 * step * k1v, k2v = acc(z + 0.5 * step * k1z, v + 0.5 * step * k1v);
      const double k3z = v + 0.5 * step * k2v, k3v = acc(z + 0.5 * step * k2z, v + 0.5 * step * k2v);
      const double k4z = v + step * k3v, k4v = acc(z + step * k3z, v + step * k3v);
      z += step / 6.0 * (k1z + 2 * k2z + 2 * k3z + k4z);
      v += step / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
      time += step;
    }
    out.push_back(z);
  }
  return out;
}
}  // namespace

TEST(Fits, KatsuragiDurianReturnsItsParameters) {
  const double m = 0.0113, g = 9.8, k = 0.6, d1 = 0.08, u0 = 1.73;  // SI
  std::vector<double> t;
  for (int i = 0; i <= 400; ++i) t.push_back(i * 1e-3);
  const std::vector<double> z = rk4_kd(m, g, k, d1, u0, t);
  // The two integrators agree (rk8pd at 1e-12 vs RK4 at 1 µs): ≤ 1e-9 m.
  const std::vector<double> z_gsl = katsuragi_durian_trajectory(m, g, k, d1, u0, t);
  for (std::size_t i = 0; i < t.size(); ++i) ASSERT_NEAR(z_gsl[i], z[i], 1e-9);
  const KatsuragiDurianFit f = fit_katsuragi_durian(m, g, u0, t, z);
  ASSERT_TRUE(f.converged) << f.message;
  // Noise-free data: parameters back to 1e-5 relative (RK4 vs rk8pd differences only).
  EXPECT_NEAR(f.k, k, 1e-5 * k);
  EXPECT_NEAR(f.d1, d1, 1e-5 * d1);
}

TEST(Fits, KatsuragiDurianWithNoise) {
  const double m = 0.0083, g = 9.8, k = 0.9, d1 = 0.05, u0 = 1.19;
  std::vector<double> t;
  for (int i = 0; i <= 300; ++i) t.push_back(i * 1e-3);
  std::vector<double> z = rk4_kd(m, g, k, d1, u0, t);
  Rng rng(3);
  for (auto& v : z) v += rng.normal(2e-4);  // 0.2 mm: a tenth of a grain diameter
  const KatsuragiDurianFit f = fit_katsuragi_durian(m, g, u0, t, z);
  ASSERT_TRUE(f.converged) << f.message;
  EXPECT_NEAR(f.k, k, 4.0 * f.k_stderr + 1e-3 * k);
  EXPECT_NEAR(f.d1, d1, 4.0 * f.d1_stderr + 1e-3 * d1);
}
