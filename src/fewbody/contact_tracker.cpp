#include "fewbody/contact_tracker.hpp"

namespace impactdem {

void ContactTracker::observe(std::size_t slot, const ContactId& id, double t, double overlap,
                             double overlap_rate) {
  if (slot >= slots_.size()) slots_.resize(slot + 1);
  Slot& s = slots_[slot];
  if (overlap > 0.0 && s.open < 0) {
    ContactEpisode e;
    e.id = id;
    if (s.seen) {
      // t* where the linear interpolant of ξ_n crosses 0 between s.t and t
      e.t_start = s.t + (t - s.t) * (-s.overlap) / (overlap - s.overlap);
      e.approach_speed = s.overlap_rate;
    } else {  // in contact from the first state on
      e.t_start = t;
      e.approach_speed = overlap_rate;
    }
    s.open = static_cast<int>(episodes_.size());
    episodes_.push_back(e);
  }
  if (s.open >= 0) {
    ContactEpisode& e = episodes_[s.open];
    if (overlap > 0.0) {
      if (overlap > e.max_overlap) e.max_overlap = overlap;
    } else {
      e.t_end = s.t + (t - s.t) * s.overlap / (s.overlap - overlap);
      e.separation_speed = overlap_rate;
      s.open = -1;
    }
  }
  s.seen = true;
  s.overlap = overlap;
  s.overlap_rate = overlap_rate;
  s.t = t;
}

}  // namespace impactdem
