#include "study/drag_fit.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "study/gsl_nlinear.hpp"

namespace impactdem {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

struct DragData {
  double mass, g;
  const std::vector<double>* u0;
  const std::vector<double>* depth;
  std::vector<double> weight_sqrt;  // 1/σ_i, or 1
};

// Residuals r_i = (D_model(u₀,i) − D_i)/σ_i in the parameter p = ln k (k > 0
// by construction, and D is smooth in ln k over decades).
int drag_residuals(const gsl_vector* p, void* params, gsl_vector* f) {
  const auto* d = static_cast<const DragData*>(params);
  const double k = std::exp(gsl_vector_get(p, 0));
  for (std::size_t i = 0; i < d->u0->size(); ++i)
    gsl_vector_set(f, i, (depth_linear_drag_depth(d->mass, d->g, k, (*d->u0)[i]) - (*d->depth)[i]) * d->weight_sqrt[i]);
  return GSL_SUCCESS;
}

// The starting k: the mean over the points of the k that puts each exactly on
// the model, k_i = (m u₀² + 2 m g D)/D² (the energy balance solved for k).
double initial_k(double mass, double g, const std::vector<double>& u0, const std::vector<double>& depth) {
  double sum = 0.0;
  for (std::size_t i = 0; i < u0.size(); ++i) sum += (mass * u0[i] * u0[i] + 2.0 * mass * g * depth[i]) / (depth[i] * depth[i]);
  return sum / static_cast<double>(u0.size());
}

void check_inputs(const std::vector<double>& u0, const std::vector<double>& depth, const std::vector<double>& sigma) {
  if (u0.size() != depth.size() || u0.size() < 2 || (!sigma.empty() && sigma.size() != u0.size()))
    throw std::invalid_argument("fit_depth_linear_drag: need ≥ 2 points (and one σ per point, or none)");
  for (double d : depth)
    if (!(std::isfinite(d) && d > 0.0)) throw std::invalid_argument("fit_depth_linear_drag: every D must be > 0");
  for (double s : sigma)
    if (!(std::isfinite(s) && s > 0.0)) throw std::invalid_argument("fit_depth_linear_drag: every σ must be finite and > 0");
}

}  // namespace

double depth_linear_drag_depth(double mass, double g, double k, double u0) {
  const double mg = mass * g;
  return (mg + std::sqrt(mg * mg + k * mass * u0 * u0)) / k;
}

DepthLinearDragFit fit_depth_linear_drag(double mass, double g, const std::vector<double>& u0,
                                         const std::vector<double>& depth, const std::vector<double>& sigma) {
  check_inputs(u0, depth, sigma);
  gsl_set_error_handler_off();
  DragData data{mass, g, &u0, &depth, std::vector<double>(u0.size(), 1.0)};
  for (std::size_t i = 0; i < sigma.size(); ++i) data.weight_sqrt[i] = 1.0 / sigma[i];
  DepthLinearDragFit out;
  out.n = static_cast<int>(u0.size());
  out.weighted = !sigma.empty();
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = drag_residuals;
  fdf.df = nullptr;  // finite-difference Jacobian (one column)
  fdf.fvv = nullptr;
  fdf.n = u0.size();
  fdf.p = 1;
  fdf.params = &data;
  const NlinearWorkspace workspace = trust_region_workspace(fdf);
  gsl_multifit_nlinear_workspace* w = workspace.get();
  double p0 = std::log(initial_k(mass, g, u0, depth));
  gsl_vector_view pv = gsl_vector_view_array(&p0, 1);
  int info = 0;
  const int init = gsl_multifit_nlinear_init(&pv.vector, &fdf, w);
  const int status = init == GSL_SUCCESS ? gsl_multifit_nlinear_driver(200, 1e-12, 1e-12, 1e-14, nullptr, nullptr, &info, w)
                                         : init;
  out.converged = status == GSL_SUCCESS;
  const double p = gsl_vector_get(gsl_multifit_nlinear_position(w), 0);
  double chi2 = 0.0;
  gsl_blas_ddot(gsl_multifit_nlinear_residual(w), gsl_multifit_nlinear_residual(w), &chi2);
  const GslMatrix covar = gsl_matrix_of(1, 1);
  gsl_multifit_nlinear_covar(gsl_multifit_nlinear_jac(w), 0.0, covar.get());
  const double var_p = gsl_matrix_get(covar.get(), 0, 0);
  if (!out.converged) throw std::runtime_error(std::string("fit_depth_linear_drag: ") + gsl_strerror(status));
  out.k = std::exp(p);
  // σ_k = k σ_p (first order in p = ln k); unweighted: σ_p² = s² (JᵀJ)⁻¹, s² = SSR/(n − 1)
  const double scale = out.weighted ? 1.0 : (out.n > 1 ? chi2 / (out.n - 1) : nan);
  out.k_stderr = out.k * std::sqrt(scale * var_p);
  out.chi2_reduced = out.weighted && out.n > 1 ? chi2 / (out.n - 1) : nan;
  double ss = 0.0;
  for (std::size_t i = 0; i < u0.size(); ++i) {
    out.residuals.push_back(depth[i] - depth_linear_drag_depth(mass, g, out.k, u0[i]));
    ss += out.residuals.back() * out.residuals.back();
  }
  out.rms = std::sqrt(ss / out.n);
  return out;
}

}  // namespace impactdem
