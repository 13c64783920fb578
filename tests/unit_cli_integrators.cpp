// `impactdem integrators` end to end on a small subset (two schemes and
// ARKODE, two cases, --fast): the fields of integrators.json other tools
// read, the report, and an unknown scheme refused with the valid names.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

using impactdem::test::Result;
using impactdem::test::sh;
using impactdem::test::slurp;

}  // namespace

TEST(CliIntegrators, FastSubsetWritesTheDocumentedFields) {
  const fs::path dir = fs::temp_directory_path() / "impactdem_cli_integrators";
  fs::remove_all(dir);
  const Result r = sh(std::string(IMPACTDEM_EXE) + " integrators -o " + dir.string() +
                      " --fast --schemes verlet,rk4,arkode --cases binary,elastic");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(slurp(dir / "integrators.json"));
  ASSERT_EQ(j["schemes"].size(), 3u);
  const std::vector<std::string> names = {"verlet", "rk4", "arkode"};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& s = j["schemes"][k];
    EXPECT_EQ(s["name"], names[k]);
    for (const char* key : {"order_nominal", "force_evals_per_step", "k_critical", "k_critical_damped", "orders"})
      EXPECT_TRUE(s.contains(key)) << names[k] << " lacks " << key;
  }
  EXPECT_EQ(j["schemes"][0]["order_nominal"], 2);
  EXPECT_EQ(j["schemes"][0]["force_evals_per_step"], 1);
  EXPECT_NEAR(j["schemes"][0]["k_critical"].get<double>(), 2.0, 0.04);
  EXPECT_EQ(j["schemes"][1]["force_evals_per_step"], 4);
  EXPECT_NEAR(j["schemes"][1]["k_critical"].get<double>(), 2.0 * std::sqrt(2.0), 0.06);
  EXPECT_TRUE(j["schemes"][2]["k_critical"].is_null());
  EXPECT_TRUE(j["schemes"][0]["orders"].contains("binary"));
  EXPECT_TRUE(j["schemes"][0]["orders"].contains("elastic"));
  // 2 cases × (2 schemes × 5 Δt + 3 tolerances)
  ASSERT_EQ(j["runs"].size(), 26u);
  for (const auto& run : j["runs"]) {
    for (const char* key : {"scheme", "case", "dt", "rtol", "wall_seconds", "force_evals", "errors"})
      ASSERT_TRUE(run.contains(key)) << run.dump();
    EXPECT_NE(run["dt"].is_null(), run["rtol"].is_null()) << run.dump();  // one or the other
    EXPECT_GT(run["force_evals"].get<long>(), 0) << run.dump();
    for (const char* key : {"restitution", "duration", "max_overlap", "velocities"})
      EXPECT_TRUE(run["errors"].contains(key)) << run.dump();
    if (run["case"] == "elastic") {
      EXPECT_TRUE(run["errors"].contains("energy_drift"));
    }
  }
  const std::string md = slurp(dir / "report.md");
  for (const char* s : {"Cheapest scheme for a target error", "Fitted convergence order", "K measured"})
    EXPECT_NE(md.find(s), std::string::npos) << s;
  if (md.find("binary_wall.png") != std::string::npos) {
    EXPECT_TRUE(fs::exists(dir / "binary_wall.png"));
  }
  fs::remove_all(dir);
}

TEST(CliIntegrators, UnknownSchemeIsRefusedWithTheValidNames) {
  const fs::path dir = fs::temp_directory_path() / "impactdem_cli_integrators_bad";
  fs::remove_all(dir);
  const Result r = sh(std::string(IMPACTDEM_EXE) + " integrators -o " + dir.string() + " --fast --schemes leapfrog");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.output.find("leapfrog"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("forest_ruth"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir));
}

// `--laws`: each law's study in DIR/<law>/ (the paper law only when named).
// Verlet's predicted limit on the spring–dashpot binary is 2/ω_max of its
// stiffest mode, the tangential spring: ω_max² = 3.5 k_t/m* (k_t = 1000 N/m,
// m* = m/2 of a paper grain) — and no larger than the Δt measured on the
// contact. Orders (Tuley et al. 2010): the damped law's force jumps by c ξ̇
// at touch, so Verlet's restitution converges at first order; undamped
// (e = 1) the force is continuous there and the order is at least 2.
TEST(CliIntegrators, LawsGoToTheirOwnDirectoriesWithTheirLimitsAndOrders) {
  const fs::path dir = fs::temp_directory_path() / "impactdem_cli_integrators_laws";
  fs::remove_all(dir);
  const Result r = sh(std::string(IMPACTDEM_EXE) + " integrators -o " + dir.string() +
                      " --fast --schemes verlet,rk4 --cases binary,elastic --laws spring_dashpot");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "integrators.json")) << "the paper law was not asked for";
  const auto j = nlohmann::json::parse(slurp(dir / "spring_dashpot" / "integrators.json"));
  const auto& verlet = j["schemes"][0];
  ASSERT_EQ(verlet["name"], "verlet");
  const double m_eff = 0.5 * 200.0 * 4.0 / 3.0 * M_PI * 1e-9;
  const double predicted = 2.0 / std::sqrt(3.5 * 1000.0 / m_eff);  // 2.19e-5 s
  EXPECT_NEAR(verlet["dt_critical_predicted"].get<double>(), predicted, 1e-6 * predicted);
  EXPECT_GE(verlet["dt_critical_measured"].get<double>(), predicted);
  const double damped = verlet["orders"]["binary"], elastic = verlet["orders"]["elastic"];
  EXPECT_GT(damped, 0.8);
  EXPECT_LT(damped, 1.3);
  EXPECT_GT(elastic, 1.8);
  EXPECT_NE(slurp(dir / "spring_dashpot" / "report.md").find("Δt measured"), std::string::npos);
  const Result bad = sh(std::string(IMPACTDEM_EXE) + " integrators -o " + (dir / "bad").string() + " --laws hooke");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.output.find("walton_braun"), std::string::npos) << bad.output;
  fs::remove_all(dir);
}
