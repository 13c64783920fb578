#pragma once
// The impact's rest rule (docs/impact.md "Rest"): when the projectile counts as at rest.
#include <cstdint>
#include <string>

#include "physics/vec3.hpp"

namespace impactdem {

// The projectile is at rest once, at every sample of a window of
// kRestWindow seconds,
//   |v_p| < kRestSpeed   and   ½ m |v_p|² < kRestEnergyRatio · ½ m (u₀² + 2 g R_p)
// (u₀: impact speed, g = |gravity|, R_p: projectile radius; the reference
// is the projectile's kinetic energy at impact plus the potential energy of
// one radius of fall). The rest time is the first sample of that window.
inline constexpr double kRestSpeed = 5e-3;        // m/s
inline constexpr double kRestWindow = 0.02;       // s
inline constexpr double kRestEnergyRatio = 1e-6;  // of the reference energy

// The rule in words, for summary.json's "rest_criterion" (built from the
// constants above, so it cannot drift from them).
std::string rest_criterion_text();

// Feeds the samples of one impact, in step order, through the rule.
class RestDetector {
 public:
  // mass m (kg), radius R_p (m), impact speed u₀ (m/s), g = |gravity| (m/s²), Δt (s).
  RestDetector(double mass, double radius, double speed, double g, double dt);

  // One sample at `step` with projectile velocity v_p (m/s).
  void observe(std::int64_t step, const Vec3& v);

  bool at_rest() const { return rest_step_ >= 0; }
  // The first step of the rest window (−1 while not at rest).
  std::int64_t rest_step() const { return rest_step_; }

 private:
  double mass_;
  double rest_energy_;         // J: kRestEnergyRatio · ½ m (u₀² + 2 g R_p)
  std::int64_t window_steps_;  // kRestWindow in steps (at least 1)
  std::int64_t quiet_since_ = -1, rest_step_ = -1;
};

}  // namespace impactdem
