#pragma once
// `impactdem --version` (docs/scenes.md "Exit codes" lists the codes;
// README "Commands"): the build and what it was built with.
#include <string>

namespace impactdem::cli {

// Lines: the build identity (version, git describe, compiler, flags), the
// pair kernels this build and CPU can run and the one "auto" takes, and the
// versions of the libraries compiled in (SUNDIALS, GSL, Eigen, toml++,
// CLI11, nlohmann-json).
std::string version_text();

}  // namespace impactdem::cli
