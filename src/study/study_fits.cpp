#include "study/study_fits.hpp"

#include <cmath>
#include <map>
#include <set>

namespace impactdem {
namespace {

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

StudyFits fit_study(const std::vector<ImpactRecord>& runs, double g) {
  StudyFits out;
  std::map<std::pair<double, double>, std::vector<const ImpactRecord*>> by_rho_speed, by_mass_speed;
  for (const auto& r : runs) {
    by_rho_speed[{record_key(r.grain_density), record_key(r.speed)}].push_back(&r);
    by_mass_speed[{record_key(r.projectile_mass), record_key(r.speed)}].push_back(&r);
  }
  for (const auto& [k, group] : by_rho_speed) {
    MassFit m{k.first, k.second, {}, {}, {}};
    std::set<double> distinct;
    for (const auto* r : group) {
      m.mass.push_back(r->projectile_mass);
      m.depth.push_back(r->final_depth);
      distinct.insert(record_key(r->projectile_mass));
    }
    if (distinct.size() < 2) continue;
    m.fit = fit_line(m.mass, m.depth);
    out.depth_vs_mass.push_back(m);
  }
  for (const auto& [k, group] : by_mass_speed) {
    DensityFit d{k.first, k.second, {}, {}, {}};
    std::set<double> distinct;
    for (const auto* r : group) {
      d.density.push_back(r->grain_density);
      d.depth.push_back(r->final_depth);
      distinct.insert(record_key(r->grain_density));
    }
    if (distinct.size() < 2) continue;
    d.fit = fit_inverse_density(d.density, d.depth);
    out.depth_vs_inverse_density.push_back(d);
  }
  for (const auto& r : runs) {
    if (r.t.size() < 5) continue;
    KatsuragiDurianFit kd;
    try {
      kd = fit_katsuragi_durian(r.projectile_mass, g, r.speed, r.t, r.depth);
    } catch (const std::exception& e) {  // one failed fit does not cost the report
      kd.message = e.what();
    }
    out.katsuragi_durian.push_back({&r, kd});
  }
  return out;
}

nlohmann::json fits_to_json(const StudyFits& f) {
  nlohmann::json j;
  j["units"] = "SI: depth m, mass kg, speed m/s, density kg/m³, slope m/kg, A m, B m·kg/m³, k N/m, d1 m";
  j["depth_vs_mass"] = nlohmann::json::array();
  for (const auto& m : f.depth_vs_mass)
    j["depth_vs_mass"].push_back({{"grain_density", m.grain_density}, {"speed", m.speed},
                                  {"slope", num(m.fit.slope)}, {"slope_stderr", num(m.fit.slope_stderr)},
                                  {"intercept", num(m.fit.intercept)},
                                  {"intercept_stderr", num(m.fit.intercept_stderr)}, {"r2", num(m.fit.r2)},
                                  {"n", m.fit.n}, {"residuals", m.fit.residuals}, {"mass", m.mass},
                                  {"depth", m.depth}});
  j["depth_vs_inverse_density"] = nlohmann::json::array();
  for (const auto& d : f.depth_vs_inverse_density)
    j["depth_vs_inverse_density"].push_back({{"mass", d.mass}, {"speed", d.speed}, {"A", num(d.fit.A)},
                                             {"A_stderr", num(d.fit.A_stderr)}, {"B", num(d.fit.B)},
                                             {"B_stderr", num(d.fit.B_stderr)}, {"r2", num(d.fit.r2)},
                                             {"n", d.fit.n}, {"residuals", d.fit.residuals},
                                             {"density", d.density}, {"depth", d.depth}});
  j["katsuragi_durian"] = nlohmann::json::array();
  for (const auto& k : f.katsuragi_durian)
    j["katsuragi_durian"].push_back({{"run", k.run->id}, {"mass", k.run->projectile_mass},
                                     {"speed", k.run->speed}, {"grain_density", k.run->grain_density},
                                     {"k", num(k.fit.k)}, {"k_stderr", num(k.fit.k_stderr)},
                                     {"d1", num(k.fit.d1)}, {"d1_stderr", num(k.fit.d1_stderr)},
                                     {"rms", num(k.fit.rms)}, {"n", k.fit.n}, {"converged", k.fit.converged},
                                     {"message", k.fit.message}});
  return j;
}

}  // namespace impactdem
