#pragma once
// The bed run driver: growth and settling of a bed scene, with samples, snapshots, checkpoints and the report.
#include <cstdint>

#include "io/exit_codes.hpp"
#include "runs/run_options.hpp"
#include "scene/scene.hpp"

namespace impactdem {

// Bed scenes: growth → settling (→ impact). Returns the process exit code.
int run_bed_scene(const Scene& scene, const RunOptions& options);

namespace bed {

// Test hooks: stop as if killed right after step `kill_after_step` has been
// completed and its outputs (row, snapshot, checkpoint) written; run_bed
// then returns kExitKilled (io/exit_codes.hpp).
struct BedRunHooks {
  std::int64_t kill_after_step = -1;
};

int run_bed(const Scene& scene, const RunOptions& options, const BedRunHooks& hooks);

// Threads for `requested` (0 = all cores).
int resolve_threads(int requested);

}  // namespace bed
}  // namespace impactdem
