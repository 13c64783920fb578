#pragma once
// `impactdem run -o DIR` takes DIR only when nothing there is another run's,
// or when told what to do with it (docs/reliability.md, "What made a
// directory"):
//
//   DIR holds no run's files         → the run starts (an impact's DIR/bed
//                                      alone is its own first phase: resumed,
//                                      reused, or refused by the bed check)
//   --resume                         → DIR's run.json must be of this run's kind
//                                      and scene, or a bed's scene but for
//                                      settle.steps (settling it further), else
//                                      a refusal naming the first differing
//                                      key; the run goes on from DIR's checkpoint
//   --force                          → the run files in DIR are removed first
//                                      (an impact keeps DIR/bed when it is this
//                                      scene's finished bed)
//   neither                          → refused, saying whose files they are and
//                                      the three ways out
//
// A run's files are the names of kRunFileNames that hold data (a regular
// file, or a directory with one; a temporary .NAME.tmp.… is none: the next
// run clears it). Other files in DIR are neither a reason to refuse nor
// removed.
#include <filesystem>

#include "runs/run_options.hpp"
#include "scene/scene.hpp"

namespace impactdem {

// The names a bed, impact or explicit run writes into its directory.
inline constexpr const char* kRunFileNames[] = {
    "run.json",   "summary.json",  "provenance.json", "series.csv",     "splash.csv",     "profile.csv",
    "bed_report.md", "trajectory.csv", "checkpoint.bin", "bed.pvd",     "impact.pvd",     "projectile.pvd",
    "vtk",        "bed",          "series.csv-metadata.json", "splash.csv-metadata.json",
    "profile.csv-metadata.json",  "trajectory.csv-metadata.json"};

// The run kind (runs/output_record.hpp) `impactdem run` makes of `scene`.
const char* run_kind(const Scene& scene);

// Applies the rule above before the run writes anything; throws SceneError
// (a refusal, exit 1) with the reason and the ways out.
void claim_output_dir(const Scene& scene, const RunOptions& options);

}  // namespace impactdem
