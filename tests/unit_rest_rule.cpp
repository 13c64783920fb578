// The rest rule (docs/impact.md, "Choices the paper leaves open", Rest) on synthetic histories with known
// answers: a projectile that truly stops, one that rides a creeping bed, one
// that keeps moving, and the measured paper-scale impact replayed with the
// creep that followed it; the shell velocity on a hand-made bed; the scene
// keys of the rule.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "runs/rest_rule.hpp"
#include "scene/scene_error.hpp"

using namespace impactdem;

namespace {

constexpr double kSample = 2.5e-4;  // s between samples (the quick scene's output interval)

// Samples of z(t), v(t) every kSample up to t_end; `bed` gives the velocity
// (downward positive) of the grains around the projectile.
template <class Z, class V, class B>
std::vector<RestSample> history(double t_end, Z z, V v, B bed) {
  std::vector<RestSample> h;
  for (int k = 0; k * kSample <= t_end + 1e-12; ++k) {
    const double t = k * kSample;
    h.push_back({t, z(t), std::abs(v(t)), std::abs(v(t) - bed(t))});
  }
  return h;
}

const double kRp = 3e-3;  // projectile radius [m]

}  // namespace

// Uniform deceleration a from u₀, then at rest: v = u₀ − a t, z = u₀ t − a t²/2
// until t_s = u₀/a; the grains around are at rest.
TEST(RestRule, ProjectileThatTrulyStopsEndsByTheSpeedRuleWhereItStopped) {
  const double u0 = 0.5, a = 5.0, ts = u0 / a;  // stops at 0.1 s, z = u0²/(2a) = 2.5 cm
  auto v = [&](double t) { return t < ts ? u0 - a * t : 0.0; };
  auto z = [&](double t) { return t < ts ? u0 * t - 0.5 * a * t * t : 0.5 * u0 * u0 / a; };
  const RestSettings rule;  // defaults: 10 mm/s, 2 mm/s relative, 10 ms
  const auto r = find_rest(rule, kRp, history(0.3, z, v, [](double) { return 0.0; }));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->rule, "relative_speed");
  // First sample with |v| < 2 mm/s: u0 − a t < 2e-3 ⇔ t > 0.0996 s → sample 399, t = 0.09975 s.
  EXPECT_NEAR(r->time, 399 * kSample, 1e-12);
  EXPECT_NEAR(r->depth, u0 * 0.09975 - 0.5 * a * 0.09975 * 0.09975, 1e-12);
  EXPECT_NEAR(r->depth, 0.025, 1e-5);  // within 10 µm of where it stops
}

// A bed that still creeps at c = 3 mm/s carries the projectile (its speed
// tends to c): the relative-speed rule ends the run; the depth rule does not
// (c · 20 ms = 60 µm > 1e-3 × 3.1 cm), and neither would an absolute rule
// (|v| < 1.8 mm/s). Were the grains around it at rest, it would not be at rest.
TEST(RestRule, ProjectileRidingACreepingBedEndsByItself) {
  const double c = 3e-3, u0 = 1.0, a = 16.0, t1 = (u0 - c) / a;  // decelerates to c at t1 = 0.0623 s
  auto v = [&](double t) { return t < t1 ? u0 - a * t : c; };
  auto z = [&](double t) {
    return t < t1 ? u0 * t - 0.5 * a * t * t : u0 * t1 - 0.5 * a * t1 * t1 + c * (t - t1);
  };
  auto creeping = [&](double) { return c; };
  const RestSettings rule;
  const auto r = find_rest(rule, kRp, history(0.5, z, v, creeping));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->rule, "relative_speed");
  // |v − c| < 2 mm/s from t > (u0 − c − 2e-3)/a = 0.0621875 s → sample 249; |v| < 10 mm/s
  // already from t > (u0 − 1e-2)/a = 0.061875 s (sample 248): the relative condition binds.
  EXPECT_NEAR(r->time, 249 * kSample, 1e-12);
  // The same projectile in a bed at rest: relative speed 3 mm/s, and the depth creeps 60 µm per 20 ms.
  EXPECT_FALSE(find_rest(rule, kRp, history(0.5, z, v, [](double) { return 0.0; })));
}

TEST(RestRule, MovingProjectileIsNeverAtRest) {
  // 5 cm/s through grains at rest: neither rule (1 mm per 20 ms ≫ 1e-3 z).
  auto v = [](double) { return 0.05; };
  auto z = [](double t) { return 0.02 + 0.05 * t; };
  EXPECT_FALSE(find_rest(RestSettings{}, kRp, history(0.5, z, v, [](double) { return 0.0; })));
}

TEST(RestRule, DepthRuleFiresOnAStoppedDepthWithNoisySpeed) {
  // The speed reads 2 cm/s (a rattling projectile) but the depth stands at 4 cm:
  // the depth rule fires once its 20 ms window is full, at the window's start (t = 0).
  const auto r = find_rest(RestSettings{}, kRp,
                           history(0.1, [](double) { return 0.04; }, [](double) { return 0.02; },
                                   [](double) { return 0.0; }));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->rule, "depth_change");
  EXPECT_NEAR(r->time, 0.0, 1e-12);
  EXPECT_NEAR(r->depth, 0.04, 1e-15);
  RestSettings off;
  off.depth_fraction = 0.0;  // rule (b) off
  EXPECT_FALSE(find_rest(off, kRp,
                         history(0.1, [](double) { return 0.04; }, [](double) { return 0.02; },
                                 [](double) { return 0.0; })));
}

// The measured paper-scale impact (data/paper-impact/impact-series.csv, the
// 207,000-grain bed, 11.3 g at 1.73 m/s) up to 0.2 s, then the creep the run
// showed after it (0.1 mm in 36 ms, docs/validation.md: ≈ 3 mm/s). The bed's
// velocity around the projectile was not recorded, so the relative speed is
// taken as the projectile's own (the rule's least favourable case). The
// impact must end by the rule well before the phase's 0.75 s, at D ≈ 20.0 cm.
TEST(RestRule, PaperScaleImpactOnItsCreepingBedEndsByTheRule) {
  std::ifstream in(std::string(IMPACTDEM_SOURCE_DIR) + "/data/paper-impact/impact-series.csv");
  ASSERT_TRUE(in);
  std::string line;
  std::getline(in, line);
  std::vector<RestSample> h;
  while (std::getline(in, line)) {
    std::vector<double> c;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) c.push_back(std::stod(cell));
    // t, x, y, z, depth, center_depth, vx, vy, vz, speed, …
    h.push_back({c[0], c[4], c[9], c[9]});
  }
  ASSERT_GT(h.size(), 300u);
  const double paper_rp = 0.0075;
  EXPECT_FALSE(find_rest(RestSettings{}, paper_rp, h)) << "the series up to 0.2 s still decelerates";
  const double creep = 1e-4 / 0.036;  // m/s
  const RestSample last = h.back();
  for (int k = 1; k <= 1100; ++k) {  // 0.2 s → 0.75 s (the phase's end) in 0.5 ms steps
    const double t = last.t + k * 5e-4;
    h.push_back({t, last.depth + creep * (t - last.t), creep, creep});
  }
  const auto r = find_rest(RestSettings{}, paper_rp, h);
  ASSERT_TRUE(r) << "the creeping paper impact would run to the end of its phase";
  EXPECT_EQ(r->rule, "depth_change");
  EXPECT_LT(r->time, 0.25);
  EXPECT_NEAR(r->depth, 0.2000, 5e-4);
}

TEST(RestRule, ShellVelocityIsTheMassWeightedMeanOfTheGrainsAround) {
  bed::BedState s;
  s.resize(4);
  bed::PeriodicBox box;
  box.lx = box.ly = 0.02;
  const Vec3 centre(0.001, 0.01, 0.05);
  // inside (distance 4 mm), mass 1, v = (1, 0, 0)
  s.x[0] = Vec3(0.005, 0.01, 0.05), s.mass[0] = 1.0, s.v[0] = Vec3(1, 0, 0);
  // inside across the periodic x boundary (x = 0.0185 ≡ −1.5 mm: distance 2.5 mm), mass 3, v = (0, 0, −1)
  s.x[1] = Vec3(0.0185, 0.01, 0.05), s.mass[1] = 3.0, s.v[1] = Vec3(0, 0, -1);
  // outside (distance 7 mm) and far above: ignored
  s.x[2] = Vec3(0.001, 0.01, 0.057), s.mass[2] = 5.0, s.v[2] = Vec3(9, 9, 9);
  s.x[3] = Vec3(0.001, 0.01, 0.09), s.mass[3] = 5.0, s.v[3] = Vec3(9, 9, 9);
  const auto v = shell_velocity(s, box, centre, 6e-3);  // reach (1 + 1)·3 mm
  ASSERT_TRUE(v);
  // (1·(1,0,0) + 3·(0,0,−1)) / 4
  EXPECT_NEAR(v->x(), 0.25, 1e-15);
  EXPECT_NEAR(v->y(), 0.0, 1e-15);
  EXPECT_NEAR(v->z(), -0.75, 1e-15);
  EXPECT_FALSE(shell_velocity(s, box, Vec3(0.01, 0.01, 0.2), 6e-3));
}

TEST(RestRule, SceneKeysHaveDefaultsAndAreValidated) {
  const std::string base = "[bed]\ncount = 10\n[impact]\nsteps = 10\n";
  const Scene d = load_scene_from_string(base, "s.toml");
  EXPECT_DOUBLE_EQ(d.impact.rest.speed, 1e-2);
  EXPECT_DOUBLE_EQ(d.impact.rest.relative_speed, 2e-3);
  EXPECT_DOUBLE_EQ(d.impact.rest.window, 0.01);
  EXPECT_DOUBLE_EQ(d.impact.rest.shell, 1.0);
  EXPECT_DOUBLE_EQ(d.impact.rest.depth_fraction, 1e-3);
  EXPECT_DOUBLE_EQ(d.impact.rest.depth_window, 0.02);
  const Scene s = load_scene_from_string(base + "rest_speed = 0.02\nrest_depth_fraction = 0.0\n", "s.toml");
  EXPECT_DOUBLE_EQ(s.impact.rest.speed, 0.02);
  EXPECT_DOUBLE_EQ(s.impact.rest.depth_fraction, 0.0);
  for (const char* bad : {"rest_speed = -1.0", "rest_relative_speed = 0.0", "rest_window = -0.01",
                          "rest_shell = 0.0", "rest_depth_fraction = -1e-3", "rest_depth_window = 0.0",
                          "rest_speeed = 0.01"}) {
    try {
      load_scene_from_string(base + bad + "\n", "s.toml");
      FAIL() << bad << " was accepted";
    } catch (const SceneError& e) {
      const std::string m = e.what();
      const std::string key(bad, std::string(bad).find(' '));
      EXPECT_NE(m.find("s.toml:5"), std::string::npos) << m;
      EXPECT_NE(m.find(key), std::string::npos) << m;
    }
  }
}
