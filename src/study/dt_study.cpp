#include "study/dt_study.hpp"

#include <cmath>
#include <map>

namespace impactdem {

std::vector<DtPoint> dt_study_points(const std::vector<ImpactRecord>& runs) {
  // Δt [µs, keyed] → seed → D
  std::map<double, std::map<long long, const ImpactRecord*>> by_dt;
  for (const auto& r : runs) by_dt[record_key(r.dt * 1e6)].emplace(r.bed_seed, &r);
  std::vector<DtPoint> out;
  if (by_dt.empty()) return out;
  const auto& ref = by_dt.begin()->second;
  EnsembleStats ref_stats;
  for (const auto& [dt_us, seeds] : by_dt) {
    DtPoint p;
    std::vector<double> d, paired;
    double wall = 0.0;
    for (const auto& [seed, r] : seeds) {
      p.dt = r->dt;
      d.push_back(r->final_depth);
      wall += r->wall_seconds;
      if (auto it = ref.find(seed); it != ref.end() && seed >= 0) paired.push_back(r->final_depth - it->second->final_depth);
    }
    p.depth = ensemble_stats(d);
    p.wall_seconds = wall / static_cast<double>(seeds.size());
    p.is_reference = out.empty();
    if (p.is_reference) ref_stats = p.depth;
    p.diff = p.depth.mean - ref_stats.mean;
    p.diff_se = std::sqrt(p.depth.se * p.depth.se + ref_stats.se * ref_stats.se);  // NaN if an N is 1
    p.paired = ensemble_stats(paired);
    if (!p.is_reference) {
      if (p.paired.n >= 2 && std::isfinite(p.paired.se))
        p.distinguishable = std::abs(p.paired.mean) > 2.0 * p.paired.se;
      else if (std::isfinite(p.diff_se))
        p.distinguishable = std::abs(p.diff) > 2.0 * p.diff_se;
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace impactdem
