// Answer files (docs/reliability.md): physics results stored in
// tests/reference/ and compared with stated tolerances, so that a physics
// regression fails even when every run stays deterministic — as SUNDIALS
// keeps .out files and LAMMPS its force references. A deliberate change of
// the physics regenerates them: IMPACTDEM_WRITE_REFERENCE=1 ctest -R Reference
// (then say why in the commit).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <unistd.h>

#include "runs/impact_run.hpp"
#include "scene/scene.hpp"
#include "validation/contact_cases.hpp"
#include "validation/contact_suite.hpp"

#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace impactdem;

namespace {

using impactdem::test::slurp;

const fs::path kReference = fs::path(IMPACTDEM_SOURCE_DIR) / "tests" / "reference";
bool writing() { return std::getenv("IMPACTDEM_WRITE_REFERENCE") != nullptr; }

fs::path work(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("impactdem-reference-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  return d;
}

using Series = std::vector<std::pair<double, double>>;  // (t [s], depth [m])

Series depth_series(const fs::path& csv) {
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);  // header: t,projectile_x,projectile_y,projectile_z,depth,...
  EXPECT_EQ(line.rfind("t,projectile_x,projectile_y,projectile_z,depth,", 0), 0u) << line;
  Series s;
  while (std::getline(in, line)) {
    double v[5];
    std::size_t pos = 0;
    for (double& x : v) {
      x = std::strtod(line.c_str() + pos, nullptr);
      pos = line.find(',', pos) + 1;
    }
    s.push_back({v[0], v[4]});
  }
  return s;
}

// The impact of tests/reference/impact_scene.toml on its bed, with `sets`.
Series impact(const fs::path& bed, const std::vector<std::string>& sets) {
  const Scene scene = load_scene((kReference / "impact_scene.toml").string(), sets);
  RunOptions o;
  o.threads = 2;
  o.progress = false;
  if (!bed_ready(bed)) {
    o.out_dir = bed;
    EXPECT_EQ(prepare_bed(scene, o), 0);
  }
  o.out_dir = work("impact");
  EXPECT_EQ(run_impact_from_bed(scene, bed, o), 0);
  const Series s = depth_series(o.out_dir / "series.csv");
  fs::remove_all(o.out_dir);
  return s;
}

double max_difference(const Series& a, const Series& b) {
  EXPECT_EQ(a.size(), b.size());
  double d = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
    EXPECT_NEAR(a[k].first, b[k].first, 1e-12);
    d = std::max(d, std::abs(a[k].second - b[k].second));
  }
  return d;
}

}  // namespace

// The depth z(t) of a small impact against tests/reference/impact_depth.csv.
// Tolerance: 2 × the largest difference between this impact at Δt = 5 µs and
// at 2.5 µs (measured when the file was made, stated in the file's header):
// grain packings are chaotic, so any change at the grain level — a rounding
// difference of another compiler included — moves z(t) by about as much as
// halving Δt does; a change of the physics moves it more. That the check can
// fail is shown on a physics change: u₀ 10 % higher must not match.
TEST(Reference, SmallImpactDepthSeries) {
  const fs::path bed = work("bed");
  const Series now = impact(bed, {});
  const fs::path file = kReference / "impact_depth.csv";
  if (writing()) {
    const Series half = impact(bed, {"integrator.dt=2.5e-6", "impact.steps=8000"});
    const double spread = max_difference(now, half);
    std::ostringstream out;
    out << "# depth z(t) = h_s - (z_p - R_p) [m] of tests/reference/impact_scene.toml (docs/impact.md)\n"
        << "# tolerance " << 2.0 * spread << " m = 2 x max |z(dt=5us) - z(dt=2.5us)| = 2 x " << spread << " m\n"
        << "t,depth\n";
    char b[64];
    for (const auto& [t, z] : now) {
      std::snprintf(b, sizeof b, "%.10g,%.10g\n", t, z);
      out << b;
    }
    std::ofstream(file) << out.str();
  }
  std::istringstream in(slurp(file));
  std::string line, tol_word;
  std::getline(in, line);
  std::getline(in, line);
  double tolerance = 0.0;
  std::istringstream(line) >> tol_word >> tol_word >> tolerance;  // "# tolerance X m ..."
  ASSERT_GT(tolerance, 0.0) << "no tolerance in " << file;
  std::getline(in, line);
  ASSERT_EQ(line, "t,depth");
  Series ref;
  for (double t, z; std::getline(in, line) && std::sscanf(line.c_str(), "%lf,%lf", &t, &z) == 2;) ref.push_back({t, z});
  ASSERT_GT(ref.size(), 100u);
  const double d = max_difference(now, ref);
  EXPECT_LE(d, tolerance) << "the depth series moved by " << d << " m (tolerance " << tolerance << " m)";
  // Physics must show: at 0.55 m/s instead of 0.5 the projectile goes deeper
  // by more than the tolerance.
  const double faster = max_difference(impact(bed, {"projectile.speed=0.55"}), ref);
  EXPECT_GT(faster, tolerance) << "a 10 % faster impact is within the tolerance: the check could not fail";
  // and the depth itself is physical: it goes into the bed, and no deeper than
  // free fall from the surface would take it, u₀ t + g t²/2 (the start is at
  // or above the surface).
  const double t = now.back().first;
  EXPECT_GT(now.back().second, 1e-3);
  EXPECT_LT(now.back().second, 0.5 * t + 0.5 * 9.8 * t * t);
  fs::remove_all(bed);
}

// The contact suite's figures (`impactdem contact --fast`) against
// tests/reference/contact_suite.json: per case the stability limit, the
// Verlet 5 µs values and the tightest ARKODE values of every observable.
// Tolerances: Δt_crit 1e-12 relative (a closed form, arithmetic only);
// Verlet 5 µs 1e-9 relative (a fixed-step run: only rounding, ≤ 1e-12 over its
// steps, may differ between builds, while a change of the law or integrator
// moves it by its own error, ≥ 1e-6 — docs/validation.md); ARKODE rtol 1e-12
// 1e-8 relative (adaptive steps may differ at rounding; the solution is within
// ≈ 1e-10 of the exact one, the suite's own acceptance is 1e-6).
TEST(Reference, ContactSuiteFigures) {
  ContactSuiteOptions o;
  o.laws = {ContactModel::paper};  // the paper law's reference figures
  o.out_dir = work("contact");
  o.fast = true;
  ASSERT_EQ(run_contact_suite(o), 0);
  const auto got = nlohmann::json::parse(slurp(o.out_dir / "contact_suite.json"));
  nlohmann::json now = nlohmann::json::object();
  const std::vector<ContactCase> cases = contact_cases();
  for (const auto& c : got["cases"]) {
    nlohmann::json e;
    for (const auto& k : cases)
      if (k.name == c["name"])
        for (const auto& ob : k.observables) e["observables"].push_back(ob.name);
    e["dt_critical"] = c["dt_critical"];
    for (const auto& p : c["verlet"])
      if (p["dt"].get<double>() == 5e-6) e["verlet_5us"] = p["values"];
    e["arkode_tightest"] = c["arkode"].back()["values"];
    now[c["name"].get<std::string>()] = e;
  }
  const fs::path file = kReference / "contact_suite.json";
  if (writing()) std::ofstream(file) << now.dump(1) << "\n";
  const auto ref = nlohmann::json::parse(slurp(file));
  ASSERT_EQ(ref.size(), now.size());
  auto close = [](const nlohmann::json& a, const nlohmann::json& b, double rel, const std::string& what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (a[k].is_null() || b[k].is_null()) {
        EXPECT_EQ(a[k].is_null(), b[k].is_null()) << what << " #" << k;
        continue;
      }
      const double x = a[k].get<double>(), y = b[k].get<double>();
      EXPECT_LE(std::abs(x - y), rel * std::max(std::abs(y), 1e-300)) << what << " #" << k << ": " << x << " vs " << y;
    }
  };
  for (const auto& [name, r] : ref.items()) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(now.contains(name));
    const auto& n = now[name];
    EXPECT_EQ(n["observables"], r["observables"]);
    close(nlohmann::json::array({n["dt_critical"]}), nlohmann::json::array({r["dt_critical"]}), 1e-12, "dt_critical");
    if (r.contains("verlet_5us")) close(n["verlet_5us"], r["verlet_5us"], 1e-9, "Verlet 5 µs");
    close(n["arkode_tightest"], r["arkode_tightest"], 1e-8, "ARKODE tightest");
  }
  fs::remove_all(o.out_dir);
}
