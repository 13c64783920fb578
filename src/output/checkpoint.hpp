#pragma once
// Bed checkpoints: everything a run needs to continue bit for bit — the
// particle state in its current order, the neighbour-list reference
// positions x_ref (the list is rebuilt from them: the same list, the same
// sums), the contact history by ids, the step counters and the run record
// (series rows so far, snapshot index, guard reference) — in one binary
// file written atomically (temp file + rename), so a run killed at any
// moment leaves the previous checkpoint intact.
//
// Layout (docs/bed.md): magic "IMPACTDEM-BED-CHECKPOINT\n", u32 format
// version, u32 byte-order tag, the build identity (version, commit,
// compiler, flags), the scene hash (FNV-1a 64 of the resolved scene TOML),
// the scene path, payload size and FNV-1a 64 checksum, then the payload.
// Resume refuses a checkpoint of another format, build or scene with a
// message that names what differs.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/bed_engine.hpp"
#include "output/vtk_writer.hpp"

namespace impactdem::bed {

class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::uint32_t kCheckpointFormat = 1;

// What the run loop (bed_run.cpp) needs beyond the engine to resume.
struct RunRecord {
  std::vector<std::string> series_rows;  // series.csv body so far
  std::vector<VtkEntry> snapshots;       // .pvd entries so far
  double energy_reference = 0.0;         // settle-phase energy guard reference [J]
  bool has_energy_reference = false;
  // No wall-clock time here: a checkpoint is a pure function of the scene,
  // so its bytes are the same for every thread count and every session.
};

// A checkpoint's fields by reference: what a running engine writes without
// copying its state (write_checkpoint streams it to the file).
struct CheckpointView {
  const std::string& build;
  std::uint64_t scene_hash;
  const std::string& scene_path;
  const PeriodicBox& box;
  std::int64_t scheduled_steps;
  const EngineCounters& counters;
  const BedState& state;
  const ContactHistory& history;
  const RunRecord& record;
};

struct Checkpoint {
  std::string build;                     // build_identity() of the writer
  std::uint64_t scene_hash = 0;
  std::string scene_path;
  PeriodicBox box;                       // the bed's box (periods, lid height)
  std::int64_t scheduled_steps = 0;      // the run's total steps: finished iff counters.step == this
  EngineCounters counters;
  BedState state;
  ContactHistory history;
  RunRecord record;
  CheckpointView view() const;
};

// "impactdem <version> (<commit>; <compiler>; <flags>)"
std::string build_identity();
std::uint64_t scene_hash(const std::string& resolved_toml);

std::string encode_checkpoint(const Checkpoint& c);
Checkpoint decode_checkpoint(const std::string& bytes, const std::string& where);
// Streams the checkpoint to `path` atomically (temporary file + rename);
// nothing the size of the bed is built in memory.
void write_checkpoint(const std::filesystem::path& path, const CheckpointView& c);
void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c);
Checkpoint read_checkpoint(const std::filesystem::path& path);
// Throws CheckpointError unless `c` was written by this build for this scene.
void check_compatible(const Checkpoint& c, const std::filesystem::path& path, std::uint64_t scene_hash,
                      const std::string& scene_path);

}  // namespace impactdem::bed
