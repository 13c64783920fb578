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
#include <map>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "bed/impact_run.hpp"
#include "io/output_dir.hpp"

extern char** environ;

namespace impactdem {
namespace fs = std::filesystem;
namespace {

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return nullptr;
  }
}

bool completed(const fs::path& dir) {
  const auto s = read_json(dir / "summary.json");
  return s.is_object() && s.value("status", "") == "completed";
}

std::string host_name() {
  char b[256] = {0};
  gethostname(b, sizeof b - 1);
  return b;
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
  const int rc = posix_spawn(&pid, self.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("cannot start a sweep worker: " + std::string(strerror(rc)));
  return pid;
}

struct Task {
  std::string kind;  // "--bed" or "--case"
  std::string id;
};

// Runs the tasks `jobs` at a time as child processes; returns failed ids.
std::vector<std::string> run_parallel(const SweepSpec& spec, const std::vector<Task>& tasks, const SweepOptions& o,
                                      const std::string& what) {
  const fs::path logs = o.out_dir / "logs";
  fs::create_directories(logs);
  std::map<pid_t, std::pair<Task, std::chrono::steady_clock::time_point>> running;
  std::vector<std::string> failed;
  std::size_t next = 0, done = 0;
  while (next < tasks.size() || !running.empty()) {
    while (next < tasks.size() && static_cast<int>(running.size()) < o.jobs) {
      const Task& t = tasks[next++];
      const pid_t pid =
          spawn_self({"sweep", spec.file.string(), "-o", o.out_dir.string(), t.kind, t.id, "--threads",
                      std::to_string(default_threads(o)), "--quiet"},
                     logs / (t.id + ".log"));
      running[pid] = {t, std::chrono::steady_clock::now()};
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
    if (!ok) failed.push_back(t.id);
    std::fprintf(stderr, "sweep: %s [%zu/%zu] %s %s in %.0f s%s\n", what.c_str(), done, tasks.size(), t.id.c_str(),
                 ok ? "finished" : "FAILED", secs,
                 ok ? "" : (" (log: " + (logs / (t.id + ".log")).string() + ")").c_str());
  }
  return failed;
}

}  // namespace

bool case_finished(const fs::path& case_dir) { return completed(case_dir); }

fs::path ensure_bed(const SweepSpec& spec, const std::string& bed_id, const SweepOptions& o) {
  const fs::path bed_dir = o.out_dir / "beds" / bed_id;
  const fs::path lock = o.out_dir / "beds" / (bed_id + ".lock");
  fs::create_directories(bed_dir.parent_path());
  auto last_note = std::chrono::steady_clock::now();
  while (!bed_ready(bed_dir)) {
    const int fd = ::open(lock.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0644);
    if (fd >= 0) {
      const std::string who = host_name() + " " + std::to_string(::getpid()) + "\n";
      if (::write(fd, who.data(), who.size()) < 0) { /* the lock stands without its note */ }
      ::close(fd);
      try {
        const Scene scene = load_scene(spec.scene.string(), spec.bed_overrides(bed_id));
        RunOptions ro;
        ro.out_dir = bed_dir;
        ro.threads = default_threads(o);
        ro.resume = fs::exists(bed_dir) && !fs::is_empty(bed_dir);
        ro.progress = o.progress;
        ro.command_line = o.command_line;
        if (o.progress) std::fprintf(stderr, "sweep: preparing bed %s in %s\n", bed_id.c_str(), bed_dir.c_str());
        const int rc = prepare_bed(scene, ro);
        fs::remove(lock);
        if (rc != 0) throw std::runtime_error("bed " + bed_id + " failed (exit " + std::to_string(rc) + ")");
      } catch (...) {
        fs::remove(lock);
        throw;
      }
      break;
    }
    // Someone else holds the lock: a dead holder on this host is stale.
    std::ifstream in(lock);
    std::string host;
    long pid = 0;
    in >> host >> pid;
    if (host == host_name() && pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
      std::fprintf(stderr, "sweep: removing the stale lock of bed %s (process %ld is gone)\n", bed_id.c_str(), pid);
      fs::remove(lock);
      continue;
    }
    if (std::chrono::steady_clock::now() - last_note > std::chrono::seconds(60) || o.progress) {
      std::fprintf(stderr, "sweep: waiting for bed %s (prepared by %s process %ld)\n", bed_id.c_str(), host.c_str(), pid);
      last_note = std::chrono::steady_clock::now();
    }
    std::this_thread::sleep_for(std::chrono::seconds(2));
  }
  return bed_dir;
}

int run_sweep_case(const SweepSpec& spec, const std::string& case_id, const SweepOptions& o) {
  const SweepCase& c = spec.find(case_id);
  const fs::path case_dir = o.out_dir / "runs" / c.id;
  if (case_finished(case_dir)) {
    std::fprintf(stderr, "sweep: %s is already finished\n", c.id.c_str());
    return 0;
  }
  const fs::path bed_dir = ensure_bed(spec, c.bed_id, o);
  const Scene scene = load_scene(spec.scene.string(), c.overrides);
  RunOptions ro;
  ro.out_dir = case_dir;
  ro.threads = default_threads(o);
  ro.resume = fs::exists(case_dir) && !fs::is_empty(case_dir);
  ro.progress = o.progress;
  ro.command_line = o.command_line;
  return run_impact_from_bed(scene, bed_dir, ro);
}

int run_sweep(const SweepSpec& spec, const SweepOptions& o) {
  fs::create_directories(o.out_dir);
  nlohmann::json j;
  j["sweep_file"] = spec.file.string();
  j["scene"] = spec.scene.string();
  j["set"] = spec.set;
  for (const auto& c : spec.cases)
    j["cases"].push_back({{"id", c.id}, {"bed", c.bed_id}, {"grain_density", c.grain_density},
                          {"projectile_density", c.projectile_density}, {"projectile_mass", c.projectile_mass},
                          {"speed", c.speed}, {"overrides", c.overrides}});
  // several sweeps may share one directory (reproduce): one file each
  OutputDir(o.out_dir).write_json("sweep-" + spec.file.stem().string() + ".json", j);

  std::vector<Task> beds, cases;
  for (const auto& b : spec.bed_ids())
    if (!bed_ready(o.out_dir / "beds" / b)) beds.push_back({"--bed", b});
  std::size_t skipped = 0;
  for (const auto& c : spec.cases) {
    if (case_finished(o.out_dir / "runs" / c.id)) ++skipped;
    else cases.push_back({"--case", c.id});
  }
  std::fprintf(stderr, "sweep: %zu cases (%zu finished already), %zu beds to prepare, %d at a time\n",
               spec.cases.size(), skipped, beds.size(), o.jobs);
  std::vector<std::string> failed;
  if (o.jobs <= 1) {
    std::size_t k = 0;
    for (const auto& t : cases) {
      ++k;
      try {
        const int rc = run_sweep_case(spec, t.id, o);
        if (rc != 0) failed.push_back(t.id);
        std::fprintf(stderr, "sweep: case [%zu/%zu] %s %s\n", k, cases.size(), t.id.c_str(), rc ? "FAILED" : "finished");
      } catch (const std::exception& e) {
        failed.push_back(t.id);
        std::fprintf(stderr, "sweep: case %s FAILED: %s\n", t.id.c_str(), e.what());
      }
    }
  } else {
    for (const auto& id : run_parallel(spec, beds, o, "bed")) failed.push_back(id);
    for (const auto& id : run_parallel(spec, cases, o, "case")) failed.push_back(id);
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
