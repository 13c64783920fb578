#pragma once
// Beds reused by many impacts (sweeps): a bed run whose final checkpoint is
// kept as the settled bed, and an impact run that starts from it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>

#include "engine/bed_state.hpp"
#include "engine/periodic_box.hpp"
#include "engine/projectile.hpp"
#include "runs/run_options.hpp"
#include "scene/scene.hpp"

namespace impactdem {

// Growth + settling only (the scene's [projectile]/[impact] are ignored);
// leaves DIR/checkpoint.bin, the settled state, and DIR/summary.json.
// Returns the exit code.
int prepare_bed(const Scene& scene, const RunOptions& options);
// Why bed_dir holds no finished bed run, or nullopt when it does: a
// summary.json of a bed whose growth and settling ran to the end, its
// checkpoint.bin, and run.json and the summary's files as
// runs/output_record.hpp checks them (`hashed`: files whose contents are
// checked against the summary's hash too, not only their size).
std::optional<std::string> bed_not_ready(const std::filesystem::path& bed_dir,
                                         const std::set<std::string>& hashed = {});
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

// The scene's projectile as its impact on the settled bed of `bed_dir`
// would start it (placed above the surface, or the from_lammps file's),
// and that bed's final state: what `export-lammps --scene` writes.
struct ImpactStart {
  bed::BedState grains;
  bed::PeriodicBox box;
  bed::Projectile projectile;
};
ImpactStart impact_start(const Scene& scene, const std::filesystem::path& bed_dir);

}  // namespace impactdem
