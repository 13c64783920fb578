// The impact's rest rule (impact_rest.hpp, docs/impact.md "Rest").
#include "runs/impact_rest.hpp"

#include <algorithm>
#include <cmath>

#include "output/number_format.hpp"

namespace impactdem {

std::string rest_criterion_text() {
  return "|v_p| < " + short_number(kRestSpeed * 1e3) + " mm/s and ½ m v_p² < " + short_number(kRestEnergyRatio) +
         " · ½ m (u0² + 2 g R), both for " + short_number(kRestWindow * 1e3) + " ms";
}

RestDetector::RestDetector(double mass, double radius, double speed, double g, double dt)
    : mass_(mass),
      rest_energy_(kRestEnergyRatio * 0.5 * mass * (speed * speed + 2.0 * g * radius)),
      window_steps_(std::max<std::int64_t>(1, std::llround(kRestWindow / dt))) {}

void RestDetector::observe(std::int64_t step, const Vec3& v) {
  const double ke = 0.5 * mass_ * v.squaredNorm();  // translational only: the spin does not count
  if (v.norm() < kRestSpeed && ke < rest_energy_) {
    if (quiet_since_ < 0) quiet_since_ = step;
    if (step - quiet_since_ >= window_steps_ && rest_step_ < 0) rest_step_ = quiet_since_;
  } else {
    quiet_since_ = -1;
  }
}

}  // namespace impactdem
