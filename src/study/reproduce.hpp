#pragma once
// impactdem reproduce: the whole study end to end (docs/impact.md, "The
// whole study").
//   1. three sweeps as one pool of runs (beds and common cases once), in DIR/study/:
//      INPUTS/<scale>-mass-speed.toml  the mass × speed grid
//      INPUTS/<scale>-density.toml     the grain-density series
//      INPUTS/<scale>-dt.toml          the Δt study: one impact at several Δt
//   2. fits and report                 → DIR/report.md, DIR/fits.json, plots
// Every stage resumes: re-running the command skips what is finished.
#include <filesystem>
#include <string>

namespace impactdem {

struct ReproduceOptions {
  std::string scale = "quick";         // "quick" or "paper"
  std::filesystem::path out_dir;
  std::filesystem::path inputs;        // folder with the sweep files (default: the source tree's sweeps/)
  int jobs = 0;                        // runs in parallel; 0 = one per core
  int threads = 0;                     // per run; 0 = cores / jobs
  int seeds = 0;                       // > 0: every grid with this many derived bed seeds
  bool progress = true;
  std::string command_line;
};

int reproduce(const ReproduceOptions& options);

}  // namespace impactdem
