#include "study/sweep_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>
#include <tuple>
#include <toml++/toml.h>

#include "bed/bed_protocol.hpp"
#include "scene/scene_error.hpp"
#include "scene/toml_section.hpp"

namespace impactdem {
namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

}  // namespace

std::string bed_id_for(double grain_density) { return "rho" + fmt("%04.0f", grain_density); }

std::vector<std::string> SweepSpec::bed_ids() const {
  std::vector<std::string> ids;
  for (const auto& c : cases)
    if (std::find(ids.begin(), ids.end(), c.bed_id) == ids.end()) ids.push_back(c.bed_id);
  return ids;
}

std::vector<std::string> SweepSpec::bed_overrides(const std::string& bed_id) const {
  for (const auto& c : cases)
    if (c.bed_id == bed_id) {
      std::vector<std::string> o = set;
      o.push_back("bed.density=" + fmt("%.17g", c.grain_density));
      return o;
    }
  throw std::runtime_error(file.string() + ": no bed '" + bed_id + "' in this sweep");
}

const SweepCase& SweepSpec::find(const std::string& id) const {
  for (const auto& c : cases)
    if (c.id == id) return c;
  std::string known;
  for (const auto& c : cases) known += (known.empty() ? "" : ", ") + c.id;
  throw std::runtime_error(file.string() + ": no case '" + id + "' (known: " + known + ")");
}

SweepSpec load_sweep(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream in(file);
  if (!in) throw SceneError(name + ": cannot open the sweep file");
  std::ostringstream text;
  text << in.rdbuf();
  toml::table root;
  try {
    check_toml_text(text.str(), name);
    root = toml::parse(text.str(), name);
  } catch (const toml::parse_error& e) {
    throw SceneError(name + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": malformed TOML: " + std::string(e.description()));
  }
  for (auto&& [key, node] : root)
    if (key.str() != "sweep" && key.str() != "grid")
      throw SceneError(name + ":" + std::to_string(node.source().begin.line) + ": unknown section '" +
                       std::string(key.str()) + "' (expected [sweep] and [[grid]])");
  const toml::table* sweep = root["sweep"].as_table();
  if (!sweep) throw SceneError(name + ": [sweep]: required section is missing");
  SweepSpec spec;
  spec.file = file;
  TomlSection s(*sweep, "[sweep]", name);
  std::string scene;
  s.require("scene", scene);
  spec.scene = std::filesystem::path(scene).is_absolute() ? std::filesystem::path(scene)
                                                           : file.parent_path() / scene;
  if (const toml::node* n = sweep->get("set")) {
    const toml::array* a = n->as_array();
    if (!a) s.fail("set", "expected an array of \"section.key=value\" strings");
    for (const auto& e : *a) {
      if (!e.is_string()) s.fail("set", "expected an array of \"section.key=value\" strings");
      spec.set.push_back(*e.value<std::string>());
    }
  }
  for (auto&& [key, node] : *sweep)
    if (key.str() != "scene" && key.str() != "set") s.fail(key.str(), "unknown key");
  const toml::array* grids = root["grid"].as_array();
  if (!grids || !grids->is_array_of_tables() || grids->empty())
    throw SceneError(name + ": [[grid]]: at least one grid is required");

  // Projectile diameter from the base scene (for the masses).
  const Scene base = load_scene(spec.scene.string(), spec.set);
  if (!base.bed) throw SceneError(name + ": [sweep] scene: " + spec.scene.string() + " is not a bed scene");
  const double diameter = base.projectile ? base.projectile->diameter : ProjectileSettings{}.diameter;
  const double volume = std::numbers::pi / 6.0 * diameter * diameter * diameter;

  std::set<std::string> seen;
  for (std::size_t g = 0; g < grids->size(); ++g) {
    const toml::table& t = *grids->get(g)->as_table();
    TomlSection gs(t, "[[grid]] #" + std::to_string(g), name);
    auto numbers = [&](const char* key) {
      std::vector<double> v;
      const toml::node* n = t.get(key);
      if (!n) gs.fail(key, "required value is missing");
      const toml::array* a = n->as_array();
      if (!a || a->empty()) gs.fail(key, "expected a non-empty array of numbers");
      for (const auto& e : *a) {
        if (auto d = e.value_exact<double>()) v.push_back(*d);
        else if (auto i = e.value_exact<std::int64_t>()) v.push_back(static_cast<double>(*i));
        else gs.fail(key, "expected a non-empty array of numbers");
        if (!std::isfinite(v.back())) gs.fail(key, "every value must be a finite number");  // inf, nan
      }
      return v;
    };
    const auto pd = numbers("projectile_density");
    const auto speeds = numbers("speed");
    const auto gd = numbers("grain_density");
    for (double v : pd)
      if (!(v > 0.0)) gs.fail("projectile_density", "every value must be > 0");
    for (double v : speeds)
      if (!(v >= 0.0)) gs.fail("speed", "every value must be ≥ 0");
    for (double v : gd)
      if (!(v > 0.0)) gs.fail("grain_density", "every value must be > 0");
    std::vector<double> dts{base.integrator.dt};
    if (t.get("dt")) dts = numbers("dt");
    for (double v : dts)
      if (!(v > 0.0)) gs.fail("dt", "every value must be > 0 (seconds)");
    for (auto&& [key, node] : t)
      if (key.str() != "projectile_density" && key.str() != "speed" && key.str() != "grain_density" &&
          key.str() != "dt")
        gs.fail(key.str(), "unknown key (expected projectile_density, speed, grain_density, dt)");
    for (double rho_g : gd)
      for (double rho_p : pd)
        for (double u : speeds)
          for (double dt : dts) {
          SweepCase c;
          c.grain_density = rho_g;
          c.projectile_density = rho_p;
          c.projectile_mass = rho_p * volume;
          c.speed = u;
          c.bed_id = bed_id_for(rho_g);
          c.dt = dt;
          c.id = c.bed_id + "-m" + fmt("%.2f", c.projectile_mass * 1e3) + "g-u" + fmt("%.2f", u);
          if (dt != base.integrator.dt) c.id += "-dt" + fmt("%g", dt * 1e6) + "us";
          if (!seen.insert(c.id).second) continue;
          c.overrides = spec.set;
          c.overrides.push_back("bed.density=" + fmt("%.17g", rho_g));
          c.overrides.push_back("projectile.density=" + fmt("%.17g", rho_p));
          c.overrides.push_back("projectile.speed=" + fmt("%.17g", u));
          if (dt != base.integrator.dt) c.overrides.push_back("integrator.dt=" + fmt("%.17g", dt));
          spec.cases.push_back(c);
          }
  }
  std::sort(spec.cases.begin(), spec.cases.end(), [](const SweepCase& a, const SweepCase& b) {
    return std::tie(a.grain_density, a.projectile_mass, a.speed, b.dt) <
           std::tie(b.grain_density, b.projectile_mass, b.speed, a.dt);  // Δt descending
  });
  // Every case's scene must load (bad overrides fail now, not mid-sweep).
  // An unstable Δt is refused here too, with the limit and a safe value.
  for (const auto& c : spec.cases) {
    const Scene sc = load_scene(spec.scene.string(), c.overrides);
    try {
      (void)bed::check_bed_time_step(*sc.bed, sc.contact, sc.integrator.dt, sc.integrator.allow_unstable_dt);
    } catch (const std::exception& e) {
      throw SceneError(name + ": case " + c.id + ": " + e.what());
    }
  }
  return spec;
}

}  // namespace impactdem
