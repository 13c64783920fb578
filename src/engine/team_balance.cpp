#include "engine/team_balance.hpp"

#include <algorithm>
#include <cmath>

namespace impactdem::bed {

IndexRange TeamBalance::range(int t, int team, std::int32_t n) const {
  if (n != n_ || static_cast<int>(share_.size()) != team) return thread_share(n, t, team);
  return {bounds_[static_cast<std::size_t>(t)], bounds_[static_cast<std::size_t>(t) + 1]};
}

void TeamBalance::begin_pass(int team, std::int32_t n) {
  if (n == n_ && static_cast<int>(share_.size()) == team) return;
  n_ = n;
  share_.assign(static_cast<std::size_t>(team), 1.0 / team);
  busy_.assign(static_cast<std::size_t>(team), 0.0);
  target_.assign(static_cast<std::size_t>(team), 0.0);
  pinned_.assign(static_cast<std::size_t>(team), 0);
  passes_ = 0;
  bounds_.resize(static_cast<std::size_t>(team) + 1);  // thread_share's equal counts
  for (int t = 0; t < team; ++t) bounds_[static_cast<std::size_t>(t)] = thread_share(n, t, team).begin;
  bounds_.back() = n;
}

void TeamBalance::end_pass() {
  if (++passes_ < kPasses) return;
  const std::size_t team = share_.size();
  std::vector<double>& target = target_;
  double total = 0.0;
  bool measured = true;
  for (std::size_t t = 0; t < team; ++t) {
    const double particles = bounds_[t + 1] - bounds_[t];
    measured = measured && busy_[t] > 0.0 && particles > 0.0;
    target[t] = measured ? particles / busy_[t] : 0.0;  // particles per second of this thread
    total += target[t];
  }
  if (measured && total > 0.0) {
    for (std::size_t t = 0; t < team; ++t) share_[t] = 0.5 * (share_[t] + target[t] / total);
    clamp_shares();
    set_bounds();
  }
  std::fill(busy_.begin(), busy_.end(), 0.0);
  passes_ = 0;
}

// Into [1/(2T), 3/(2T)] with the sum kept at 1: the shares outside are
// pinned to the bound, the others rescaled to the rest, until none is
// outside (at most T rounds: each pins one more).
void TeamBalance::clamp_shares() {
  const double team = static_cast<double>(share_.size());
  const double lo = 0.5 / team, hi = 1.5 / team;
  std::vector<char>& pinned = pinned_;
  pinned.assign(share_.size(), 0);
  for (std::size_t round = 0; round < share_.size(); ++round) {
    double pinned_sum = 0.0, free_sum = 0.0;
    bool changed = false;
    for (std::size_t t = 0; t < share_.size(); ++t) {
      if (!pinned[t] && (share_[t] < lo || share_[t] > hi)) {
        share_[t] = std::clamp(share_[t], lo, hi);
        pinned[t] = 1;
        changed = true;
      }
      (pinned[t] ? pinned_sum : free_sum) += share_[t];
    }
    if (!changed) return;
    if (free_sum > 0.0)
      for (std::size_t t = 0; t < share_.size(); ++t)
        if (!pinned[t]) share_[t] *= (1.0 - pinned_sum) / free_sum;
  }
}

void TeamBalance::set_bounds() {
  bounds_.assign(share_.size() + 1, 0);
  double cumulative = 0.0;
  for (std::size_t t = 0; t + 1 < share_.size(); ++t) {
    cumulative += share_[t];
    bounds_[t + 1] = std::clamp(static_cast<std::int32_t>(std::lround(cumulative * n_)), bounds_[t], n_);
  }
  bounds_.back() = n_;
}

}  // namespace impactdem::bed
