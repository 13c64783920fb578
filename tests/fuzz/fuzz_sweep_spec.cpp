// Fuzz target: the sweep file reader (load_sweep) on arbitrary text, beside a
// valid base scene. A bad sweep file must end in a SceneError.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "scene/scene_error.hpp"
#include "study/sweep_spec.hpp"

namespace {
const std::filesystem::path& work_dir() {
  static const std::filesystem::path d = [] {
    const auto p = std::filesystem::temp_directory_path() / ("impactdem-fuzz-sweep-" + std::to_string(::getpid()));
    std::filesystem::create_directories(p);
    std::ofstream(p / "bed.toml") << "[bed]\ncount = 1100\nsize = [0.015, 0.015, 0.035]\n[growth]\nsteps = 1000\n"
                                     "[projectile]\ndiameter = 0.005\nspeed = 0.5\n[impact]\nsteps = 3000\n";
    return p;
  }();
  return d;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = work_dir() / "sweep.toml";
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    impactdem::load_sweep(file);
  } catch (const impactdem::SceneError&) {
  }
  return 0;
}
