#include "study/sweep_runner.hpp"

#include <fcntl.h>
#include <omp.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "checkpoint/checkpoint.hpp"
#include "runs/bed_match.hpp"
#include "scene/scene_error.hpp"
#include "runs/impact_checkpoint.hpp"
#include "runs/impact_run.hpp"
#include "io/exit_codes.hpp"
#include "io/json_file.hpp"
#include "io/output_dir.hpp"
#include "study/sweep_lock.hpp"
#include "study/sweep_worker.hpp"

namespace impactdem {
namespace fs = std::filesystem;
namespace {

nlohmann::json read_json(const fs::path& p) { return try_read_json_file(p).value_or(nullptr); }

bool completed(const fs::path& dir) {
  const auto s = read_json(dir / "summary.json");
  return s.is_object() && s.value("status", "") == "completed";
}

int default_threads(const SweepOptions& o) {
  if (o.threads > 0) return o.threads;
  return std::max(1, omp_get_num_procs() / std::max(1, o.jobs));
}

// One child process: this executable with `args`, output to `log`.
pid_t spawn_self(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  static std::string self = fs::read_symlink("/proc/self/exe").string();
  argv.push_back(self.data());
  std::vector<std::string> copy = args;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, self.c_str(), &fa, nullptr, argv.data(), sweep_worker_environment());
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start a sweep worker: " + std::string(strerror(rc)));
  return pid;
}

struct Task {
  const SweepSpec* spec;
  std::string kind;    // "--bed" or "--case"
  std::string id;
  std::string bed_id;  // the bed it needs (a case), or prepares (a bed)
  double cost = 0.0;   // rough relative cost, to start the longest runs first
};

// Relative cost of a case: steps ∝ 1/Δt, and heavier, faster projectiles go
// deeper and take longer to stop. Only the order matters (longest first keeps
// both slots busy to the end).
double case_cost(const SweepCase& c) { return (1.0 + c.projectile_mass * 1e3) * (1.0 + c.speed) / c.dt; }

// Runs the tasks `jobs` at a time as child processes; returns failed ids.
// Beds go first; a case starts once its bed is ready; among the runnable
// cases the costliest starts first.
std::vector<std::string> run_parallel(std::vector<Task> tasks, const SweepOptions& o) {
  const fs::path logs = o.out_dir / "logs";
  fs::create_directories(logs);
  std::stable_sort(tasks.begin(), tasks.end(), [](const Task& a, const Task& b) {
    if (a.kind != b.kind) return a.kind == "--bed";
    return a.cost > b.cost;
  });
  std::map<pid_t, std::pair<Task, std::chrono::steady_clock::time_point>> running;
  std::set<std::string> failed_beds;
  std::vector<std::string> failed;
  const std::size_t total = tasks.size();
  std::size_t done = 0;
  auto runnable = [&](const Task& t) {
    if (t.kind == "--bed") return true;
    for (const auto& [pid, r] : running)
      if (r.first.kind == "--bed" && r.first.bed_id == t.bed_id) return false;
    return bed_ready(o.out_dir / "beds" / t.bed_id);
  };
  while (!tasks.empty() || !running.empty()) {
    // Cases whose bed failed cannot run.
    for (auto it = tasks.begin(); it != tasks.end();)
      if (it->kind == "--case" && failed_beds.count(it->bed_id)) {
        failed.push_back(it->id);
        std::fprintf(stderr, "sweep: case %s skipped: its bed %s failed\n", it->id.c_str(), it->bed_id.c_str());
        ++done;
        it = tasks.erase(it);
      } else {
        ++it;
      }
    while (static_cast<int>(running.size()) < o.jobs) {
      auto it = std::find_if(tasks.begin(), tasks.end(), runnable);
      if (it == tasks.end()) break;
      const Task t = *it;
      tasks.erase(it);
      std::vector<std::string> args{"sweep", t.spec->file.string(), "-o", o.out_dir.string(), t.kind, t.id,
                                    "--threads", std::to_string(default_threads(o)), "--quiet", "--lock-timeout", std::to_string(o.lock_timeout.count())};
      if (o.resume_any_build) args.push_back("--resume-any-build");
      if (t.spec->seeds_override > 0) {  // the child must read the same cases
        args.push_back("--seeds");
        args.push_back(std::to_string(t.spec->seeds_override));
      }
      const pid_t pid = spawn_self(args, logs / (t.id + ".log"));
      running[pid] = {t, std::chrono::steady_clock::now()};
    }
    if (running.empty()) {
      // Nothing can start: the remaining cases wait for beds that are neither ready nor being made.
      for (const auto& t : tasks) {
        failed.push_back(t.id);
        std::fprintf(stderr, "sweep: case %s cannot run: bed %s is not ready\n", t.id.c_str(), t.bed_id.c_str());
      }
      break;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    const Task t = it->second.first;
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.second).count();
    running.erase(it);
    ++done;
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    if (!ok) {
      failed.push_back(t.id);
      if (t.kind == "--bed") failed_beds.insert(t.bed_id);
    }
    std::fprintf(stderr, "sweep: [%zu/%zu] %s %s %s in %.0f s%s\n", done, total, t.kind == "--bed" ? "bed" : "case",
                 t.id.c_str(), ok ? "finished" : "FAILED", secs,
                 ok ? "" : (" (log: " + (logs / (t.id + ".log")).string() + ")").c_str());
  }
  return failed;
}

}  // namespace

namespace {

// "[section] line (the run's) against line (this scene's)": the first line
// where two resolved scenes differ, with the section it is in.
std::string first_difference(const std::string& ran, const std::string& now) {
  std::istringstream a(ran), b(now);
  std::string la, lb, section;
  while (true) {
    const bool more_a = static_cast<bool>(std::getline(a, la)), more_b = static_cast<bool>(std::getline(b, lb));
    if (!more_a && !more_b) return "";
    if (!more_a) la = "(nothing)";
    if (!more_b) lb = "(nothing)";
    if (la != lb) return (section.empty() ? "" : section + " ") + la + " (the run's) against " + lb + " (this scene's)";
    if (!la.empty() && la.front() == '[') section = la;
  }
}

}  // namespace

bool case_finished(const SweepSpec& spec, const SweepCase& c, const fs::path& case_dir) {
  if (!completed(case_dir)) return false;
  const nlohmann::json prov = read_json(case_dir / "provenance.json");
  const std::string now = load_scene(spec.scene.string(), c.overrides).resolved_toml;
  const std::string ran = prov.is_object() ? prov.value("scene_resolved", "") : "";
  if (ran != now)
    throw SceneError(spec.file.string() + ": case " + c.id + " in " + case_dir.string() +
                     " was run from another scene: " +
                     (ran.empty() ? std::string("its provenance.json names none") : first_difference(ran, now)) +
                     ". Its results are not this scene's: remove " + case_dir.string() +
                     " to run it again, or give the sweep another -o");
  return true;
}

namespace {

// The scene a sweep prepares bed `bed_id` from: the sweep's scene with its
// --set overrides and the bed's density (and seed).
Scene sweep_bed_scene(const SweepSpec& spec, const std::string& bed_id) {
  return load_scene(spec.scene.string(), spec.bed_overrides(bed_id));
}

// True when bed_dir holds a finished bed, and that bed is the one this
// sweep's scene (Δt included) makes (runs/bed_match.hpp); throws SceneError,
// naming the key and both values, when it is another scene's: a sweep rerun
// into its directory after an edit of the scene never runs on the old bed.
bool reusable_bed(const Scene& bed_scene, const fs::path& bed_dir) {
  if (!bed_ready(bed_dir)) return false;
  check_bed_matches(bed_scene, bed_dir, BedDt::compared);
  return true;
}

}  // namespace

// The bed under its lock (sweep_lock.hpp): whoever holds it prepares the bed,
// the others wait and then find it ready. A bed killed part-way resumes from
// its checkpoint when it has one; without one (killed before its first
// checkpoint: only vtk/ or a series) it starts afresh — never "resume" from
// nothing (docs/reliability.md).
fs::path ensure_bed(const SweepSpec& spec, const std::string& bed_id, const SweepOptions& o) {
  // First: an id that is not one of this sweep's beds (a typo, a path) is
  // refused before any directory or lock exists.
  const Scene scene = sweep_bed_scene(spec, bed_id);
  const fs::path bed_dir = o.out_dir / "beds" / bed_id;
  fs::create_directories(bed_dir.parent_path());
  if (reusable_bed(scene, bed_dir)) return bed_dir;
  const SweepLock lock(o.out_dir / "beds" / (bed_id + ".lock"), "bed " + bed_id, o.lock_timeout);
  if (reusable_bed(scene, bed_dir)) return bed_dir;  // prepared by the holder we waited for
  RunOptions ro;
  ro.out_dir = bed_dir;
  ro.threads = default_threads(o);
  ro.resume = fs::exists(bed_dir / "checkpoint.bin");
  ro.resume_any_build = o.resume_any_build;
  ro.progress = o.progress;
  ro.command_line = o.command_line;
  if (o.progress)
    std::fprintf(stderr, "sweep: %s bed %s in %s\n", ro.resume ? "resuming" : "preparing", bed_id.c_str(),
                 bed_dir.c_str());
  ledger_note(o.out_dir, ro.resume ? "resume-bed" : "start-bed", bed_id);
  const int rc = prepare_bed(scene, ro);
  ledger_note(o.out_dir, rc == 0 ? "end-bed" : "failed-bed", bed_id);
  if (rc != 0) throw std::runtime_error("bed " + bed_id + " failed (exit " + std::to_string(rc) + ")");
  return bed_dir;
}

int run_sweep_case(const SweepSpec& spec, const std::string& case_id, const SweepOptions& o) {
  const SweepCase& c = spec.find(case_id);
  const fs::path case_dir = o.out_dir / "runs" / c.id;
  if (case_finished(spec, c, case_dir)) {
    std::fprintf(stderr, "sweep: %s is already finished\n", c.id.c_str());
    return 0;
  }
  const fs::path bed_dir = ensure_bed(spec, c.bed_id, o);
  // One process per case at a time (two sweeps, --jobs beside --case): the
  // second waits, then finds it finished.
  fs::create_directories(case_dir.parent_path());
  const SweepLock lock(o.out_dir / "runs" / (c.id + ".lock"), "case " + c.id, o.lock_timeout);
  if (case_finished(spec, c, case_dir)) {
    std::fprintf(stderr, "sweep: %s was finished by another process\n", c.id.c_str());
    return 0;
  }
  const Scene scene = load_scene(spec.scene.string(), c.overrides);
  RunOptions ro;
  ro.out_dir = case_dir;
  ro.threads = default_threads(o);
  // A case killed part-way resumes from its impact checkpoint; one killed
  // before its first (or with checkpoint_every = 0) starts afresh, as a bed
  // does (ensure_bed).
  ro.resume = fs::exists(case_dir / kImpactCheckpointFile);
  ro.resume_any_build = o.resume_any_build;
  ro.progress = o.progress;
  ro.command_line = o.command_line;
  if (o.progress && ro.resume) std::fprintf(stderr, "sweep: resuming case %s in %s\n", c.id.c_str(), case_dir.c_str());
  ledger_note(o.out_dir, ro.resume ? "resume" : "start", c.id);
  int rc = 0;
  try {
    rc = run_impact_from_bed(scene, bed_dir, ro);
  } catch (const bed::CheckpointError& e) {  // (its "rerun without --resume" has no sweep equivalent)
    ledger_note(o.out_dir, "failed", c.id);
    throw std::runtime_error(std::string(e.what()) + "\nsweep: remove " + (case_dir / kImpactCheckpointFile).string() +
                             " to run case " + c.id + " afresh");
  }
  ledger_note(o.out_dir, rc == 0 ? "end" : is_stop_by_signal(rc) ? "stopped" : "failed", c.id);
  return rc;
}

int run_sweep(const SweepSpec& spec, const SweepOptions& o) { return run_sweeps({&spec}, o); }

int run_sweeps(const std::vector<const SweepSpec*>& specs, const SweepOptions& o) {
  // every finished bed and case checked before anything is written or run
  std::set<std::string> finished;
  for (const SweepSpec* spec : specs) {
    for (const auto& b : spec->bed_ids()) reusable_bed(sweep_bed_scene(*spec, b), o.out_dir / "beds" / b);
    for (const auto& c : spec->cases)
      if (case_finished(*spec, c, o.out_dir / "runs" / c.id)) finished.insert(c.id);
  }
  fs::create_directories(o.out_dir);
  std::vector<Task> beds, cases;
  std::set<std::string> seen;
  std::size_t skipped = 0, all = 0;
  for (const SweepSpec* spec : specs) {
    nlohmann::json j;
    j["sweep_file"] = spec->file.string();
    j["scene"] = spec->scene.string();
    j["set"] = spec->set;
    for (const auto& c : spec->cases)
      j["cases"].push_back({{"id", c.id}, {"bed", c.bed_id}, {"grain_density", c.grain_density},
                            {"projectile_density", c.projectile_density}, {"projectile_mass", c.projectile_mass},
                            {"speed", c.speed}, {"dt", c.dt}, {"seed", c.seed}, {"overrides", c.overrides}});
    // several sweeps may share one directory (reproduce): one file each
    OutputDir(o.out_dir).write_json("sweep-" + spec->file.stem().string() + ".json", j);
    for (const auto& b : spec->bed_ids())
      if (!bed_ready(o.out_dir / "beds" / b) && seen.insert("bed " + b).second) beds.push_back({spec, "--bed", b, b});
    for (const auto& c : spec->cases) {
      if (!seen.insert(c.id).second) continue;  // a case common to two sweeps runs once
      ++all;
      if (finished.count(c.id)) ++skipped;
      else cases.push_back({spec, "--case", c.id, c.bed_id, case_cost(c)});
    }
  }
  std::fprintf(stderr, "sweep: %zu cases (%zu finished already), %zu beds to prepare, %d at a time\n", all, skipped,
               beds.size(), o.jobs);
  std::vector<std::string> failed;
  if (o.jobs <= 1) {
    std::size_t k = 0;
    for (const auto& t : cases) {
      ++k;
      try {
        const int rc = run_sweep_case(*t.spec, t.id, o);
        if (rc != 0) failed.push_back(t.id);
        std::fprintf(stderr, "sweep: case [%zu/%zu] %s %s\n", k, cases.size(), t.id.c_str(), rc ? "FAILED" : "finished");
      } catch (const std::exception& e) {
        failed.push_back(t.id);
        std::fprintf(stderr, "sweep: case %s FAILED: %s\n", t.id.c_str(), e.what());
      }
    }
  } else {
    std::vector<Task> tasks = beds;
    tasks.insert(tasks.end(), cases.begin(), cases.end());
    failed = run_parallel(tasks, o);
  }
  if (!failed.empty()) {
    std::string list;
    for (const auto& f : failed) list += " " + f;
    std::fprintf(stderr, "sweep: %zu failed:%s — finished runs are kept; run the same command again to retry\n",
                 failed.size(), list.c_str());
    return 1;
  }
  return 0;
}

}  // namespace impactdem
