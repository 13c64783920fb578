#include "cli/version.hpp"

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <gsl/gsl_version.h>
#include <nlohmann/json.hpp>
#include <sundials/sundials_config.h>
#include <toml++/toml.h>

#include "engine/pair_kernel.hpp"
#include "provenance/build_identity.hpp"

namespace impactdem::cli {

std::string version_text() {
  std::string kernels;
  for (const bed::PairKernelInfo& k : bed::available_pair_kernels()) kernels += (kernels.empty() ? "" : ", ") + k.name;
  const auto n = [](int v) { return std::to_string(v); };
  return build_identity() + "\npair kernels: " + kernels + " (auto: " + bed::resolve_pair_kernel("auto").name + ")" +
         "\nSUNDIALS " + SUNDIALS_VERSION + ", GSL " + GSL_VERSION + ", Eigen " + n(EIGEN_WORLD_VERSION) + "." +
         n(EIGEN_MAJOR_VERSION) + "." + n(EIGEN_MINOR_VERSION) + ", toml++ " + n(TOML_LIB_MAJOR) + "." +
         n(TOML_LIB_MINOR) + "." + n(TOML_LIB_PATCH) + ", CLI11 " + CLI11_VERSION + ", nlohmann-json " +
         n(NLOHMANN_JSON_VERSION_MAJOR) + "." + n(NLOHMANN_JSON_VERSION_MINOR) + "." + n(NLOHMANN_JSON_VERSION_PATCH);
}

}  // namespace impactdem::cli
