#pragma once
// The process exit codes of impactdem (docs/scenes.md "Exit codes").
#include <csignal>

namespace impactdem {

inline constexpr int kExitOk = 0;           // the command did what it was asked
inline constexpr int kExitError = 1;        // bad input or a refusal (said on stderr), failed checks or runs
inline constexpr int kExitUsage = 2;        // the command line itself: an unknown option, a missing argument
inline constexpr int kExitRunStopped = 3;   // a run guard stopped a run: its outputs end at the last good state
inline constexpr int kExitKilled = 137;     // the test hook of bed runs: as if killed (128 + SIGKILL)

// A run that SIGTERM or SIGINT stopped at a step boundary, its checkpoint
// written: 128 + the signal, as a shell reports a process the signal ended
// (SIGTERM 143, SIGINT 130); `run --resume` goes on from the checkpoint.
inline constexpr int exit_code_for_signal(int sig) { return 128 + sig; }
// Whether `rc` is such a stop (SIGTERM or SIGINT): the run resumes when run again.
inline constexpr bool is_stop_by_signal(int rc) {
  return rc == exit_code_for_signal(SIGTERM) || rc == exit_code_for_signal(SIGINT);
}

}  // namespace impactdem
