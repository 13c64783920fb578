#pragma once
// integrators.json, report.md and the work–precision diagrams of
// `impactdem integrators` (docs/integrators.md §3).
#include <vector>

#include "integrators/integrator_cases.hpp"
#include "integrators/integrator_study.hpp"

namespace impactdem {

void write_integrator_report(const IntegratorStudyOptions& options, const std::vector<StudyCase>& cases,
                             const std::vector<SchemeSummary>& schemes, const std::vector<StudyRun>& runs);

}  // namespace impactdem
