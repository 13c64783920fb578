#pragma once
// What a run stopped by a guard leaves to resume from, said truthfully in its
// last message (docs/bed.md "Protocol"): the checkpoint it wrote last, or
// that there is none and why.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace impactdem {

// `checkpoint_every`: [output] checkpoint_every (0: off); `last_step`: the
// step of the last checkpoint this run wrote or resumed from (none: empty);
// `file`: where it is.
std::string resume_note(std::int64_t checkpoint_every, std::optional<std::int64_t> last_step,
                        const std::filesystem::path& file);

}  // namespace impactdem
