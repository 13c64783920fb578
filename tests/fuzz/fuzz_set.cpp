// Fuzz target: `--set` overrides (one per input line) on a valid bed scene
// with a projectile. Every bad override must end in a SceneError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "scene/scene_error.hpp"

namespace {
const char* kScene = R"([bed]
count = 1100
size = [0.015, 0.015, 0.035]
[growth]
steps = 1000
[projectile]
diameter = 0.005
speed = 0.5
[impact]
steps = 3000
[[wall]]
point = [0.0, 0.0, 0.0]
)";
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<std::string> sets;
  for (std::string line; std::getline(in, line) && sets.size() < 16;) sets.push_back(line);
  try {
    impactdem::load_scene_from_string(kScene, "fuzz.toml", sets);
  } catch (const impactdem::SceneError&) {
  }
  return 0;
}
