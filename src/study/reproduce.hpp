#pragma once
// impactdem reproduce: the whole study end to end (issue 4 §5).
//   1. the mass × speed sweep     (INPUTS/<scale>-mass-speed.toml) → DIR/study/
//   2. the grain-density series   (INPUTS/<scale>-density.toml)    → DIR/study/ (beds and
//      common cases shared with 1.)
//   3. the Δt study: the reference impact again at Δt = 10, 2.5, 1.25 µs on the
//      same settled bed (5 µs is its run in 1.)                      → DIR/dt-study/
//   4. fits and report                                              → DIR/report.md, DIR/fits.json
// Every stage resumes: re-running the command skips what is finished.
#include <filesystem>
#include <string>

namespace impactdem {

struct ReproduceOptions {
  std::string scale = "quick";         // "quick" or "paper"
  std::filesystem::path out_dir;
  std::filesystem::path inputs;        // folder with the sweep files (default: the source tree's sweeps/)
  int jobs = 1;
  int threads = 0;
  bool progress = true;
  std::string command_line;
};

int reproduce(const ReproduceOptions& options);

}  // namespace impactdem
