// The scheme registry: names accepted and refused (with the valid list,
// file, key and line), the SUNDIALS table list against SUNDIALS itself, and
// the run-time Δt check with the running scheme's own limit.
#include <gtest/gtest.h>

#include <arkode/arkode_butcher_dirk.h>
#include <arkode/arkode_butcher_erk.h>

#include <cmath>
#include <string>

#include "fewbody/integrate.hpp"
#include "physics/closed_forms.hpp"
#include "physics/sphere.hpp"
#include "physics/stability.hpp"
#include "schemes/integrator_names.hpp"
#include "scene/scene_error.hpp"
#include "schemes/scheme.hpp"

using namespace impactdem;

namespace {

const char* kScene = R"(
[integrator]
method = "verlet"
[run]
duration = 1e-4
[[particle]]
position = [0.0, 0.0, 0.0011]
velocity = [0.0, 0.0, -0.5]
radius = 1e-3
density = 200.0
)";

std::string with(const std::string& line) {
  std::string s = kScene;
  const std::string from = "method = \"verlet\"";
  return s.replace(s.find(from), from.size(), line);
}

std::string error_of(const std::string& text) {
  try {
    load_scene_from_string(text, "bad.toml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SchemeNames, EveryMethodNameLoadsAndRoundTrips) {
  for (const auto& [method, name] : integrator_method_table()) {
    const Scene s = load_scene_from_string(with("method = \"" + std::string(name) + "\""), "ok.toml");
    EXPECT_EQ(s.integrator.method, method) << name;
    EXPECT_EQ(to_string(method), name);
  }
  for (IntegratorMethod m : schemes::fixed_step_methods())
    EXPECT_EQ(schemes::scheme_info(m).name, to_string(m));
}

TEST(SchemeNames, UnknownMethodIsRefusedNamingTheValidOnes) {
  const std::string msg = error_of(with("method = \"leapfrog\""));
  EXPECT_NE(msg.find("bad.toml:3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("method"), std::string::npos) << msg;
  EXPECT_NE(msg.find("leapfrog"), std::string::npos) << msg;
  for (const auto& [m, name] : integrator_method_table())
    EXPECT_NE(msg.find(std::string(name)), std::string::npos) << name << " missing from: " << msg;
}

TEST(SchemeNames, UnknownArkodeSchemeIsRefusedNamingTheValidOnes) {
  const std::string msg = error_of(with("method = \"arkode\"\nscheme = \"ARKODE_RK_9_9_9\""));
  EXPECT_NE(msg.find("bad.toml:4"), std::string::npos) << msg;
  EXPECT_NE(msg.find("scheme"), std::string::npos) << msg;
  for (const std::string name : {"explicit", "implicit", "ARKODE_VERNER_8_5_6", "ARKODE_SDIRK_2_1_2"})
    EXPECT_NE(msg.find(name), std::string::npos) << name << " missing from: " << msg;
}

// The list in schemes/integrator_names.cpp against SUNDIALS: every name loads
// as the kind of table it is said to be, with the order it is said to have,
// and an embedding (adaptive steps need one).
TEST(SchemeNames, EveryArkodeTableNameIsASundialsTableOfItsOrder) {
  for (const ArkodeTable& t : arkode_tables()) {
    const std::string name(t.name);
    ARKodeButcherTable b =
        t.implicit ? ARKodeButcherTable_LoadDIRKByName(name.c_str()) : ARKodeButcherTable_LoadERKByName(name.c_str());
    ASSERT_NE(b, nullptr) << name;
    EXPECT_EQ(b->q, t.order) << name;
    EXPECT_GT(b->p, 0) << name << " has no embedding";
    ARKodeButcherTable_Free(b);
  }
  EXPECT_GE(arkode_tables().size(), 30u);
}

TEST(SchemeNames, ArkodeTableRunsWithEventLocation) {
  // Two grains head-on (closed forms: physics/closed_forms.hpp), with an
  // explicit 8th-order and an implicit 4th-order table: the touch and
  // separation events still give e to 1e-6.
  FewBodySystem sys;
  sys.gravity = Vec3::Zero();
  const double r = 1e-3, m = sphere_mass(r, 200.0);
  for (int k = 0; k < 2; ++k) {
    sys.radius.push_back(r);
    sys.mass.push_back(m);
    sys.inertia.push_back(0.4 * m * r * r);
  }
  FewBodyState s;
  s.x = {Vec3(-1.0005e-3, 0, 0), Vec3(1.0005e-3, 0, 0)};
  s.v = {Vec3(0.25, 0, 0), Vec3(-0.25, 0, 0)};
  s.w = {Vec3::Zero(), Vec3::Zero()};
  IntegrateOptions io;
  io.duration = 4e-6 + 2.0 * closed_form::contact_duration(sys.contact, 0.5 * m);
  for (const std::string table : {"ARKODE_FEHLBERG_13_7_8", "ARKODE_SDIRK_5_3_4"}) {
    IntegratorSettings set;
    set.method = IntegratorMethod::arkode;
    set.scheme = table;
    set.rtol = set.atol = 1e-9;
    const FewBodyResult res = integrate(sys, s, set, io);
    ASSERT_FALSE(res.failure) << table << ": " << res.failure->message;
    ASSERT_EQ(res.contacts.size(), 1u) << table;
    EXPECT_NEAR(res.contacts[0].restitution(), closed_form::restitution(sys.contact), 1e-6) << table;
    EXPECT_GT(res.force_evals, res.steps) << table;
  }
}

// The run-time Δt check uses the running scheme's K_crit: at ω_max Δt = 2.5,
// RK4 (K = 2√2) runs, Verlet (2) and Forest–Ruth (1.5734) are refused, each
// message naming its own limit; explicit Euler is refused at any Δt.
TEST(SchemeStability, RunTimeCheckUsesTheSchemesOwnLimit) {
  FewBodySystem sys;
  const double r = 1e-3, m = sphere_mass(r, 200.0);
  sys.radius = {r};
  sys.mass = {m};
  sys.inertia = {0.4 * m * r * r};
  sys.walls.push_back({Vec3::Zero(), Vec3::UnitZ()});
  const double omega = stability_limit(sys.contact, sys.lightest_effective_mass()).omega_max;
  IntegratorSettings s;
  s.dt = 2.5 / omega;
  s.method = IntegratorMethod::rk4;
  EXPECT_NO_THROW(check_scheme_time_step(sys, s));
  s.method = IntegratorMethod::verlet;
  EXPECT_THROW(check_scheme_time_step(sys, s), StabilityError);
  s.method = IntegratorMethod::forest_ruth;
  try {
    check_scheme_time_step(sys, s);
    ADD_FAILURE() << "forest_ruth at K = 2.5 was not refused";
  } catch (const StabilityError& e) {
    EXPECT_NE(std::string(e.what()).find("forest_ruth"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1.5734"), std::string::npos) << e.what();
  }
  s.method = IntegratorMethod::euler;
  s.dt = 1e-9;
  EXPECT_THROW(check_scheme_time_step(sys, s), StabilityError);
  s.allow_unstable_dt = true;
  EXPECT_NO_THROW(check_scheme_time_step(sys, s));
}
