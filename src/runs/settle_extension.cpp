#include "runs/settle_extension.hpp"

#include <string>

#include "scene/scene_error.hpp"

namespace impactdem::bed {

std::optional<SettleExtension> settle_extension(const Checkpoint& ck, const Scene& scene, std::uint64_t hash,
                                                std::int64_t total_steps) {
  if (ck.kind != kBedKind || ck.scene_hash == hash || ck.scheduled_steps == total_steps) return std::nullopt;
  const std::int64_t settle = ck.scheduled_steps - scene.growth.steps;
  if (settle < 0) return std::nullopt;
  // the same scene text with the checkpoint's settle.steps, resolved as the
  // checkpoint's run resolved it
  Scene as_written;
  try {
    as_written = load_scene_from_string(scene.resolved_toml, scene.path, {"settle.steps=" + std::to_string(settle)});
  } catch (const SceneError&) {
    return std::nullopt;
  }
  if (scene_hash(as_written.resolved_toml) != ck.scene_hash) return std::nullopt;
  if (ck.counters.step > total_steps)
    throw CheckpointError("checkpoint at step " + std::to_string(ck.counters.step) + " (settle.steps = " +
                          std::to_string(settle) + ") is past this run's last step " + std::to_string(total_steps) +
                          ": a bed cannot be settled less than it has been; give settle.steps ≥ " +
                          std::to_string(ck.counters.step - scene.growth.steps));
  return SettleExtension{ck.scene_hash, settle};
}

}  // namespace impactdem::bed
