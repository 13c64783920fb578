#pragma once
// What made an output directory, and which files its completion marker
// vouches for (docs/reliability.md, "What made a directory").
//
// run.json: the first file a run writes into its directory (after removing
// an earlier summary.json) names the run's kind, its resolved scene with the
// scene's hash and the build. summary.json, the last file, repeats the hash
// and lists every other file the run left ("files": name → bytes and FNV-1a
// of the contents). Every reader of a finished directory — the sweep's
// "finished?" test, bed_ready, the impact's bed check, `fit` — checks both
// against what it needs, and a mismatch is a refusal that says what differs.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.hpp"

namespace impactdem {

inline constexpr const char* kRunRecordFile = "run.json";

// The run kinds of run.json (and of summary.json's "kind").
inline constexpr const char* kBedRun = "bed";
inline constexpr const char* kImpactRun = "impact";
inline constexpr const char* kExplicitRun = "explicit";

struct OutputRecord {
  std::string kind;            // kBedRun, kImpactRun, kExplicitRun
  std::string scene_file;      // as given on the command line
  std::string scene_hash;      // scene_hash_text(scene_resolved)
  std::string scene_resolved;  // the resolved scene (the file with its --set overrides, as TOML)
  std::string build;           // build_identity() of the writer
  std::string physics;         // physics_build_options() of the writer
};

// FNV-1a 64 of the resolved scene (the checkpoints' scene hash) as 16 hex digits.
std::string scene_hash_text(const std::string& resolved_toml);

OutputRecord output_record(const std::string& kind, const Scene& scene);
// Writes DIR/run.json atomically and durably (no time in it: the same scene
// and build give the same bytes, so a resumed directory equals an
// uninterrupted one).
void write_output_record(const std::filesystem::path& dir, const OutputRecord& r);
// DIR/run.json; nullopt when there is none (a directory of an older build);
// throws std::runtime_error naming the file when it is there but unreadable.
std::optional<OutputRecord> read_output_record(const std::filesystem::path& dir);

// "[section] key = a (the run's) against key = b (this scene's)": the first
// key of `now` whose value differs in `ran` (or that only one of them has),
// with its section; "" when the scenes are the same.
std::string first_scene_difference(const std::string& ran, const std::string& now);

// The files of a finished run for its summary's "files": every regular file
// under `dir` but run.json, summary.json, provenance.json (it holds the wall
// times; readers check that it is there), temporaries and locks, and the
// subdirectories named in `skip_dirs` (another run's: an impact's bed/), as
// {"relative/path": {"bytes": n, "fnv1a": "16 hex digits"}}.
nlohmann::json vouched_files(const std::filesystem::path& dir, const std::set<std::string>& skip_dirs = {});
// The summary's "scene_hash" (of `scene`) and "files" (vouched_files of
// `dir`): called on the summary just before it is written, the last file.
void add_vouched_files(nlohmann::json& summary, const std::filesystem::path& dir, const Scene& scene,
                       const std::set<std::string>& skip_dirs = {});

// What a reader needs of a finished directory.
struct VouchCheck {
  std::string kind;                    // the run kind it reads
  std::set<std::string> hashed;        // files whose contents it reads: hash checked, not only size
};

// nullopt when DIR's run.json is of `want.kind`, summary.json names the same
// scene hash and every file its "files" lists is there with that size (and,
// for `want.hashed`, that hash), and provenance.json is there; otherwise
// what is wrong, as a phrase ("series.csv has 812 bytes, its summary.json
// vouches for 1024"). `summary` is DIR/summary.json, already read.
std::optional<std::string> vouch_mismatch(const std::filesystem::path& dir, const nlohmann::json& summary,
                                          const VouchCheck& want);

}  // namespace impactdem
