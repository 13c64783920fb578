#include "study/ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <tuple>

namespace impactdem {

double sample_mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? std::numeric_limits<double>::quiet_NaN() : sum / static_cast<double>(v.size());
}

EnsembleStats ensemble_stats(const std::vector<double>& v) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  EnsembleStats e;
  e.n = static_cast<int>(v.size());
  if (v.empty()) return {0, nan, nan, nan};
  e.mean = sample_mean(v);
  if (e.n < 2) {
    e.sd = e.se = nan;
    return e;
  }
  double ss = 0.0;
  for (double x : v) ss += (x - e.mean) * (x - e.mean);
  e.sd = std::sqrt(ss / (e.n - 1));
  e.se = e.sd / std::sqrt(static_cast<double>(e.n));
  return e;
}

std::vector<CaseGroup> group_cases(const std::vector<ImpactRecord>& runs) {
  using Key = std::tuple<double, double, double, double>;
  std::map<Key, CaseGroup> groups;
  std::map<Key, std::set<long long>> seeds;
  for (const auto& r : runs) {
    const Key k{record_key(r.grain_density), record_key(r.projectile_mass), record_key(r.speed),
                record_key(r.dt * 1e6)};
    // a run without a recorded seed (older summaries) counts on its own
    if (r.bed_seed >= 0 && !seeds[k].insert(r.bed_seed).second) continue;
    CaseGroup& g = groups[k];
    g.grain_density = r.grain_density;
    g.projectile_mass = r.projectile_mass;
    g.speed = r.speed;
    g.dt = r.dt;
    g.runs.push_back(&r);
  }
  std::vector<CaseGroup> out;
  for (auto& [k, g] : groups) {
    std::stable_sort(g.runs.begin(), g.runs.end(),
                     [](const ImpactRecord* a, const ImpactRecord* b) { return a->bed_seed < b->bed_seed; });
    std::vector<double> d, t;
    for (const auto* r : g.runs) {
      d.push_back(r->final_depth);
      if (r->at_rest) t.push_back(r->time_to_rest);
    }
    g.depth = ensemble_stats(d);
    g.time_to_rest = ensemble_stats(t);
    g.at_rest = static_cast<int>(t.size());
    out.push_back(g);
  }
  return out;
}

}  // namespace impactdem
