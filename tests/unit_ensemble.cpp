// Ensemble statistics, weighted fits and the Δt study's differences against
// numbers worked out by hand (the closed forms are in the comments; nothing
// here is computed by the code under test).
#include <gtest/gtest.h>

#include <cmath>

#include "study/dt_study.hpp"
#include "study/ensemble.hpp"
#include "study/fits.hpp"
#include "study/study_fits.hpp"

using namespace impactdem;

TEST(Ensemble, MeanSampleStandardDeviationAndStandardError) {
  // {1, 2, 3, 4}: mean 2.5, Σ(x − x̄)² = 2.25 + 0.25 + 0.25 + 2.25 = 5, sd = √(5/3), se = sd/2
  const EnsembleStats e = ensemble_stats({1.0, 2.0, 3.0, 4.0});
  EXPECT_EQ(e.n, 4);
  EXPECT_DOUBLE_EQ(e.mean, 2.5);
  EXPECT_NEAR(e.sd, std::sqrt(5.0 / 3.0), 1e-15);
  EXPECT_NEAR(e.se, std::sqrt(5.0 / 3.0) / 2.0, 1e-15);
  // One realisation: no spread.
  const EnsembleStats one = ensemble_stats({0.03});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.mean, 0.03);
  EXPECT_TRUE(std::isnan(one.sd));
  EXPECT_TRUE(std::isnan(one.se));
}

TEST(Ensemble, WeightedLineByHand) {
  // x = {0, 1, 2}, y = {1, 3, 2}, σ = {1, 1, 0.5} → w = {1, 1, 4}
  // S = 6, Sx = 9, Sxx = 17, Sy = 12, Sxy = 19, Δ = S·Sxx − Sx² = 21
  // slope b = (S·Sxy − Sx·Sy)/Δ = 6/21 = 2/7, intercept a = (Sxx·Sy − Sx·Sxy)/Δ = 33/21 = 11/7
  // σ_b² = S/Δ = 2/7, σ_a² = Sxx/Δ = 17/21
  // residuals −4/7, 8/7, −1/7; χ² = (16 + 64 + 4·1)/49 = 12/7; χ²_red = χ²/(3 − 2) = 12/7
  // weighted mean ȳ_w = Sy/S = 2; Σw(y − ȳ_w)² = 1 + 1 + 0 = 2; R²_w = 1 − (12/7)/2 = 1/7
  const WeightedLinearFit f = fit_line_weighted({0.0, 1.0, 2.0}, {1.0, 3.0, 2.0}, {1.0, 1.0, 0.5});
  EXPECT_NEAR(f.slope, 2.0 / 7.0, 1e-14);
  EXPECT_NEAR(f.intercept, 11.0 / 7.0, 1e-14);
  EXPECT_NEAR(f.slope_stderr, std::sqrt(2.0 / 7.0), 1e-14);
  EXPECT_NEAR(f.intercept_stderr, std::sqrt(17.0 / 21.0), 1e-14);
  EXPECT_NEAR(f.chi2, 12.0 / 7.0, 1e-14);
  EXPECT_NEAR(f.chi2_reduced, 12.0 / 7.0, 1e-14);
  EXPECT_NEAR(f.r2, 1.0 / 7.0, 1e-14);
  ASSERT_EQ(f.residuals.size(), 3u);
  EXPECT_NEAR(f.residuals[1], 8.0 / 7.0, 1e-14);
  EXPECT_EQ(f.n, 3);
  // A point without a standard error cannot be weighted.
  EXPECT_THROW(fit_line_weighted({0.0, 1.0}, {1.0, 2.0}, {1.0, std::nan("")}), std::invalid_argument);
}

TEST(Ensemble, WeightedInverseDensityByHand) {
  // ρ = {100, 200, 400} kg/m³ → x = 1/ρ = {0.01, 0.005, 0.0025}; D = A + B x with A = 0.02 m,
  // B = 3 m·kg/m³ exactly: D = {0.05, 0.035, 0.0275}; σ = 1 mm for all (w = 1e6):
  // S = 3e6, Sx = 0.0175e6, Sxx = (1e-4 + 2.5e-5 + 6.25e-6)e6 = 1.3125e-4·1e6,
  // Δ = S·Sxx − Sx² = 1e12 (3·1.3125e-4 − 3.0625e-4) = 1e12 · 8.75e-5 = 8.75e7
  // σ_B² = S/Δ = 3e6/8.75e7 = 0.0342857…; σ_A² = Sxx/Δ = 131.25/8.75e7 = 1.5e-6
  const WeightedLinearFit f = fit_inverse_density_weighted({100.0, 200.0, 400.0}, {0.05, 0.035, 0.0275},
                                                           {1e-3, 1e-3, 1e-3});
  EXPECT_NEAR(f.slope, 3.0, 1e-10);       // B
  EXPECT_NEAR(f.intercept, 0.02, 1e-13);  // A
  EXPECT_NEAR(f.slope_stderr, std::sqrt(3e6 / 8.75e7), 1e-12);
  EXPECT_NEAR(f.intercept_stderr, std::sqrt(1.5e-6), 1e-14);
  EXPECT_NEAR(f.chi2, 0.0, 1e-12);
}

namespace {
ImpactRecord run(double rho, double mass_g, double u, double dt, long long seed, double depth_cm) {
  ImpactRecord r;
  r.grain_density = rho;
  r.projectile_mass = mass_g * 1e-3;
  r.speed = u;
  r.dt = dt;
  r.bed_seed = seed;
  r.final_depth = depth_cm * 1e-2;
  r.at_rest = true;
  r.time_to_rest = 0.1;
  r.id = "s" + std::to_string(seed);
  return r;
}
}  // namespace

TEST(Ensemble, CasesGroupTheSeedsAndCountASeedOnce) {
  std::vector<ImpactRecord> runs{run(200, 0.72, 1.73, 5e-6, 1, 3.0), run(200, 0.72, 1.73, 5e-6, 2, 3.2),
                                 run(200, 0.72, 1.73, 5e-6, 2, 9.9),  // the same bed again: ignored
                                 run(200, 0.72, 1.73, 5e-6, 3, 3.4), run(200, 0.34, 1.73, 5e-6, 1, 2.0)};
  const auto g = group_cases(runs);
  ASSERT_EQ(g.size(), 2u);
  // sorted by mass: 0.34 g first
  EXPECT_EQ(g[0].depth.n, 1);
  EXPECT_EQ(g[1].depth.n, 3);
  // {3.0, 3.2, 3.4} cm: mean 3.2, sd 0.2, se 0.2/√3
  EXPECT_NEAR(g[1].depth.mean, 0.032, 1e-15);
  EXPECT_NEAR(g[1].depth.sd, 0.002, 1e-15);
  EXPECT_NEAR(g[1].depth.se, 0.002 / std::sqrt(3.0), 1e-15);
  EXPECT_EQ(g[1].at_rest, 3);
}

TEST(Ensemble, StudyFitsWeighTheMeansAndReportTheSpread) {
  // Two masses, three seeds each: means 3.2 and 4.2 cm, sd 0.2 and 0.4 cm.
  std::vector<ImpactRecord> runs;
  for (auto [s, d] : {std::pair{1, 3.0}, {2, 3.2}, {3, 3.4}}) runs.push_back(run(200, 0.34, 1.0, 5e-6, s, d));
  for (auto [s, d] : {std::pair{1, 3.8}, {2, 4.2}, {3, 4.6}}) runs.push_back(run(200, 0.72, 1.0, 5e-6, s, d));
  const StudyFits f = fit_study(runs);
  ASSERT_EQ(f.depth_vs_mass.size(), 1u);
  const MassFit& m = f.depth_vs_mass[0];
  ASSERT_TRUE(m.weighted);
  // Two points: the line goes through both means, slope (0.042 − 0.032)/(0.72e-3 − 0.34e-3) m/kg.
  const double slope = 0.01 / 0.38e-3;
  EXPECT_NEAR(m.weighted->slope, slope, 1e-9);
  EXPECT_NEAR(m.fit.slope, slope, 1e-9);
  // σ_slope² = σ₁² + σ₂² over Δm² for a two-point line: se = 0.2/√3, 0.4/√3 cm
  const double se1 = 0.002 / std::sqrt(3.0), se2 = 0.004 / std::sqrt(3.0);
  EXPECT_NEAR(m.weighted->slope_stderr, std::sqrt(se1 * se1 + se2 * se2) / 0.38e-3, 1e-9);
  EXPECT_EQ(m.points.n, (std::vector<int>{3, 3}));
  const auto j = fits_to_json(f);
  for (const char* k : {"slope", "slope_stderr", "intercept", "intercept_stderr", "r2", "n", "residuals", "mass",
                        "depth", "depth_se", "depth_sd", "n_per_point", "weighted", "unweighted"})
    EXPECT_TRUE(j["depth_vs_mass"][0].contains(k)) << k;
  EXPECT_TRUE(j["depth_vs_mass"][0]["weighted"].contains("chi2_reduced"));
  EXPECT_EQ(j["ensembles"].size(), 2u);
}

TEST(Ensemble, DtStudyPairsTheSeeds) {
  // Reference 1.25 µs: {3.00, 3.10, 2.90} cm; 5 µs on the same beds: {3.02, 3.13, 2.91} cm.
  // Paired differences {0.02, 0.03, 0.01} cm: mean 0.02, sd 0.01, se 0.01/√3 = 0.00577 → |0.02| > 2σ: distinguishable.
  // Unpaired: both sd ≈ 0.1 cm, σ_Δ = √(se² + se_ref²) ≈ 0.0835 cm → not distinguishable.
  std::vector<ImpactRecord> runs;
  const double ref[] = {3.00, 3.10, 2.90}, five[] = {3.02, 3.13, 2.91};
  for (int s = 0; s < 3; ++s) {
    runs.push_back(run(200, 0.34, 0.8, 1.25e-6, s, ref[s]));
    runs.push_back(run(200, 0.34, 0.8, 5e-6, s, five[s]));
  }
  const auto p = dt_study_points(runs);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_TRUE(p[0].is_reference);
  EXPECT_NEAR(p[1].paired.mean, 2e-4, 1e-15);
  EXPECT_NEAR(p[1].paired.sd, 1e-4, 1e-15);
  EXPECT_NEAR(p[1].paired.se, 1e-4 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(p[1].diff, 2e-4, 1e-15);
  // se_ref = 0.1 cm/√3; se_5 = sd{3.02, 3.13, 2.91}/√3 = 0.11 cm/√3
  EXPECT_NEAR(p[1].diff_se, std::sqrt((1e-6 + 1.21e-6) / 3.0), 1e-12);
  EXPECT_TRUE(p[1].distinguishable);
  // Without the pairing (other seeds at 5 µs) the same numbers are not distinguishable.
  for (auto& r : runs)
    if (r.dt == 5e-6) r.bed_seed += 10;
  const auto q = dt_study_points(runs);
  EXPECT_EQ(q[1].paired.n, 0);
  EXPECT_FALSE(q[1].distinguishable);
}
