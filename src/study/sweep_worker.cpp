#include "study/sweep_worker.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

extern char** environ;

namespace impactdem {
namespace {
constexpr const char* kParentVariable = "IMPACTDEM_SWEEP_PARENT";
}

char** sweep_worker_environment() {
  static std::vector<std::string> strings;
  static std::vector<char*> pointers;
  strings.clear();
  const std::string prefix = std::string(kParentVariable) + "=";
  for (char** e = environ; *e; ++e)
    if (std::string(*e).rfind(prefix, 0) != 0) strings.emplace_back(*e);
  strings.push_back(prefix + std::to_string(::getpid()));
  pointers.clear();
  for (auto& s : strings) pointers.push_back(s.data());
  pointers.push_back(nullptr);
  return pointers.data();
}

void tie_to_sweep_parent() {
  const char* v = std::getenv(kParentVariable);
  if (!v || !*v) return;
  const long parent = std::strtol(v, nullptr, 10);
  if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0) std::perror("sweep worker: prctl(PR_SET_PDEATHSIG)");
  // The parent may have died between spawning us and the prctl: then our
  // parent is already someone else, and no signal would come.
  if (static_cast<long>(::getppid()) != parent) {
    std::fprintf(stderr, "sweep worker: the sweep process %ld is gone; stopping\n", parent);
    std::_Exit(1);
  }
}

}  // namespace impactdem
