#pragma once
// The explicit-scene driver: a few-particle scene run on the Verlet or ARKODE path into its output directory.
#include "runs/run_options.hpp"
#include "scene/scene.hpp"

namespace impactdem {

// Explicit few-particle scenes: trajectory.csv, summary.json, provenance.json.
// Returns the process exit code (non-zero when a run guard stopped it).
int run_explicit_scene(const Scene& scene, const RunOptions& options);

}  // namespace impactdem
