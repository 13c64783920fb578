#pragma once
// When is the projectile at rest? (docs/impact.md, "Choices the paper leaves open", Rest). Pure functions on
// a short history of samples, so the rule is testable without a bed:
//
//   (a) relative speed: |v_p| < speed  and  |v_p − v̄_shell| < relative_speed
//       at every sample for `window` seconds; v̄_shell is the mass-weighted
//       mean velocity of the grains around the projectile (centres within
//       (1 + shell)·R_p of its centre). On a bed that still creeps the
//       projectile rides the creeping grains: (a) compares it with them.
//   (b) depth change: over the last `depth_window` seconds the depth moved
//       (max − min) by less than depth_fraction · max(z, R_p).
//
// The first rule to hold ends the run; the time of rest is the start of its
// window and the final depth the depth there. Units SI.
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "engine/bed_state.hpp"
#include "engine/periodic_box.hpp"
#include "scene/scene.hpp"

namespace impactdem {

struct RestSample {
  double t = 0.0;               // s from the start of the impact
  double depth = 0.0;           // z [m], positive below the surface
  double speed = 0.0;           // |v_p| [m/s]
  double relative_speed = 0.0;  // |v_p − v̄_shell| [m/s]
};

struct RestVerdict {
  double time = 0.0;            // start of the window that fired [s]
  double depth = 0.0;           // depth at that time [m]
  std::string rule;             // "relative_speed" or "depth_change"
};

// What the detector remembers between samples: all an impact checkpoint
// needs to carry for the rule to decide after a resume as it would have
// (runs/impact_checkpoint.hpp).
struct RestMemory {
  std::optional<RestSample> quiet_since;  // first sample of the current quiet stretch of (a)
  std::deque<RestSample> recent;          // the samples of the last depth_window (b)
  std::optional<RestVerdict> verdict;
};

// Feeds samples in time order; returns the verdict from the sample at which a
// rule first holds (and the same verdict for every later sample).
class RestDetector {
 public:
  // length_floor: the projectile radius R_p (rule (b) at depth ≈ 0).
  RestDetector(const RestSettings& settings, double length_floor);
  std::optional<RestVerdict> add(const RestSample& s);
  const std::optional<RestVerdict>& verdict() const { return m_.verdict; }
  const RestMemory& memory() const { return m_; }
  void restore(RestMemory m) { m_ = std::move(m); }

 private:
  std::optional<RestVerdict> speed_rule(const RestSample& s);
  std::optional<RestVerdict> depth_rule(const RestSample& s);

  RestSettings settings_;
  double floor_;
  RestMemory m_;
};

// The verdict over a whole history (a replay of series.csv, tests).
std::optional<RestVerdict> find_rest(const RestSettings& settings, double length_floor,
                                     const std::vector<RestSample>& history);

// Mass-weighted mean velocity Σ m_i v_i / Σ m_i of the grains whose centres
// lie within `reach` of `centre` (periodic in x, y); nullopt if none.
std::optional<Vec3> shell_velocity(const bed::BedState& s, const bed::PeriodicBox& box, const Vec3& centre,
                                   double reach);

// The rule in words, for summary.json and the report.
std::string rest_rule_text(const RestSettings& settings);

}  // namespace impactdem
