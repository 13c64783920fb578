// The impact's rest rule (runs/impact_rest.hpp, docs/impact.md "Rest"), fed
// synthetic samples whose answer follows from the rule by hand.
#include <gtest/gtest.h>

#include "runs/impact_rest.hpp"

using namespace impactdem;

namespace {
// m = 1 kg, R = 0, u₀ = 1 m/s, g = 0: reference energy 1e-6 · ½ J; Δt = 1 ms,
// so the 20 ms window is 20 steps.
constexpr double kDt = 1e-3;
RestDetector detector() { return RestDetector(1.0, 0.0, 1.0, 0.0, kDt); }
}  // namespace

TEST(ImpactRest, RestStartsAtTheFirstQuietSampleOnceTheWindowIsFull) {
  RestDetector r = detector();
  for (int k = 0; k < 10; ++k) r.observe(k, Vec3(0, 0, -1.0));  // moving
  for (int k = 10; k < 30; ++k) {
    r.observe(k, Vec3::Zero());
    EXPECT_FALSE(r.at_rest()) << k;  // window not yet 20 steps long
  }
  r.observe(30, Vec3::Zero());
  ASSERT_TRUE(r.at_rest());
  EXPECT_EQ(r.rest_step(), 10);
}

TEST(ImpactRest, AMovingSampleRestartsTheWindow) {
  RestDetector r = detector();
  for (int k = 0; k < 15; ++k) r.observe(k, Vec3::Zero());
  r.observe(15, Vec3(0, 0, 0.01));  // 10 mm/s > 5 mm/s
  for (int k = 16; k <= 35; ++k) r.observe(k, Vec3::Zero());
  EXPECT_FALSE(r.at_rest());
  r.observe(36, Vec3::Zero());
  ASSERT_TRUE(r.at_rest());
  EXPECT_EQ(r.rest_step(), 16);
}

TEST(ImpactRest, TheEnergyBoundAppliesBelowTheSpeedBound) {
  // 1 mm/s passes the speed bound, but ½ m v² = 5e-7 J is above the energy
  // bound: with u₀ = 0.5 m/s the reference is 1e-6 · ½ · 0.25 J = 1.25e-7 J.
  RestDetector r(1.0, 0.0, 0.5, 0.0, kDt);
  for (int k = 0; k <= 40; ++k) r.observe(k, Vec3(1e-3, 0, 0));
  EXPECT_FALSE(r.at_rest());
}

TEST(ImpactRest, CriterionTextNamesTheConstants) {
  EXPECT_EQ(rest_criterion_text(), "|v_p| < 5 mm/s and ½ m v_p² < 1e-6 · ½ m (u0² + 2 g R), both for 20 ms");
}
