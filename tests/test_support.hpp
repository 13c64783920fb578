#pragma once
// Helpers shared by the tests that drive the built executable or read its
// files: run a shell command (stdout and stderr together) with its exit code,
// and read a file whole.
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace impactdem::test {

// A tiny impact scene shared by the sweep tests: 1100 grains at the paper's
// box filling (φ ≈ 0.6) in a 1.5 × 1.5 × 3.5 cm box; a 5 mm projectile.
// Under a second per run on one core. Its [output] section comes last, so a
// test may append keys to it.
inline constexpr const char* kTinyImpactScene = R"([bed]
count = 1100
radius = 1e-3
density = 200.0
size = [0.015, 0.015, 0.035]
seed = 11
[growth]
steps = 1000
[settle]
steps = 4000
[projectile]
diameter = 0.005
density = 6394.0
speed = 0.5
[impact]
steps = 3000
splash_time = 0.005
[output]
interval = 1e-4
)";

struct Result {
  int code;            // the exit status; −1 if the command did not exit normally (a signal)
  std::string output;  // stdout and stderr, interleaved
};

inline Result sh(const std::string& cmd) {
  Result r{0, ""};
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// The regular files under `root`, as paths relative to it, sorted.
inline std::vector<std::string> regular_files(const std::filesystem::path& root) {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root))
    if (e.is_regular_file()) files.push_back(std::filesystem::relative(e.path(), root).string());
  std::sort(files.begin(), files.end());
  return files;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace impactdem::test
