#pragma once
// Least-squares fits of the impact study (GSL), SI units throughout:
//   depth against mass (per speed):        D = slope·m + intercept
//   depth against grain density:           D = A + B/ρ       (linear in 1/ρ)
//   Katsuragi–Durian force law on z(t):    m z̈ = m g − k z − m ż²/d₁
// Standard errors are the usual ones of ordinary least squares, with the
// residual variance estimated from the scatter (s² = SSR/(n − p)).
#include <string>
#include <vector>

namespace impactdem {

struct LinearFit {
  double slope = 0.0, slope_stderr = 0.0;
  double intercept = 0.0, intercept_stderr = 0.0;
  double r2 = 0.0;
  int n = 0;
  std::vector<double> residuals;  // y − (intercept + slope x)
};

// y = intercept + slope·x by gsl_fit_linear. Needs n ≥ 2 distinct x; with
// n = 2 the standard errors are undefined (NaN).
LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

// Weighted least squares y = intercept + slope·x with weights w_i = 1/σ_i²
// (gsl_fit_wlinear; σ_i: the standard error of the ensemble mean at x_i).
// The parameter errors are GSL's covariance (XᵀWX)⁻¹, i.e. they take the σ_i
// as the true errors; χ² = Σ w_i r_i², χ²_red = χ²/(n − 2) says whether the
// line and the σ_i agree (≈ 1) — multiply the errors by √χ²_red to rescale.
// R² is the weighted one: 1 − Σ w r² / Σ w (y − ȳ_w)², ȳ_w = Σ w y / Σ w.
struct WeightedLinearFit {
  double slope = 0.0, slope_stderr = 0.0;
  double intercept = 0.0, intercept_stderr = 0.0;
  double r2 = 0.0;
  double chi2 = 0.0, chi2_reduced = 0.0;  // χ²_red NaN for n = 2
  int n = 0;
  std::vector<double> residuals;
};

// Needs n ≥ 2 distinct x and every σ_i finite and > 0.
WeightedLinearFit fit_line_weighted(const std::vector<double>& x, const std::vector<double>& y,
                                    const std::vector<double>& sigma);

struct InverseDensityFit {
  double A = 0.0, A_stderr = 0.0;  // [m]
  double B = 0.0, B_stderr = 0.0;  // [m·kg/m³]
  double r2 = 0.0;
  int n = 0;
  std::vector<double> residuals;
};

// D = A + B/ρ: a straight line in x = 1/ρ.
InverseDensityFit fit_inverse_density(const std::vector<double>& density, const std::vector<double>& depth);
// The same with weights 1/σ²: slope B, intercept A.
WeightedLinearFit fit_inverse_density_weighted(const std::vector<double>& density, const std::vector<double>& depth,
                                               const std::vector<double>& sigma);

struct KatsuragiDurianFit {
  double k = 0.0, k_stderr = 0.0;    // [N/m]
  double d1 = 0.0, d1_stderr = 0.0;  // [m]
  double rms = 0.0;                  // RMS residual of z [m]
  int n = 0;
  int iterations = 0;
  bool converged = false;
  std::string message;
};

// z(t) (depth, positive downward, z(0) = 0) under the Katsuragi–Durian law
// with ż(0) = u0, integrated by GSL odeiv2 (rk8pd, tight tolerance).
std::vector<double> katsuragi_durian_trajectory(double mass, double g, double k, double d1, double u0,
                                                const std::vector<double>& t);

// Fits k and d₁ to samples (t, z) of one impact (t from first touch, z ≥ 0)
// by GSL nonlinear least squares (trust region, Levenberg–Marquardt), with
// parameters p = (k/m, 1/d₁) for conditioning. Only samples up to the first
// time the measured speed drops to zero are used: the law has no static
// friction and would oscillate after rest.
KatsuragiDurianFit fit_katsuragi_durian(double mass, double g, double u0, const std::vector<double>& t,
                                        const std::vector<double>& z);

}  // namespace impactdem
