#pragma once
// The study across laws (docs/validation.md, "The study across laws"): one
// case — grain density, mass, speed, Δt — run with several contact laws,
// each on its own beds of the same seeds. Per law the ensemble of D and its
// difference from the paper law's
//   Δ = D̄_law − D̄_paper,  σ_Δ = √(se_law² + se_paper²)
// (unpaired: a law grows its own bed from a seed, so the seeds' beds are not
// the same packing and pairing them cancels nothing). A law is called
// distinguishable from the paper's when |Δ| > 2σ_Δ.
#include <string>
#include <vector>

#include "study/ensemble.hpp"
#include "study/impact_record.hpp"

namespace impactdem {

struct LawPoint {
  std::string model;             // "paper", "spring_dashpot", …
  std::string contact_keys;      // the law's [contact] keys, as one run recorded them
  EnsembleStats depth;           // D over the seeds [m]
  EnsembleStats time_to_rest;    // of the runs at rest [s]
  double wall_seconds = 0.0;     // mean wall time per run [s]
  double diff = 0.0, diff_se = 0.0;  // Δ and σ_Δ [m] (0 for the paper law)
  bool distinguishable = false;  // |Δ| > 2σ_Δ
  bool is_reference = false;     // the paper law
};

// `runs`: one case (any seeds) with the paper law and at least one other.
// The paper law first, the others in the order of their names.
std::vector<LawPoint> law_study_points(const std::vector<ImpactRecord>& runs);

}  // namespace impactdem
