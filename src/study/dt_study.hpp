#pragma once
// The Δt study with uncertainties (docs/impact.md, "The Δt study"): one case
// run on the same bed seeds at several Δt. Per Δt the ensemble of D; its
// difference from the smallest Δt (the reference)
//   unpaired: Δ = D̄ − D̄_ref,             σ_Δ = √(se² + se_ref²)
//   paired:   Δ_s = D_s − D_ref,s over the seeds run at both, mean ± se of Δ_s
// (the paired one cancels the bed-to-bed scatter the two share). A Δt is
// called distinguishable from the reference when |Δ| > 2σ — paired where at
// least two seeds are common, else unpaired.
#include <vector>

#include "study/ensemble.hpp"
#include "study/impact_record.hpp"

namespace impactdem {

struct DtPoint {
  double dt = 0.0;                       // s
  EnsembleStats depth;                   // D over the seeds [m]
  double wall_seconds = 0.0;             // mean wall time per run [s]
  double diff = 0.0, diff_se = 0.0;      // unpaired Δ and σ_Δ [m]
  EnsembleStats paired;                  // Δ_s over the common seeds [m]
  bool distinguishable = false;          // |Δ| > 2σ (paired if ≥ 2 common seeds)
  bool is_reference = false;
};

// `runs`: one case at ≥ 2 Δt (any seeds). Sorted by Δt ascending; the first
// is the reference.
std::vector<DtPoint> dt_study_points(const std::vector<ImpactRecord>& runs);

}  // namespace impactdem
