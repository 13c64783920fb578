#pragma once
// Ensembles of realisations (docs/impact.md, "Ensembles"): the runs of one
// case — same grain density, projectile mass, speed and Δt — on beds of
// different seeds, and their statistics.
//   mean  x̄ = Σ x_i / N
//   sd    s = √(Σ (x_i − x̄)² / (N − 1))     (sample standard deviation)
//   se    s/√N                              (standard error of the mean)
// With N = 1 the spread is unknown: sd and se are NaN. Both sums run in
// order in double (GSL's gsl_stats_mean / gsl_stats_sd keep a running mean
// in long double and give other last bits, which the study's files would
// show).
#include <vector>

#include "study/impact_record.hpp"

namespace impactdem {

struct EnsembleStats {
  int n = 0;
  double mean = 0.0, sd = 0.0, se = 0.0;
};

// x̄ = Σ x_i / N (NaN for no values): the one mean of the study (the
// ensembles, R² of the fits).
double sample_mean(const std::vector<double>& values);

EnsembleStats ensemble_stats(const std::vector<double>& values);

struct CaseGroup {
  double grain_density = 0.0, projectile_mass = 0.0, speed = 0.0, dt = 0.0;  // SI
  std::vector<const ImpactRecord*> runs;  // one per bed seed, ascending seed
  EnsembleStats depth;                    // of final_depth [m]
  EnsembleStats time_to_rest;             // of the runs at rest [s]
  int at_rest = 0;                        // runs that ended at rest
};

// Groups runs by (grain density, mass, speed, Δt); a seed seen twice in a
// group (the same bed reached through two sweep files) counts once. Sorted
// like the runs: density, mass, speed, Δt.
std::vector<CaseGroup> group_cases(const std::vector<ImpactRecord>& runs);

}  // namespace impactdem
