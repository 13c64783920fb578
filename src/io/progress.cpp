#include "io/progress.hpp"

#include <cstdio>

namespace impactdem::bed {

Progress::Progress(std::int64_t total_steps, std::int64_t particles, bool enabled, double every_seconds)
    : total_(total_steps), particles_(particles), enabled_(enabled), every_(every_seconds), last_(Clock::now()) {}

std::string Progress::duration(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t % 3600) / 60);
  else if (t >= 60) std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  else std::snprintf(buf, sizeof buf, "%lds", t);
  return buf;
}

void Progress::update(std::int64_t step, double sim_time, const std::string& phase) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (last_step_ < 0) {  // the first call only starts the clock
    last_ = now;
    last_step_ = step;
    return;
  }
  const double dt = std::chrono::duration<double>(now - last_).count();
  if (dt < every_ && step < total_) return;
  if (step == last_step_) return;
  const double steps_per_s = static_cast<double>(step - last_step_) / dt;
  const double eta = steps_per_s > 0.0 ? static_cast<double>(total_ - step) / steps_per_s : 0.0;
  std::fprintf(stderr, "impactdem: %-7s step %lld/%lld (%.1f%%)  t = %.4f s  %.2e particle-steps/s  ETA %s\n",
               phase.c_str(), static_cast<long long>(step), static_cast<long long>(total_),
               100.0 * static_cast<double>(step) / static_cast<double>(total_), sim_time,
               steps_per_s * static_cast<double>(particles_), duration(eta).c_str());
  std::fflush(stderr);
  last_ = now;
  last_step_ = step;
}

}  // namespace impactdem::bed
