#pragma once
// What a bed run reports: the series rows (energy history), the settled
// bed's assessment (surface height, packing fraction, at rest or not), and
// the files that carry them (series.csv, profile.csv, summary.json,
// bed_report.md). Every number is formatted deterministically, so the files
// are byte-identical for any thread count; only wall_seconds and
// particle_steps_per_second in summary.json measure the machine.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/bed_engine.hpp"
#include "bed/bed_observables.hpp"
#include "bed/surface_profile.hpp"
#include "guards/run_guards.hpp"

namespace impactdem::bed {

// At rest (docs/bed.md "Protocol"): kinetic energy (translation + rotation)
// ≤ this × the bed's potential energy Σ m |g| z above the floor.
inline constexpr double kRestRatio = 1e-6;
// kRestRatio as the reports print it ("1e-6").
std::string rest_ratio_text();

std::string series_header();
std::string series_row(std::int64_t step, double time, const std::string& phase, const BedObservables& o,
                       double radius);

struct BedAssessment {
  PackingProfile profile;
  SurfaceEstimate surface;
  BedObservables observables;
  double kinetic_to_potential = 0.0;
  bool at_rest = false;
  double contacts_per_grain = 0.0;
};

BedAssessment assess_bed(const BedEngine& engine, const Vec3& gravity, double grain_radius, int threads);

std::string profile_csv(const PackingProfile& p);

struct BedRunFacts {
  std::int64_t grains = 0, steps = 0, growth_steps = 0, settle_steps = 0;
  double dt = 0.0, dt_critical = 0.0;
  std::int64_t builds = 0, sorts = 0;
  double wall_seconds = 0.0;       // of this process (a resumed run counts from its checkpoint)
  std::int64_t steps_this_process = 0;  // steps this process ran
  std::optional<RunFailure> failure;  // the run stopped early (empty: it ran to the end)
};

nlohmann::json summary_json(const BedAssessment& a, const BedRunFacts& f);
std::string report_markdown(const BedAssessment& a, const BedRunFacts& f);
std::string one_line_report(const BedAssessment& a);

}  // namespace impactdem::bed
