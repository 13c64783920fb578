#pragma once
// Beds reused by many impacts (sweeps): a bed run whose final checkpoint is
// kept as the settled bed, and an impact run that starts from it.
#include <cstdint>
#include <filesystem>

#include "runs/run_options.hpp"
#include "scene/scene.hpp"

namespace impactdem {

// Growth + settling only (the scene's [projectile]/[impact] are ignored);
// leaves DIR/checkpoint.bin, the settled state, and DIR/summary.json.
// Returns the exit code.
int prepare_bed(const Scene& scene, const RunOptions& options);
// True when bed_dir holds a finished bed run (checkpoint.bin, and a
// summary.json of a bed whose growth and settling ran to the end).
bool bed_ready(const std::filesystem::path& bed_dir);

// Test hook: stop as if killed right after impact step `kill_after_step`
// has been completed and its outputs (row, snapshot, checkpoint) written;
// run_impact_from_bed then returns kExitKilled (io/exit_codes.hpp).
struct ImpactRunHooks {
  std::int64_t kill_after_step = -1;
};

// The scene's impact phase on the settled bed of `bed_dir`, which must come
// from the same grains and contact law (checked, and refused otherwise); Δt
// may differ from the bed's (the Δt study), and must be stable (checked).
// With options.resume it continues from DIR/checkpoint.bin, the impact
// checkpoint written every [output] checkpoint_every impact steps, or
// starts afresh when there is none (docs/impact.md). Returns the exit code.
int run_impact_from_bed(const Scene& scene, const std::filesystem::path& bed_dir, const RunOptions& options,
                        const ImpactRunHooks& hooks = {});

// `impactdem run` on a scene with [projectile] and [impact]: the bed in
// DIR/bed (prepared, resumed or reused), then the impact into DIR.
int run_bed_and_impact(const Scene& scene, const RunOptions& options);

}  // namespace impactdem
