#include "study/law_study.hpp"

#include <cmath>
#include <map>

namespace impactdem {

std::vector<LawPoint> law_study_points(const std::vector<ImpactRecord>& runs) {
  // model → seed → run (a seed seen twice, through two sweep files, counts once)
  std::map<std::string, std::map<long long, const ImpactRecord*>> by_law;
  for (const auto& r : runs) by_law[r.contact_model].emplace(r.bed_seed, &r);
  std::vector<LawPoint> out;
  if (!by_law.count("paper") || by_law.size() < 2) return out;
  auto point = [](const std::string& model, const std::map<long long, const ImpactRecord*>& seeds) {
    LawPoint p;
    p.model = model;
    std::vector<double> d, rest;
    double wall = 0.0;
    for (const auto& [seed, r] : seeds) {
      p.contact_keys = r->contact_keys;
      d.push_back(r->final_depth);
      if (r->at_rest) rest.push_back(r->time_to_rest);
      wall += r->wall_seconds;
    }
    p.depth = ensemble_stats(d);
    p.time_to_rest = ensemble_stats(rest);
    p.wall_seconds = wall / static_cast<double>(seeds.size());
    return p;
  };
  out.push_back(point("paper", by_law.at("paper")));
  out.front().is_reference = true;
  const EnsembleStats ref = out.front().depth;
  for (const auto& [model, seeds] : by_law) {
    if (model == "paper") continue;
    LawPoint p = point(model, seeds);
    p.diff = p.depth.mean - ref.mean;
    p.diff_se = std::sqrt(p.depth.se * p.depth.se + ref.se * ref.se);  // NaN if an N is 1
    p.distinguishable = std::isfinite(p.diff_se) && std::abs(p.diff) > 2.0 * p.diff_se;
    out.push_back(p);
  }
  return out;
}

}  // namespace impactdem
