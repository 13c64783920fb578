#pragma once
// The fused pass's split of the particles among its threads, moved towards
// equal busy times. thread_share's equal counts leave the threads unequal
// work when the bed is not uniform along the memory order — the cell order
// runs from the floor up (cell_grid.cpp), so the first thread has the
// floor's grains, each with a wall contact, and full coordination, and the
// last one the free surface, where grains have fewer neighbours, and the
// thread with less work waits at the barrier that ends the pass
// (docs/performance.md, "Team balance").
//
// Every kPasses passes the shares are set half-way towards those that would
// have made the threads' busy times equal, taking each thread's particles to
// cost alike within its range:
//   target_t ∝ (particles_t / busy_t),   share_t ← (share_t + target_t)/2
// then held within [1/(2T), 3/(2T)], summing to 1. The split never changes a result: the fused
// pass gives the same bits for any split (tests/unit_fused_pass.cpp), so a
// split that follows the machine's timing changes only the speed.
#include <cstdint>
#include <vector>

#include "engine/thread_share.hpp"

namespace impactdem::bed {

class TeamBalance {
 public:
  static constexpr int kPasses = 32;  // passes per adjustment

  // Thread t's particles out of n for a team of `team` (equal counts until
  // the first adjustment for this n and team).
  IndexRange range(int t, int team, std::int32_t n) const;
  // Thread t was busy `seconds` in the pass under way (each thread its own slot).
  void record(int t, double seconds) { busy_[static_cast<std::size_t>(t)] += seconds; }
  // Before a pass of `team` threads on n particles: resets the split when
  // either changed, and makes room for record().
  void begin_pass(int team, std::int32_t n);
  // After the pass: counts it and adjusts every kPasses.
  void end_pass();
  const std::vector<double>& shares() const { return share_; }

 private:
  void clamp_shares();
  void set_bounds();
  std::int32_t n_ = -1;
  std::vector<double> share_;         // fraction of the particles per thread (sum 1)
  std::vector<std::int32_t> bounds_;  // thread t: [bounds_[t], bounds_[t+1])
  std::vector<double> busy_;          // seconds per thread since the last adjustment
  std::vector<double> target_;        // scratch of end_pass (no allocation per adjustment)
  std::vector<char> pinned_;          // scratch of clamp_shares
  int passes_ = 0;
};

}  // namespace impactdem::bed
