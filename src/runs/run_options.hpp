#pragma once
// What `impactdem run` passes to the scene drivers (output directory, threads, resume, progress, command line).
#include <filesystem>
#include <string>

namespace impactdem {

// The options, field by field:
struct RunOptions {
  std::filesystem::path out_dir;
  int threads = 0;           // 0 = all cores
  bool resume = false;       // continue from DIR's last checkpoint
  bool replace = false;      // --force: remove the run files DIR holds first (runs/output_claim.hpp)
  // Resume a checkpoint of other physics-relevant build options too
  // (checkpoint/checkpoint.hpp; --resume-any-build): with a warning, never silently.
  bool resume_any_build = false;
  bool progress = true;      // progress lines on stderr for long runs
  std::string pair_kernel = "auto";  // bed engine's pair kernel (engine/pair_kernel.hpp); same bits for every one
  std::string command_line;  // for provenance.json
};

}  // namespace impactdem
