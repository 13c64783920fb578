// Fuzz target: the scene loader on arbitrary text. Bad input must end in a
// SceneError (a message naming file, line, key); anything else — a crash, a
// sanitizer report, another exception — is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/scene.hpp"
#include "scene/scene_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    impactdem::load_scene_from_string(text, "fuzz.toml");
  } catch (const impactdem::SceneError&) {
  }
  return 0;
}
