#pragma once
// Running a sweep (docs/impact.md, "Sweeps"). Layout of the sweep directory DIR:
//   DIR/sweep-<file stem>.json     the cases (ids, parameters, overrides)
//   DIR/beds/<bed_id>/             one settled bed per grain density (a bed
//                                  run: checkpoint, summary, provenance)
//   DIR/runs/<case_id>/            one impact per case, its own provenance
// A case is finished when its summary.json says "completed"; a killed sweep
// re-run with the same command skips finished cases and resumes the rest.
// Beds are prepared, and cases run, under flock(2) locks
// (DIR/beds/<bed_id>.lock, DIR/runs/<case_id>.lock; study/sweep_lock.hpp)
// so that several processes — two sweeps, `--jobs`, cluster jobs through
// `--case` — prepare each bed and run each case once; the others wait for it.
// DIR/ledger.txt records every start and end.
#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "study/sweep_spec.hpp"

namespace impactdem {

// A bed that a stop signal (SIGTERM, SIGINT) ended at a step boundary with
// its checkpoint (ensure_bed): `exit_code` is 128 + the signal; running the
// same command again resumes it.
struct StoppedBySignal : std::runtime_error {
  StoppedBySignal(int code, const std::string& what) : std::runtime_error(what), exit_code(code) {}
  int exit_code;
};

struct SweepOptions {
  std::filesystem::path out_dir;
  int jobs = 1;          // independent cases in parallel (child processes)
  int threads = 0;       // per process; 0 = cores / jobs
  bool progress = true;
  std::string command_line;
  // How long to wait for a bed or case lock held by another process
  // (sweep_lock.hpp) before giving up with an error naming the holder.
  std::chrono::seconds lock_timeout{24 * 3600};
  bool resume_any_build = false;  // RunOptions::resume_any_build for every bed and case resumed
};

// All cases, `jobs` at a time: beds first, each case as soon as its bed is
// ready, the costliest (smallest Δt, heaviest, fastest) first. Returns 0 when
// every case finished, 1 if some failed (their messages are printed; the
// finished ones stay), 128 + the signal when SIGTERM or SIGINT stopped it:
// the signal is passed on to every running worker (`--jobs`), each stops at
// its next step boundary with a checkpoint, and nothing new starts.
int run_sweep(const SweepSpec& spec, const SweepOptions& options);

// Several sweeps sharing one directory (reproduce) as one pool of runs: a
// bed or a case common to two sweeps runs once.
int run_sweeps(const std::vector<const SweepSpec*>& specs, const SweepOptions& options);

// One case by id: prepares (or waits for) its bed, then the impact.
int run_sweep_case(const SweepSpec& spec, const std::string& case_id, const SweepOptions& options);

// Prepares (or waits for) one bed; returns its directory.
std::filesystem::path ensure_bed(const SweepSpec& spec, const std::string& bed_id, const SweepOptions& options);

// Whether case `c` of `spec` is finished in `case_dir` (its summary.json
// says completed); throws SceneError, naming the first line that differs and
// what to do, when the finished case was run from another resolved scene
// than the one `spec` now makes for it (an edited scene or `set`): a result
// is never reported for a scene that did not make it.
bool case_finished(const SweepSpec& spec, const SweepCase& c, const std::filesystem::path& case_dir);

}  // namespace impactdem
