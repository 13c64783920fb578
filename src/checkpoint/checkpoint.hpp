#pragma once
// Checkpoints: everything a run needs to continue bit for bit — the
// particle state in its current order, the neighbour-list reference
// positions x_ref (the list is rebuilt from them: the same list, the same
// sums), the contact history by ids, the step counters and the run record
// (series rows so far, snapshot index, guard reference), and for an impact
// the impact phase's own section (runs/impact_checkpoint.hpp) — in one
// binary file written atomically (temp file + rename), so a run killed at
// any moment leaves the previous checkpoint intact.
//
// Layout (docs/bed.md): magic "IMPACTDEM-BED-CHECKPOINT\n", u32 format
// version, u32 byte-order tag, the kind ("bed" or "impact"), the build
// identity, the physics-relevant build options (provenance/build_identity.hpp),
// the scene hash (FNV-1a 64 of the resolved scene TOML), the scene path,
// payload size and FNV-1a 64 checksum, then the payload.
// Resume refuses a checkpoint of another format, kind or scene, and one of
// other physics-relevant build options unless told otherwise; another build
// with the same options resumes with a warning (docs/reliability.md).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/bed_engine.hpp"
#include "provenance/build_identity.hpp"
#include "checkpoint/checkpoint_codec.hpp"
#include "io/vtk_writer.hpp"

namespace impactdem::bed {

// 2: the header gained the kind and the physics-relevant build options, the
// payload the phase section (impact checkpoints). A law with a plastic state
// per contact (Walton–Braun's ξ_m) appends it after the phase section
// (checkpoint.cpp, visit_plastic_state); the other laws' checkpoints have
// no such section.
inline constexpr std::uint32_t kCheckpointFormat = 2;
inline const std::string kBedKind = "bed";
inline const std::string kImpactKind = "impact";

// What the run loop (bed_run.cpp) needs beyond the engine to resume.
struct RunRecord {
  std::vector<std::string> series_rows;  // series.csv body so far
  std::vector<VtkEntry> snapshots;       // .pvd entries so far
  double energy_reference = 0.0;         // settle-phase energy guard reference [J]
  bool has_energy_reference = false;
  // No wall-clock time here: a checkpoint is a pure function of the scene,
  // so its bytes are the same for every thread count and every run.
};

// A checkpoint's fields by reference: what a running engine writes without
// copying its state (write_checkpoint streams it to the file).
struct CheckpointView {
  const std::string& kind;
  const std::string& build;
  const std::string& physics;  // physics_build_options() of the writer
  std::uint64_t scene_hash;
  const std::string& scene_path;
  const PeriodicBox& box;
  std::int64_t scheduled_steps;
  const EngineCounters& counters;
  const BedState& state;
  const ContactHistory& history;
  const RunRecord& record;
  const std::string& phase;  // the impact section's bytes (runs/impact_checkpoint.hpp); empty for a bed
};

struct Checkpoint {
  std::string kind = kBedKind;
  std::string build = build_identity();             // of the writer
  std::string physics = physics_build_options();    // of the writer
  std::uint64_t scene_hash = 0;
  std::string scene_path;
  PeriodicBox box;                       // the bed's box (periods, lid height)
  std::int64_t scheduled_steps = 0;      // the run's total steps: finished iff counters.step == this
  EngineCounters counters;
  BedState state;
  ContactHistory history;
  RunRecord record;
  std::string phase;                     // as in CheckpointView
  CheckpointView view() const;
};

std::uint64_t scene_hash(const std::string& resolved_toml);

std::string encode_checkpoint(const Checkpoint& c);
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& where);
// Streams the checkpoint to `path` atomically (temporary file + rename);
// nothing the size of the bed is built in memory.
void write_checkpoint(const std::filesystem::path& path, const CheckpointView& c);
void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c);
Checkpoint read_checkpoint(const std::filesystem::path& path);

// What a resume expects of a checkpoint.
struct ResumeRequest {
  std::string kind;            // kBedKind or kImpactKind
  std::uint64_t scene_hash = 0;
  std::string scene_path;
  bool any_build = false;      // --resume-any-build: accept other physics-relevant build options too
};

// Which build wrote the checkpoint, against this one.
struct BuildMatch {
  bool same_build = true;      // the same build identity
  bool same_physics = true;    // the same physics-relevant build options
  std::string checkpoint_build, this_build, checkpoint_physics, this_physics;
};

// Throws CheckpointError unless `c` is of the requested kind and scene, and
// was written with this build's physics-relevant options (or any_build).
// Another build identity alone is no refusal: the returned match says so.
BuildMatch check_compatible(const Checkpoint& c, const std::filesystem::path& path, const ResumeRequest& want);
// The warning on stderr for a resume by another build (empty: same build).
std::string other_build_warning(const BuildMatch& m, const std::filesystem::path& path);
// provenance.json's "resumed_with_other_build": null for the same build.
nlohmann::json other_build_note(const BuildMatch& m);

}  // namespace impactdem::bed
