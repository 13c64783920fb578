#pragma once
// SIGTERM and SIGINT ask a run to stop at its next step boundary instead of
// dying where it stands (docs/reliability.md "Signals"): a cluster's time
// limit sends SIGTERM some time before SIGKILL (Slurm's --signal), and ^C
// is SIGINT. While a StopSignals lives, those signals only set a flag; the
// bed and impact loops poll it where they stop between steps, write a
// checkpoint there and exit with exit_code_for_signal (io/exit_codes.hpp),
// and `run --resume` goes on from that checkpoint to the bytes of an
// uninterrupted run.
namespace impactdem {

// Installs the handlers for its lifetime (nested ones share the flag) and
// restores the previous handlers when the outermost one ends.
class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

// 0, or the signal (SIGTERM, SIGINT) that asked this process to stop.
int stop_requested();

}  // namespace impactdem
