#pragma once
// Progress lines on stderr for long runs, at most one every few seconds:
//   impactdem: settle  step 31000/50000 (62.0%)  t = 0.155 s  2.9e+07 particle-steps/s  ETA 1m12s
// The rate is over the interval since the previous line.
#include <chrono>
#include <cstdint>
#include <string>

namespace impactdem::bed {

class Progress {
 public:
  Progress(std::int64_t total_steps, std::int64_t particles, bool enabled, double every_seconds = 5.0);
  void update(std::int64_t step, double sim_time, const std::string& phase);
  static std::string duration(double seconds);  // "1h02m", "3m05s", "12s"

 private:
  using Clock = std::chrono::steady_clock;
  std::int64_t total_, particles_;
  bool enabled_;
  double every_;
  Clock::time_point last_;
  std::int64_t last_step_ = -1;
};

}  // namespace impactdem::bed
