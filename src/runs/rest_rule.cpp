#include "runs/rest_rule.hpp"

#include <algorithm>
#include <cstdio>

namespace impactdem {

RestDetector::RestDetector(const RestSettings& settings, double length_floor)
    : settings_(settings), floor_(length_floor) {}

// (a): both speeds below their thresholds at every sample of a stretch at
// least `window` long; the rest time is the stretch's first sample.
std::optional<RestVerdict> RestDetector::speed_rule(const RestSample& s) {
  const bool quiet = s.speed < settings_.speed && s.relative_speed < settings_.relative_speed;
  if (!quiet) {
    m_.quiet_since.reset();
    return std::nullopt;
  }
  if (!m_.quiet_since) m_.quiet_since = s;
  // 1e-12 s: sample times are k·Δt in binary64, a window of n samples must count as full
  if (s.t - m_.quiet_since->t >= settings_.window - 1e-12)
    return RestVerdict{m_.quiet_since->t, m_.quiet_since->depth, "relative_speed"};
  return std::nullopt;
}

// (b): once the retained samples span depth_window, their depth range
// against depth_fraction · max(z, R_p); the rest time is the window's start.
std::optional<RestVerdict> RestDetector::depth_rule(const RestSample& s) {
  m_.recent.push_back(s);
  const double start = s.t - settings_.depth_window + 1e-12;
  // keep exactly one sample at or before the window's start
  while (m_.recent.size() >= 2 && m_.recent[1].t <= start) m_.recent.pop_front();
  if (settings_.depth_fraction <= 0.0 || m_.recent.front().t > start) return std::nullopt;
  const auto [lo, hi] = std::minmax_element(m_.recent.begin(), m_.recent.end(),
                                            [](const RestSample& a, const RestSample& b) { return a.depth < b.depth; });
  const double range = hi->depth - lo->depth;
  if (range < settings_.depth_fraction * std::max(s.depth, floor_))
    return RestVerdict{m_.recent.front().t, m_.recent.front().depth, "depth_change"};
  return std::nullopt;
}

std::optional<RestVerdict> RestDetector::add(const RestSample& s) {
  if (m_.verdict) return m_.verdict;
  auto a = speed_rule(s);
  auto b = depth_rule(s);
  // Both at once: the one whose window started first (ties: the speed rule).
  if (a && b) m_.verdict = b->time < a->time ? b : a;
  else if (a) m_.verdict = a;
  else if (b) m_.verdict = b;
  return m_.verdict;
}

std::optional<RestVerdict> find_rest(const RestSettings& settings, double length_floor,
                                     const std::vector<RestSample>& history) {
  RestDetector d(settings, length_floor);
  for (const auto& s : history)
    if (auto v = d.add(s)) return v;
  return std::nullopt;
}

std::optional<Vec3> shell_velocity(const bed::BedState& s, const bed::PeriodicBox& box, const Vec3& centre,
                                   double reach) {
  Vec3 momentum = Vec3::Zero();
  double mass = 0.0;
  const double reach2 = reach * reach;
  for (bed::Index i = 0; i < s.size(); ++i) {
    if (box.separation(s.x[i], centre).squaredNorm() >= reach2) continue;
    momentum += s.mass[i] * s.v[i];
    mass += s.mass[i];
  }
  if (mass <= 0.0) return std::nullopt;
  return Vec3(momentum / mass);
}

std::string rest_rule_text(const RestSettings& r) {
  char b[400];
  std::snprintf(b, sizeof b,
                "(a) |v_p| < %g m/s and |v_p - v_shell| < %g m/s for %g s (v_shell: mean velocity of the grains "
                "within %g R_p of the projectile's surface), or (b) depth range over %g s < %g x max(z, R_p); "
                "time_to_rest = start of the window that fired",
                r.speed, r.relative_speed, r.window, r.shell, r.depth_window, r.depth_fraction);
  return b;
}

}  // namespace impactdem
