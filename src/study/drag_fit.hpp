#pragma once
// The depth-linear drag model (docs/validation.md, "Fig. 5 at the paper's
// scale"), fitted to the final depths D(u₀) of one projectile at several impact speeds. SI units.
//
//   m z̈ = m g − k z,   z(0) = 0, ż(0) = u₀   (z: depth, positive downward)
//
// The projectile stops (ż = 0) where the work of the resisting force equals
// the energy it brought: ½ k D² = ½ m u₀² + m g D, so
//
//   D(u₀) = [m g + √(m² g² + k m u₀²)] / k.
//
// One parameter, k [N/m]. Fitted by GSL nonlinear least squares (trust
// region) with weights 1/σ² where every point has a standard error, else
// unweighted with the error of k scaled by the scatter (s² = SSR/(n − 1)).
#include <vector>

namespace impactdem {

// D(u₀) of the model above.
double depth_linear_drag_depth(double mass, double g, double k, double u0);

struct DepthLinearDragFit {
  double k = 0.0, k_stderr = 0.0;  // [N/m]
  double rms = 0.0;                // RMS residual of D [m]
  double chi2_reduced = 0.0;       // weighted fits only (NaN otherwise, and for n = 1)
  bool weighted = false;
  bool converged = false;
  int n = 0;
  std::vector<double> residuals;   // D_i − D(u₀,i) [m]
};

// Needs ≥ 2 points with D > 0; sigma empty (unweighted) or one finite σ > 0
// per point (weighted).
DepthLinearDragFit fit_depth_linear_drag(double mass, double g, const std::vector<double>& u0,
                                         const std::vector<double>& depth, const std::vector<double>& sigma = {});

}  // namespace impactdem
