// Placeholder until the bed engine lands (issue 3): refuses clearly.
#include "bed/bed_run.hpp"

#include <stdexcept>

namespace impactdem {

int run_bed_scene(const Scene& scene, const RunOptions&) {
  throw std::runtime_error(scene.path + ": bed scenes are not implemented yet");
}

}  // namespace impactdem
