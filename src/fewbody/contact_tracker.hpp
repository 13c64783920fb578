#pragma once
// Contact episodes seen by a fixed-step integrator. After every step it is
// given ξ_n and ξ̇_n of each candidate contact; a sign change of ξ_n starts
// or ends an episode. Touch and separation times are interpolated linearly
// in ξ_n between the two steps around the crossing; the normal speeds are
// taken on the free side of the crossing (last step before touch, first step
// after separation), where the relative motion is force-free (or only under
// gravity, which is common to both bodies or O(gΔt) for a wall).
#include <vector>

#include "fewbody/system.hpp"

namespace impactdem {

class ContactTracker {
 public:
  // Call once per candidate contact per step, in a fixed order.
  void observe(std::size_t slot, const ContactId& id, double t, double overlap, double overlap_rate);
  std::vector<ContactEpisode>& episodes() { return episodes_; }
  const std::vector<ContactEpisode>& episodes() const { return episodes_; }

 private:
  struct Slot {
    bool seen = false;
    double overlap = 0.0, overlap_rate = 0.0, t = 0.0;
    int open = -1;  // index into episodes_ while in contact
  };
  std::vector<Slot> slots_;
  std::vector<ContactEpisode> episodes_;
};

}  // namespace impactdem
