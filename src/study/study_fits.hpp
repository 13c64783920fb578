#pragma once
// The study's fits over a set of impact runs (fits.json, issue 4 §3):
//   depth_vs_mass            per (grain density, speed): D = slope·m + intercept
//   depth_vs_inverse_density per (mass, speed):          D = A + B/ρ
//   katsuragi_durian         per run: k and d₁ of m z̈ = m g − k z − m ż²/d₁
// Groups with fewer than 2 distinct x values are skipped.
#include <nlohmann/json.hpp>
#include <vector>

#include "study/fits.hpp"
#include "study/impact_record.hpp"

namespace impactdem {

struct MassFit {
  double grain_density, speed;
  LinearFit fit;
  std::vector<double> mass, depth;
};
struct DensityFit {
  double mass, speed;
  InverseDensityFit fit;
  std::vector<double> density, depth;
};
struct RunKdFit {
  const ImpactRecord* run;
  KatsuragiDurianFit fit;
};

struct StudyFits {
  std::vector<MassFit> depth_vs_mass;
  std::vector<DensityFit> depth_vs_inverse_density;
  std::vector<RunKdFit> katsuragi_durian;
};

// Every run given takes part (the Δt study keeps its runs in their own directory).
StudyFits fit_study(const std::vector<ImpactRecord>& runs, double g = 9.8);
nlohmann::json fits_to_json(const StudyFits& f);

}  // namespace impactdem
