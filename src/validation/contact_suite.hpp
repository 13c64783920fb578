#pragma once
// The `impactdem contact` suite: every contact case by closed form, ARKODE and Verlet, with its report.
#include <filesystem>
#include <vector>

#include "physics/contact_laws.hpp"

namespace impactdem {

struct ContactSuiteOptions {
  std::filesystem::path out_dir = "contact-report";
  bool fast = false;  // 4 Δt and 4 tolerance points instead of 10 each
  // The laws whose cases run (all four by default): the paper law's report
  // is DIR/ itself (its files keep their names); every other law's is DIR/<law>/.
  std::vector<ContactModel> laws{std::begin(kContactModels), std::end(kContactModels)};
};

// Runs every case of contact_cases() with ARKODE over rtol 1e-3…1e-12 and
// Verlet over Δt 0.05 µs…Δt_crit, writes DIR/report.md, DIR/contact_suite.json,
// DIR/<case>.png (error against wall time) and DIR/verlet_convergence.png;
// the same for each other law in DIR/<law>/ (its cases "<law>-<case>").
// Returns 0 when every acceptance check of every law holds, 1 otherwise.
int run_contact_suite(const ContactSuiteOptions& options);

}  // namespace impactdem
