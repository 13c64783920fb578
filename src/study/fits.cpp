#include "study/fits.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_odeiv2.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "study/ensemble.hpp"
#include "study/gsl_nlinear.hpp"

namespace impactdem {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// GSL's default handler aborts the process; we check every return code instead.
const bool gsl_handler_off = [] {
  gsl_set_error_handler_off();
  return true;
}();

// Every GSL return code goes through here.
void gsl_check(int status, const char* call) {
  if (status != GSL_SUCCESS) throw std::runtime_error(std::string(call) + ": " + gsl_strerror(status));
}

double r_squared(const std::vector<double>& y, const std::vector<double>& residuals) {
  const double mean = sample_mean(y);
  double ss_tot = 0.0, ss_res = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    ss_tot += (y[i] - mean) * (y[i] - mean);
    ss_res += residuals[i] * residuals[i];
  }
  // R² = 1 − SS_res/SS_tot
  return ss_tot > 0.0 ? 1.0 - ss_res / ss_tot : nan;
}

}  // namespace

LinearFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) throw std::invalid_argument("fit_line: need ≥ 2 points");
  LinearFit f;
  f.n = static_cast<int>(x.size());
  double cov00, cov01, cov11, sumsq;
  gsl_check(gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &f.intercept, &f.slope, &cov00, &cov01, &cov11,
                           &sumsq),
            "gsl_fit_linear");
  // GSL scales the covariance by s² = SSR/(n − 2); with n = 2 it is undefined.
  f.intercept_stderr = f.n > 2 ? std::sqrt(cov00) : nan;
  f.slope_stderr = f.n > 2 ? std::sqrt(cov11) : nan;
  for (std::size_t i = 0; i < x.size(); ++i) f.residuals.push_back(y[i] - (f.intercept + f.slope * x[i]));
  f.r2 = r_squared(y, f.residuals);
  return f;
}

WeightedLinearFit fit_line_weighted(const std::vector<double>& x, const std::vector<double>& y,
                                    const std::vector<double>& sigma) {
  if (x.size() != y.size() || x.size() != sigma.size() || x.size() < 2)
    throw std::invalid_argument("fit_line_weighted: need ≥ 2 points, each with its σ");
  std::vector<double> w;
  for (double s : sigma) {
    if (!(std::isfinite(s) && s > 0.0)) throw std::invalid_argument("fit_line_weighted: every σ must be finite and > 0");
    w.push_back(1.0 / (s * s));
  }
  WeightedLinearFit f;
  f.n = static_cast<int>(x.size());
  double cov00, cov01, cov11;
  gsl_check(gsl_fit_wlinear(x.data(), 1, w.data(), 1, y.data(), 1, x.size(), &f.intercept, &f.slope, &cov00, &cov01,
                            &cov11, &f.chi2),
            "gsl_fit_wlinear");
  f.intercept_stderr = std::sqrt(cov00);
  f.slope_stderr = std::sqrt(cov11);
  f.chi2_reduced = f.n > 2 ? f.chi2 / (f.n - 2) : nan;
  double sw = 0.0, swy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) sw += w[i], swy += w[i] * y[i];
  const double ybar = swy / sw;
  double ss_tot = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    f.residuals.push_back(y[i] - (f.intercept + f.slope * x[i]));
    ss_tot += w[i] * (y[i] - ybar) * (y[i] - ybar);
  }
  f.r2 = ss_tot > 0.0 ? 1.0 - f.chi2 / ss_tot : nan;
  return f;
}

WeightedLinearFit fit_inverse_density_weighted(const std::vector<double>& density, const std::vector<double>& depth,
                                               const std::vector<double>& sigma) {
  std::vector<double> inv;
  for (double rho : density) {
    if (!(rho > 0.0)) throw std::invalid_argument("fit_inverse_density_weighted: densities must be > 0");
    inv.push_back(1.0 / rho);
  }
  return fit_line_weighted(inv, depth, sigma);
}

InverseDensityFit fit_inverse_density(const std::vector<double>& density, const std::vector<double>& depth) {
  std::vector<double> inv;
  for (double rho : density) {
    if (!(rho > 0.0)) throw std::invalid_argument("fit_inverse_density: densities must be > 0");
    inv.push_back(1.0 / rho);
  }
  const LinearFit line = fit_line(inv, depth);
  InverseDensityFit f;
  f.A = line.intercept;
  f.A_stderr = line.intercept_stderr;
  f.B = line.slope;
  f.B_stderr = line.slope_stderr;
  f.r2 = line.r2;
  f.n = line.n;
  f.residuals = line.residuals;
  return f;
}

namespace {

struct KdParams {
  double g, k_over_m, inv_d1;
};

// y = (z, ż):  z̈ = g − (k/m) z − ż²/d₁
int kd_rhs(double, const double y[], double dydt[], void* params) {
  const auto* p = static_cast<const KdParams*>(params);
  dydt[0] = y[1];
  dydt[1] = p->g - p->k_over_m * y[0] - p->inv_d1 * y[1] * y[1];
  return GSL_SUCCESS;
}

// z at the times t; false (z cut short) if the integrator fails — e.g. a
// trial step of the fit with a drag term that makes ż blow up.
bool integrate_kd(const KdParams& p, double u0, const std::vector<double>& t, std::vector<double>& z) {
  gsl_odeiv2_system sys = {kd_rhs, nullptr, 2, const_cast<KdParams*>(&p)};
  gsl_odeiv2_driver* d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6, 1e-12, 1e-12);
  double y[2] = {0.0, u0};
  double time = 0.0;
  z.clear();
  z.reserve(t.size());
  bool ok = true;
  for (double ti : t) {
    if (ti > time && gsl_odeiv2_driver_apply(d, &time, ti, y) != GSL_SUCCESS) {
      ok = false;
      break;
    }
    z.push_back(y[0]);
  }
  gsl_odeiv2_driver_free(d);
  return ok;
}

struct KdData {
  double g, u0;
  const std::vector<double>* t;
  const std::vector<double>* z;
};

int kd_residuals(const gsl_vector* x, void* data, gsl_vector* f) {
  const auto* d = static_cast<const KdData*>(data);
  const KdParams p{d->g, gsl_vector_get(x, 0), gsl_vector_get(x, 1)};
  std::vector<double> model;
  integrate_kd(p, d->u0, *d->t, model);
  // Where the model could not be integrated the residual is a metre: the
  // trust region rejects that step and shrinks.
  for (std::size_t i = 0; i < d->t->size(); ++i)
    gsl_vector_set(f, i, i < model.size() && std::isfinite(model[i]) ? model[i] - (*d->z)[i] : 1.0);
  return GSL_SUCCESS;
}

}  // namespace

std::vector<double> katsuragi_durian_trajectory(double mass, double g, double k, double d1, double u0,
                                                const std::vector<double>& t) {
  std::vector<double> z;
  if (!integrate_kd({g, k / mass, 1.0 / d1}, u0, t, z))
    throw std::runtime_error("katsuragi_durian_trajectory: gsl_odeiv2_driver_apply failed");
  return z;
}

KatsuragiDurianFit fit_katsuragi_durian(double mass, double g, double u0, const std::vector<double>& t,
                                        const std::vector<double>& z) {
  KatsuragiDurianFit out;
  // Use the samples up to the first stop (ż ≤ 0 after the start).
  std::vector<double> tt, zz;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 1 && z[i] <= z[i - 1] && t[i] > 0.0) break;
    tt.push_back(t[i]);
    zz.push_back(z[i]);
  }
  out.n = static_cast<int>(tt.size());
  if (out.n < 5) {
    out.message = "fewer than 5 samples before rest";
    return out;
  }
  // Initial guess: the static balance m g = k D at the final depth, and a
  // drag length of the order of the depth.
  const double depth = zz.back() > 0.0 ? zz.back() : 1e-3;
  double x0[2] = {g / depth, 1.0 / depth};
  KdData data{g, u0, &tt, &zz};
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = kd_residuals;
  fdf.df = nullptr;  // finite-difference Jacobian
  fdf.fvv = nullptr;
  fdf.n = tt.size();
  fdf.p = 2;
  fdf.params = &data;
  const NlinearWorkspace workspace = trust_region_workspace(fdf);
  gsl_multifit_nlinear_workspace* w = workspace.get();
  gsl_vector_view xv = gsl_vector_view_array(x0, 2);
  int info = 0;
  gsl_check(gsl_multifit_nlinear_init(&xv.vector, &fdf, w), "gsl_multifit_nlinear_init");
  const int status = gsl_multifit_nlinear_driver(200, 1e-10, 1e-10, 1e-12, nullptr, nullptr, &info, w);
  out.converged = status == GSL_SUCCESS;
  out.message = out.converged ? "converged" : gsl_strerror(status);
  out.iterations = static_cast<int>(gsl_multifit_nlinear_niter(w));
  const gsl_vector* x = gsl_multifit_nlinear_position(w);
  const gsl_vector* f = gsl_multifit_nlinear_residual(w);
  double chisq = 0.0;
  gsl_blas_ddot(f, f, &chisq);
  const GslMatrix covar = gsl_matrix_of(2, 2);
  gsl_check(gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, covar.get()), "gsl_multifit_nlinear_covar");
  // Covariance scaled by s² = χ²/(n − p)
  const double s2 = out.n > 2 ? chisq / (out.n - 2) : nan;
  const double p0 = gsl_vector_get(x, 0), p1 = gsl_vector_get(x, 1);
  const double sp0 = std::sqrt(s2 * gsl_matrix_get(covar.get(), 0, 0));
  const double sp1 = std::sqrt(s2 * gsl_matrix_get(covar.get(), 1, 1));
  // k = m p0, d₁ = 1/p1 (first-order error propagation: σ_d₁ = σ_p1/p1²)
  out.k = mass * p0;
  out.k_stderr = mass * sp0;
  out.d1 = 1.0 / p1;
  out.d1_stderr = sp1 / (p1 * p1);
  out.rms = std::sqrt(chisq / out.n);
  return out;
}

}  // namespace impactdem
