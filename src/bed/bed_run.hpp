#pragma once
#include "io/run_options.hpp"
#include "scene/scene.hpp"

namespace impactdem {

// Bed scenes: growth → settling (→ impact). Returns the process exit code.
int run_bed_scene(const Scene& scene, const RunOptions& options);

}  // namespace impactdem
