#pragma once
// The study's fits over a set of impact runs (fits.json, docs/impact.md):
//   ensembles                per case (grain density, mass, speed, Δt):
//                            mean D, sd, se, N over the bed seeds
//   depth_vs_mass            per (grain density, speed): D = slope·m + intercept
//   depth_vs_inverse_density per (mass, speed):          D = A + B/ρ
//   katsuragi_durian         per run: k and d₁ of m z̈ = m g − k z − m ż²/d₁
//   katsuragi_durian_ensemble per case: k and d₁ as mean ± sd over the seeds
//   depth_linear_drag        per (grain density, mass): k of D(u₀) = [mg + √(m²g² + k m u₀²)]/k
//                            (study/drag_fit.hpp) over the speeds
// The D fits are on the ensemble means: unweighted (the top-level fields, as
// before ensembles, and "unweighted") and weighted by 1/se² ("weighted",
// null where a point has N < 2 and so no standard error).
// Groups with fewer than 2 distinct x values are skipped.
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "study/drag_fit.hpp"
#include "study/ensemble.hpp"
#include "study/fits.hpp"
#include "study/impact_record.hpp"

namespace impactdem {

// The points of one D fit: ensemble means with their spread.
struct FitPoints {
  std::vector<double> x;               // mass [kg] or grain density [kg/m³]
  std::vector<double> depth, sd, se;   // mean D, its sd and se [m]
  std::vector<int> n;                  // realisations per point
  bool all_have_se() const;
};

struct MassFit {
  double grain_density, speed;
  LinearFit fit;                            // unweighted, on the means
  std::optional<WeightedLinearFit> weighted;
  FitPoints points;                         // x = mass
  std::vector<double> mass, depth;          // = points.x, points.depth
};
struct DensityFit {
  double mass, speed;
  InverseDensityFit fit;                    // unweighted, on the means
  std::optional<WeightedLinearFit> weighted;  // slope B, intercept A
  FitPoints points;                         // x = grain density
  std::vector<double> density, depth;       // = points.x, points.depth
};
struct RunKdFit {
  const ImpactRecord* run;
  KatsuragiDurianFit fit;
};
struct CaseKd {
  std::size_t group;    // index into StudyFits::cases
  EnsembleStats k, d1;  // over the converged fits of the group's runs
};

struct DragFit {
  double grain_density, mass, dt;
  double g;                // [m/s²] the fit's gravity
  DepthLinearDragFit fit;  // weighted by 1/se² where every speed has N ≥ 2
  FitPoints points;        // x = speed u₀
};

struct StudyFits {
  std::vector<CaseGroup> cases;
  std::vector<MassFit> depth_vs_mass;
  std::vector<DensityFit> depth_vs_inverse_density;
  std::vector<RunKdFit> katsuragi_durian;
  std::vector<CaseKd> katsuragi_durian_ensemble;
  std::vector<DragFit> depth_linear_drag;
};

// Every run given takes part (the caller leaves the Δt study's other Δt out).
// The result points into `runs`: keep them alive.
StudyFits fit_study(const std::vector<ImpactRecord>& runs, double g = 9.8);
nlohmann::json fits_to_json(const StudyFits& f);
nlohmann::json ensemble_to_json(const EnsembleStats& e);

}  // namespace impactdem
