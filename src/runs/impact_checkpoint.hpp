#pragma once
// The impact phase's checkpoint (docs/impact.md "Checkpoints and resume"):
// a bed checkpoint (checkpoint/checkpoint.hpp) of kind "impact" — the grains,
// their contact history and the engine's counters, as a bed run writes them
// — whose phase section holds everything else the impact loop needs to
// continue bit for bit: the projectile whole (its state, the forces of its
// last evaluation, x_ref and its candidate grains with their springs), the
// impact step, the series rows so far, the snapshot lists, the rest rule's
// memory and the start facts summary.json reports.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/bed_engine.hpp"
#include "checkpoint/checkpoint.hpp"
#include "io/vtk_writer.hpp"
#include "runs/rest_rule.hpp"

namespace impactdem {

// In the impact's output directory (a bed's is in its own: DIR/bed).
inline constexpr const char* kImpactCheckpointFile = "checkpoint.bin";

// Everything of an impact run beyond the engine's grains; the run keeps it
// here as it goes, so a checkpoint is a copy of it, not a gathering.
struct ImpactProgress {
  double surface_height = 0.0;              // h_s, the depths' origin [m]
  Vec3 start_position = Vec3::Zero();       // the projectile's centre at the start [m]
  double start_gap = 0.0;                   // its lowest point − h_s at the start [m]
  bed::Projectile projectile;               // the engine steps it (set_projectile)
  std::int64_t impact_step = 0;             // impact steps completed
  double max_depth = -1e300;                // over the samples after the first [m]
  std::string series;                       // series.csv so far, header included
  std::vector<bed::VtkEntry> grain_snapshots;   // impact.pvd entries so far
  std::vector<bed::VtkEntry> projectile_snapshots;  // projectile.pvd entries so far
  RestMemory rest;                          // the rest rule's memory at impact_step
  double energy_reference = 0.0;            // E₀ of the energy guard (runs/impact_guards.hpp) [J]
  std::optional<double> energy_scale;       // its scale [J]; unset until the first sample
};

std::string encode_impact_progress(const ImpactProgress& r);
// Throws bed::CheckpointError naming `where` for a damaged section.
ImpactProgress decode_impact_progress(const std::string& bytes, const std::string& where);

// What identifies the run a checkpoint belongs to.
struct ImpactCheckpointTag {
  std::uint64_t scene_hash = 0;
  std::string scene_path;
  std::int64_t scheduled_steps = 0;  // the engine's step at the end of the phase
};

// Streams the engine's grains and `record` to `path` atomically.
void write_impact_checkpoint(const std::filesystem::path& path, const bed::BedEngine& engine,
                             const ImpactCheckpointTag& tag, const ImpactProgress& record);

struct ImpactCheckpoint {
  bed::Checkpoint grains;  // kind "impact"; its phase section decoded into `impact`
  ImpactProgress impact;
};
// Reads and decodes both parts (refusals of kind, scene and build:
// bed::check_compatible, by the caller).
ImpactCheckpoint read_impact_checkpoint(const std::filesystem::path& path);

// The projectile's candidate indices from its stored grain ids (the grains
// are in the checkpoint's order, which is the order of its last build).
// Throws bed::CheckpointError for an id that is no grain.
void reattach_projectile(bed::Projectile& p, const bed::BedState& s, const std::filesystem::path& where);

}  // namespace impactdem
