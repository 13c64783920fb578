// Scene files: the keys of docs/scenes.md, defaults, overrides, and bad input naming
// file, key and line.
#include <gtest/gtest.h>

#include "scene/scene.hpp"
#include "scene/scene_error.hpp"

using namespace impactdem;

namespace {

const char* kSpecExample = R"(
[contact]
kn = 1000.0
ks = 1000.0
gamma_n = 0.6
mu = 0.1
[gravity]
g = [0.0, 0.0, -9.8]
[integrator]
method = "verlet"
dt = 5e-6
[run]
duration = 0.01
[output]
interval = 1e-5
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
[[particle]]
position = [0.0, 0.0, 0.0011]
velocity = [0.0, 0.0, -0.5]
angular_velocity = [0.0, 0.0, 0.0]
radius = 1e-3
density = 200.0
)";

// The message of the SceneError thrown by loading `text`, or "" if none.
std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    load_scene_from_string(text, "bad.toml", sets);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

}  // namespace

TEST(Scene, SpecExampleLoads) {
  const Scene s = load_scene_from_string(kSpecExample, "spec.toml");
  EXPECT_TRUE(s.is_explicit());
  ASSERT_EQ(s.particles.size(), 1u);
  EXPECT_DOUBLE_EQ(s.particles[0].velocity.z(), -0.5);
  EXPECT_DOUBLE_EQ(s.run.duration, 0.01);
  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.integrator.method, IntegratorMethod::verlet);
}

TEST(Scene, DefaultsAreTable1) {
  const Scene s = load_scene_from_string(
      "[run]\nduration = 1e-3\n[[particle]]\nposition = [0,0,0]\nradius = 1e-3\ndensity = 200\n", "d.toml");
  EXPECT_DOUBLE_EQ(s.contact.kn, 1000.0);
  EXPECT_DOUBLE_EQ(s.contact.ks, 1000.0);
  EXPECT_DOUBLE_EQ(s.contact.gamma_n, 0.6);
  EXPECT_DOUBLE_EQ(s.contact.mu, 0.1);
  EXPECT_DOUBLE_EQ(s.gravity.z(), -9.8);
  EXPECT_DOUBLE_EQ(s.integrator.dt, 5e-6);
}

TEST(Scene, SetOverridesScalarsArraysAndStrings) {
  const Scene s = load_scene_from_string(kSpecExample, "spec.toml",
                                         {"contact.kn=2e4", "gravity.g=[0,0,0]", "integrator.method=arkode",
                                          "integrator.rtol=1e-9"});
  EXPECT_DOUBLE_EQ(s.contact.kn, 2e4);
  EXPECT_DOUBLE_EQ(s.gravity.z(), 0.0);
  EXPECT_EQ(s.integrator.method, IntegratorMethod::arkode);
  EXPECT_DOUBLE_EQ(s.integrator.rtol, 1e-9);
  // An override is validated like a file value.
  EXPECT_NE(error_of(kSpecExample, {"contact.mu=-1"}).find("mu"), std::string::npos);
}

struct BadCase {
  const char* what;
  std::string from, to;
  const char* key;  // must appear in the message
  int line;         // line the message must cite (1-based, in kSpecExample after the edit)
};

class BadScene : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadScene, MessageNamesFileKeyAndLine) {
  const BadCase& c = GetParam();
  const std::string msg = error_of(replace(kSpecExample, c.from, c.to));
  ASSERT_FALSE(msg.empty()) << c.what << ": accepted";
  EXPECT_NE(msg.find("bad.toml"), std::string::npos) << msg;
  EXPECT_NE(msg.find(c.key), std::string::npos) << msg;
  EXPECT_NE(msg.find("bad.toml:" + std::to_string(c.line) + ":"), std::string::npos) << msg;
}

// Line numbers count from the leading newline of kSpecExample (line 1 is empty).
INSTANTIATE_TEST_SUITE_P(
    Scene, BadScene,
    ::testing::Values(BadCase{"malformed", "kn = 1000.0", "kn = = 1000.0", "malformed", 3},
                      BadCase{"unknown key", "ks = 1000.0", "kss = 1000.0", "kss", 4},
                      BadCase{"wrong type", "gamma_n = 0.6", "gamma_n = \"big\"", "gamma_n", 5},
                      BadCase{"negative radius", "radius = 1e-3", "radius = -1e-3", "radius", 23},
                      BadCase{"negative density", "density = 200.0", "density = -200.0", "density", 24},
                      BadCase{"negative stiffness", "kn = 1000.0", "kn = -1000.0", "kn", 3},
                      BadCase{"negative mu", "mu = 0.1", "mu = -0.1", "mu", 6},
                      BadCase{"gamma too big", "gamma_n = 0.6", "gamma_n = 1.0", "gamma_n", 5},
                      BadCase{"gamma negative", "gamma_n = 0.6", "gamma_n = -0.1", "gamma_n", 5},
                      BadCase{"array length", "g = [0.0, 0.0, -9.8]", "g = [0.0, -9.8]", "g", 8},
                      BadCase{"bad method", "method = \"verlet\"", "method = \"leapfrog\"", "method", 10},
                      BadCase{"missing required", "radius = 1e-3\n", "", "radius", 19}));

TEST(Scene, MissingDurationIsNamed) {
  const std::string msg = error_of(replace(kSpecExample, "duration = 0.01", ""));
  EXPECT_NE(msg.find("duration"), std::string::npos) << msg;
}

// inf and nan are valid TOML floats but no physical value: `!(x > 0)` let
// inf through (run.duration = inf reached an undefined float → integer cast).
TEST(Scene, InfAndNanAreRefusedEverywhere) {
  struct Case {
    std::string from, to, key;
    int line;
  };
  for (const Case& c : {Case{"duration = 0.01", "duration = inf", "duration", 13},
                        Case{"kn = 1000.0", "kn = +inf", "kn", 3},
                        Case{"mu = 0.1", "mu = nan", "mu", 6},
                        Case{"dt = 5e-6", "dt = inf", "dt", 11},
                        Case{"interval = 1e-5", "interval = inf", "interval", 15},
                        Case{"g = [0.0, 0.0, -9.8]", "g = [0.0, 0.0, -inf]", "g", 8},
                        Case{"velocity = [0.0, 0.0, -0.5]", "velocity = [nan, 0.0, -0.5]", "velocity", 21},
                        Case{"radius = 1e-3", "radius = inf", "radius", 23}}) {
    SCOPED_TRACE(c.to);
    const std::string msg = error_of(replace(kSpecExample, c.from, c.to));
    ASSERT_FALSE(msg.empty()) << "accepted";
    EXPECT_NE(msg.find("bad.toml:" + std::to_string(c.line) + ":"), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.key + ": must be a finite number"), std::string::npos) << msg;
  }
  // through --set too
  const std::string msg = error_of(kSpecExample, {"run.duration=inf"});
  EXPECT_NE(msg.find("duration: must be a finite number"), std::string::npos) << msg;
  EXPECT_NE(msg.find("(value from --set)"), std::string::npos) << msg;
  // bed scenes: [bed], [projectile], [impact]
  const std::string bed = "[bed]\ncount = 10\nradius = 1e-3\n[projectile]\nspeed = 1.0\n[impact]\nsteps = 10\n";
  for (const char* set : {"bed.radius=inf", "bed.density=nan", "bed.size=[0.1,inf,0.1]", "bed.skin=inf",
                          "projectile.speed=inf", "projectile.diameter=nan", "impact.splash_time=inf",
                          "projectile.lateral_position=[0.0,nan]"}) {
    SCOPED_TRACE(set);
    EXPECT_NE(error_of(bed, {set}).find("must be a finite number"), std::string::npos) << error_of(bed, {set});
  }
}

// --set on a section the scene format does not have: named as such, never
// reported as line 0 of the file.
// A bed has its own walls (floor, and the lid while growing); a [[wall]] in a
// bed scene would be ignored, so it is refused, naming the file and its line.
TEST(Scene, WallEntriesInABedSceneAreRefusedWithTheirLine) {
  const std::string text = "[bed]\ncount = 10\nradius = 1e-3\n[[wall]]\npoint = [0.0, 0.0, 0.0]\n"
                           "normal = [0.0, 0.0, 1.0]\n";
  const std::string msg = error_of(text);
  EXPECT_NE(msg.find("bad.toml:4:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[[wall]]"), std::string::npos) << msg;
}

// Durations are counted in steps of Δt: 1e300 s at Δt = 5 µs is 2·10³⁰⁵
// steps, past any count (the sample period's modulus, the splash step's
// llround would overflow), so each is refused naming its key and line.
TEST(Scene, DurationsOfMoreStepsThanARunCanCountAreRefused) {
  const std::string bed = "[bed]\ncount = 10\nradius = 1e-3\n[output]\ninterval = 1e300\n";
  std::string msg = error_of(bed);
  EXPECT_NE(msg.find("bad.toml:5:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("interval"), std::string::npos) << msg;
  msg = error_of("[bed]\ncount = 10\nradius = 1e-3\n[projectile]\nspeed = 1.0\n[impact]\nsplash_time = 1e300\n");
  EXPECT_NE(msg.find("splash_time"), std::string::npos) << msg;
  EXPECT_NE(error_of(kSpecExample, {"run.duration=1e300"}).find("duration"), std::string::npos);
  EXPECT_EQ(error_of(bed, {"output.interval=1.0"}), "");  // 2·10⁵ steps: fine
}

TEST(Scene, SetOnAnUnknownSectionIsNamed) {
  const std::string msg = error_of(kSpecExample, {"contcat.kn=5"});
  EXPECT_NE(msg.find("--set contcat.kn=5: unknown section [contcat]"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("bad.toml:0:"), std::string::npos) << msg;
  // an unknown key in a known section cites --set, not a line
  const std::string key = error_of(kSpecExample, {"contact.kappa=5"});
  EXPECT_NE(key.find("bad.toml (value from --set): [contact] kappa: unknown key"), std::string::npos) << key;
}

// `--set section={…}` replaces the whole section: the file's paper-law keys
// (ks, gamma_n) go with it, so another law's keys are accepted; a value
// that is not a table, an unknown section, an array of tables and a key the
// new law does not have are refused.
TEST(Scene, SetReplacesAWholeSectionWithAnInlineTable) {
  const Scene s = load_scene_from_string(
      kSpecExample, "spec.toml",
      {"contact={model=\"hertz_mindlin\", youngs_modulus=8.8931e6, poisson_ratio=0.3, restitution=0.4, mu=0.2}"});
  EXPECT_EQ(s.law.model, ContactModel::hertz_mindlin);
  EXPECT_EQ(s.law.hertz_mindlin.youngs_modulus, 8.8931e6);
  EXPECT_EQ(s.law.hertz_mindlin.poisson_ratio, 0.3);
  EXPECT_EQ(s.law.hertz_mindlin.restitution, 0.4);
  EXPECT_EQ(s.law.hertz_mindlin.mu, 0.2);
  // without the replacement, the file's ks and gamma_n are another law's keys
  EXPECT_NE(error_of(kSpecExample, {"contact.model=hertz_mindlin"}).find("gamma_n"), std::string::npos);
  EXPECT_NE(error_of(kSpecExample, {"contact=5"}).find("to replace the whole section"), std::string::npos);
  EXPECT_NE(error_of(kSpecExample, {"contcat={kn=5}"}).find("unknown section [contcat]"), std::string::npos);
  EXPECT_NE(error_of(kSpecExample, {"wall={point=[0,0,0]}"}).find("list of tables"), std::string::npos);
  EXPECT_NE(error_of(kSpecExample, {"contact={model=\"hertz_mindlin\", kn=5}"}).find("kn"), std::string::npos);
  // a later key override applies inside the replaced section
  const Scene t = load_scene_from_string(kSpecExample, "spec.toml",
                                         {"contact={model=\"walton_braun\"}", "contact.k_unload=9000"});
  EXPECT_EQ(t.law.model, ContactModel::walton_braun);
  EXPECT_EQ(t.law.walton_braun.k_unload, 9000.0);
}

// A --set value that is not valid TOML is an error; only bare words
// (method names) are taken as strings.
TEST(Scene, SetValueThatIsNotTomlIsAnError) {
  for (const char* set : {"contact.kn=1e3.5", "gravity.g=[0,0,-9.8", "contact.kn=5 N/m", "integrator.dt=5us2",
                          "contact.kn=", "integrator.method=arkode!"}) {
    SCOPED_TRACE(set);
    const std::string msg = error_of(kSpecExample, {set});
    EXPECT_NE(msg.find("value is not valid TOML"), std::string::npos) << msg;
  }
  // the bare word still works, and a quoted string too
  EXPECT_EQ(error_of(kSpecExample, {"integrator.method=arkode"}), "");
  EXPECT_EQ(error_of(kSpecExample, {"integrator.method=\"arkode\""}), "");
}

// Non-ASCII characters: fine in comments and strings, an error naming the
// line elsewhere (checked before toml++ 3.3's parser, which reaches
// __builtin_unreachable on some of them: tests/fuzz/regressions/scene/).
TEST(Scene, NonAsciiOutsideStringsAndCommentsIsAClearError) {
  EXPECT_EQ(error_of(replace(kSpecExample, "dt = 5e-6", "dt = 5e-6  # 5 µs, Δt")), "");
  EXPECT_EQ(error_of(replace(kSpecExample, "method = \"verlet\"", "method = \"vérlet\"")).find("vérlet") ==
                std::string::npos,
            false);  // a string: read, then refused by the method check, which quotes it
  const std::string msg = error_of(replace(kSpecExample, "dt = 5e-6", "dt = 5e-6µ"));
  EXPECT_NE(msg.find("bad.toml:11:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("malformed TOML"), std::string::npos) << msg;
  const std::string key = error_of(replace(kSpecExample, "mu = 0.1", "µ = 0.1"));
  EXPECT_NE(key.find("bad.toml:6:"), std::string::npos) << key;
}

// The resolved scene (provenance, scene hash) is TOML that reads back to the
// same scene, floats exactly.
TEST(Scene, ResolvedSceneReadsBackToTheSameScene) {
  const Scene s = load_scene_from_string(kSpecExample, "spec.toml", {"contact.kn=1234.5678901234567"});
  const Scene t = load_scene_from_string(s.resolved_toml, "again.toml");
  EXPECT_EQ(t.resolved_toml, s.resolved_toml);
  EXPECT_EQ(t.contact.kn, 1234.5678901234567);
  EXPECT_EQ(t.particles[0].position.z(), 0.0011);
  EXPECT_EQ(t.integrator.dt, 5e-6);
  EXPECT_NE(s.resolved_toml.find("dt = 5e-06"), std::string::npos) << s.resolved_toml;
}
