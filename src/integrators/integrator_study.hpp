#pragma once
// impactdem integrators: every fixed-step scheme over a Δt ladder given as
// fractions of the contact time, ARKODE over a tolerance ladder, on the
// cases of integrator_cases(); measured stability limits; integrators.json
// and report.md (docs/integrators.md says what they contain).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace impactdem {

struct IntegratorStudyOptions {
  std::filesystem::path out_dir = "integrators-report";
  bool fast = false;                 // a shorter ladder (T/5 … T/640 in 4 rungs, 3 tolerances)
  std::vector<std::string> schemes;  // names (fixed-step methods and "arkode"); empty: all
  std::vector<std::string> cases;    // case names; empty: all
  // contact laws (physics/contact_laws.hpp names); empty: the paper law. The
  // paper law's study goes to out_dir, every other law's to out_dir/<law>/
  // on its cases (integrators/law_study_cases.hpp).
  std::vector<std::string> laws;
};

// One run of the study.
struct StudyRun {
  std::string scheme, case_name;
  std::optional<double> dt, rtol;
  double wall_seconds = 0.0;
  long force_evals = 0;
  std::vector<std::pair<std::string, double>> errors;  // key → error (NaN: not measured / run stopped)
  double max_error = 0.0;                              // over errors; NaN if any is NaN
  std::string failure;
};

struct SchemeSummary {
  std::string name;
  int order_nominal = 0;
  std::optional<int> force_evals_per_step;
  std::optional<double> k_critical, k_critical_damped, k_theory;
  // a law other than the paper's: the limit measured on its binary contact
  // (law_study_cases.hpp, measure_law_stability) [s]
  std::optional<double> dt_critical_predicted, dt_critical_measured;
  int doubles_per_particle = 0;
  struct Order {
    std::string case_name;
    double order;          // NaN: not fitted
    int points;
    double dt_lo, dt_hi;   // Δt range used, as fractions of T (T/dt)
  };
  std::vector<Order> orders;
};

// The ladders: T/k for the k of dt_fractions(), and the rtols.
std::vector<double> dt_fractions(bool fast);
std::vector<double> rtol_ladder(bool fast);

// Runs the study; writes DIR/integrators.json, DIR/report.md and the plots.
// Throws std::invalid_argument naming the valid names for an unknown scheme or case.
int run_integrator_study(const IntegratorStudyOptions& options);

// The parts exposed for tests: the JSON of the study.
nlohmann::json study_json(const std::vector<SchemeSummary>& schemes, const std::vector<StudyRun>& runs);

}  // namespace impactdem
