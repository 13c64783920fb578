#pragma once
// Settling a finished (or killed) bed further, or less far, by resuming it
// with another `settle.steps` (docs/bed.md "Settling a bed further"):
//   cp -a bed bed-2x
//   impactdem run scenes/paper.toml -o bed-2x --resume --set settle.steps=60000
// The settle phase is the last one and nothing before its end depends on
// its length, so the resumed run passes through the same states as a run
// made with the new settle.steps from the start: the same bits, where the
// old end falls on the sample grid and on vtk_every (the end of a phase
// adds a sample and a snapshot; tests/unit_bed_resume.cpp,
// BedResume.SettlingFurtherGivesTheFilesOfALongerSettlingFromTheStart).
#include <cstdint>
#include <optional>

#include "checkpoint/checkpoint.hpp"
#include "scene/scene.hpp"

namespace impactdem::bed {

struct SettleExtension {
  std::uint64_t checkpoint_hash = 0;  // the scene hash the checkpoint was written with
  std::int64_t settle_steps = 0;      // the checkpoint's settle.steps
};

// When `ck` is a bed checkpoint of `scene` but for its settle.steps — its
// scene hash is that of `scene` resolved with settle.steps = the
// checkpoint's (its scheduled steps less the growth steps) — the hash and
// those steps; otherwise none (check_compatible then judges it as ever).
// Throws CheckpointError when such a checkpoint is already past this
// scene's last step (it cannot be settled less than it has been).
std::optional<SettleExtension> settle_extension(const Checkpoint& ck, const Scene& scene, std::uint64_t scene_hash,
                                                std::int64_t total_steps);

}  // namespace impactdem::bed
