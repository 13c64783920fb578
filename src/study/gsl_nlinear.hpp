#pragma once
// Owning handles of what a GSL nonlinear least-squares fit allocates — its
// trust-region workspace and the covariance matrix — freed on every way
// out of the fit, a throwing check included.
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <cstddef>
#include <memory>
#include <new>

namespace impactdem {

struct NlinearWorkspaceFree {
  void operator()(gsl_multifit_nlinear_workspace* w) const { gsl_multifit_nlinear_free(w); }
};
struct GslMatrixFree {
  void operator()(gsl_matrix* m) const { gsl_matrix_free(m); }
};
using NlinearWorkspace = std::unique_ptr<gsl_multifit_nlinear_workspace, NlinearWorkspaceFree>;
using GslMatrix = std::unique_ptr<gsl_matrix, GslMatrixFree>;

// The trust-region workspace for `fdf` (n residuals, p parameters) with
// GSL's default parameters; throws std::bad_alloc when GSL cannot allocate.
inline NlinearWorkspace trust_region_workspace(const gsl_multifit_nlinear_fdf& fdf) {
  const gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  NlinearWorkspace w(gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, fdf.n, fdf.p));
  if (!w) throw std::bad_alloc();
  return w;
}

// A rows × cols matrix; throws std::bad_alloc when GSL cannot allocate.
inline GslMatrix gsl_matrix_of(std::size_t rows, std::size_t cols) {
  GslMatrix m(gsl_matrix_alloc(rows, cols));
  if (!m) throw std::bad_alloc();
  return m;
}

}  // namespace impactdem
