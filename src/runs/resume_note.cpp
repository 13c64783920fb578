#include "runs/resume_note.hpp"

namespace impactdem {

std::string resume_note(std::int64_t checkpoint_every, std::optional<std::int64_t> last_step,
                        const std::filesystem::path& file) {
  if (checkpoint_every <= 0)
    return "checkpointing is off: nothing to resume from; set [output] checkpoint_every to keep a last good state";
  if (!last_step)
    return "no checkpoint was written before the stop (the first was due at step " + std::to_string(checkpoint_every) +
           "): nothing to resume from";
  return "the last good state is the checkpoint at step " + std::to_string(*last_step) + " in " + file.string();
}

}  // namespace impactdem
