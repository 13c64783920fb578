#pragma once
// Helpers shared by the tests that drive the built executable or read its
// files: run a shell command (stdout and stderr together) with its exit code,
// and read a file whole.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace impactdem::test {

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

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace impactdem::test
