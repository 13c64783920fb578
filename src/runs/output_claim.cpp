#include "runs/output_claim.hpp"

#include <optional>
#include <string>

#include "io/json_file.hpp"
#include "io/output_dir.hpp"
#include "runs/bed_match.hpp"
#include "runs/impact_run.hpp"
#include "runs/output_record.hpp"
#include "scene/scene_error.hpp"

namespace impactdem {
namespace fs = std::filesystem;
namespace {

// A file of data: a regular file that is no temporary (.NAME.tmp.…, which a
// run clears), or a directory holding one.
bool holds_data(const fs::path& p) {
  if (fs::is_regular_file(p)) return p.filename().string().rfind('.', 0) != 0;
  if (!fs::is_directory(p)) return false;
  for (const auto& e : fs::recursive_directory_iterator(p))
    if (e.is_regular_file() && e.path().filename().string().rfind('.', 0) != 0) return true;
  return false;
}

// Whether DIR holds a run's files; for an impact, DIR/bed alone does not
// count: it is the impact's own first phase, which run_bed_and_impact
// resumes, reuses (this scene's bed) or refuses naming the key that differs
// (runs/bed_match.hpp).
bool holds_run_files(const fs::path& dir, const std::string& kind) {
  for (const char* name : kRunFileNames)
    if (!(kind == kImpactRun && std::string(name) == "bed") && holds_data(dir / name)) return true;
  return false;
}

bool finished(const fs::path& dir, const std::string& kind) {
  if (kind == kBedRun) return bed_ready(dir);
  const auto s = try_read_json_file(dir / "summary.json");
  return s && s->is_object() && s->value("status", "") == "completed";
}

// "a finished impact run of scenes/x.toml" / "an unfinished …" / "run files of an older impactdem".
std::string whose(const fs::path& dir, const std::optional<OutputRecord>& record) {
  if (!record) return "the files of an earlier run (no run.json: an older impactdem's)";
  return std::string("the files of ") + (finished(dir, record->kind) ? "a finished " : "an unfinished ") +
         record->kind + " run of " + record->scene_file;
}

// Whether DIR/bed may stay under --force: this scene's finished bed (the
// bed of a fresh run would have the same bytes: same scene, seed and build).
bool keeps_its_bed(const Scene& scene, const fs::path& bed_dir) {
  if (!bed_ready(bed_dir)) return false;
  try {
    check_bed_matches(scene, bed_dir, BedDt::compared);
    return true;
  } catch (const SceneError&) {
    return false;
  }
}

// --force: every run file of DIR removed (durably: the removal is on disk
// before the new run's first write).
void remove_run_files(const Scene& scene, const fs::path& dir) {
  for (const char* name : kRunFileNames) {
    const fs::path p = dir / name;
    if (!fs::exists(p)) continue;
    if (std::string(name) == "bed" && keeps_its_bed(scene, p)) continue;
    if (fs::is_directory(p)) fs::remove_all(p);
    else remove_file_durably(p);
  }
  sync_directory(dir, dir);
}

// --resume of a bed with nothing but settle.steps changed: settling it further
// (or less far), which the bed run's settle extension judges against the
// checkpoint (runs/settle_extension.hpp, docs/bed.md "Settling a bed further").
bool settles_further(const OutputRecord& r, const Scene& scene) {
  if (r.kind != kBedRun || run_kind(scene) != std::string(kBedRun)) return false;
  try {
    const Scene ran =
        load_scene_from_string(r.scene_resolved, scene.path, {"settle.steps=" + std::to_string(scene.settle.steps)});
    return ran.resolved_toml == scene.resolved_toml;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

const char* run_kind(const Scene& scene) {
  if (scene.is_explicit()) return kExplicitRun;
  return scene.projectile && scene.impact.steps > 0 ? kImpactRun : kBedRun;
}

void claim_output_dir(const Scene& scene, const RunOptions& opt) {
  const fs::path& dir = opt.out_dir;
  const std::string kind = run_kind(scene);
  if (!fs::is_directory(dir) || !holds_run_files(dir, kind)) return;
  std::optional<OutputRecord> record;
  std::string damaged;
  try {
    record = read_output_record(dir);
  } catch (const std::exception& e) {
    damaged = e.what();
  }
  if (opt.replace) return remove_run_files(scene, dir);
  const std::string differs =
      record ? (record->kind != kind ? "it is of a " + record->kind + " run, this scene makes a " + kind + " run"
                                     : first_scene_difference(record->scene_resolved, scene.resolved_toml))
             : "";
  // (no record: the checkpoint's own checks decide)
  if (opt.resume && damaged.empty() && (differs.empty() || settles_further(*record, scene))) return;
  const std::string why = !damaged.empty() ? damaged
                          : differs.empty() ? dir.string() + " holds " + whose(dir, record)
                                            : dir.string() + " holds " + whose(dir, record) +
                                                  " from another scene: " + differs;
  throw SceneError(scene.path + ": " + why + "; " +
                   (differs.empty() && damaged.empty() && !opt.resume ? "--resume continues it, " : "") +
                   "--force removes its files and starts afresh, or choose another -o");
}

}  // namespace impactdem
