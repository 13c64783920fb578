// The synchronized tangential update (physics/tangential_update.hpp,
// docs/verlet.md "The tangential update"), checked against hand-evaluated
// geometry and the roll-off closed form:
//  - a grain that rolls without slip on a fixed sphere at the half step has
//    v_s = 0 and ξ̇_n = 0 under the synchronized update, while the half-step
//    update sees ξ̇_n = −V sin α, α = V Δt/(2(R + r)) the angle the contact
//    turns in half a step;
//  - the spring ends in the full step's tangent plane with the increment's length;
//  - at a phase's first evaluation (Δt_spring = 0) both give the same bits;
//  - the roll-off at 0.9 Δt_crit: half-step Verlet leaves the sphere far too
//    early, the synchronized update at the closed form's angle, and so does
//    the half-step update without the hysteretic law's branches (γ_n = 0).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "fewbody/integrate.hpp"
#include "physics/closed_forms.hpp"
#include "physics/contact_kinematics.hpp"
#include "physics/stability.hpp"
#include "physics/tangential_law.hpp"
#include "scene/scene.hpp"
#include "scene/scene_error.hpp"
#include "validation/contact_cases.hpp"

using namespace impactdem;

namespace {

// Grain i (r) rolling at speed V on a fixed sphere j (R) at the origin; at
// the half step its centre is at distance R + r − δ, angle θ from the top.
struct Rolling {
  double r = 1e-3, R = 7.5e-3, delta = 1e-6, theta = 0.6, V = 0.5, dt = 5e-6;
  Vec3 n_h() const { return Vec3(std::sin(theta), 0.0, std::cos(theta)); }
  Vec3 v() const { return V * Vec3(std::cos(theta), 0.0, -std::sin(theta)); }  // ⟂ n̂_h
  // rolling without slip: r ω × n̂_h = v, ω = (n̂_h × v)/r
  Vec3 w() const { return n_h().cross(v()) / r; }
  // x_ij at the full step: the midpoint's plus Δt/2 v
  Vec3 dx() const { return (R + r - delta) * n_h() + 0.5 * dt * v(); }
  ContactKinematics kin(TangentialUpdate u, double dt_spring) const {
    return stepped_sphere_sphere_kinematics(dx(), r, R, v(), Vec3::Zero(), w(), Vec3::Zero(), u, dt_spring);
  }
};

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }

}  // namespace

TEST(TangentialUpdate, RollingAtTheHalfStepHasNoSlipAndNoNormalRateWhenSynchronized) {
  const Rolling g;
  const ContactKinematics s = g.kin(TangentialUpdate::synchronized, g.dt);
  EXPECT_LT(s.v_slip.norm(), 1e-13 * g.V);
  EXPECT_LT(std::abs(s.overlap_rate), 1e-13 * g.V);
  EXPECT_LT((s.slip_normal - g.n_h()).norm(), 1e-14);
  // n̂, ξ_n and the levers stay the full step's
  const ContactKinematics h = g.kin(TangentialUpdate::half_step, g.dt);
  EXPECT_TRUE(same_bits(s.normal, h.normal));
  EXPECT_EQ(s.overlap, h.overlap);
  // half step: the full-step normal is turned by α ahead of the motion, so
  // the rolling grain seems to separate at V sin α
  const double d = g.dx().norm();
  const double alpha = std::atan2(0.5 * g.dt * g.V, g.R + g.r - g.delta);
  EXPECT_NEAR(d, (g.R + g.r - g.delta) / std::cos(alpha), 1e-18);
  EXPECT_NEAR(h.overlap_rate, -g.V * std::sin(alpha), 1e-12 * g.V);
  EXPECT_GT(h.v_slip.norm(), 1e-3 * g.V * alpha * alpha);
}

TEST(TangentialUpdate, TheSpringEndsInTheFullStepPlaneWithTheIncrementsLength) {
  const Rolling g;
  // a sliding grain (ω = 0): v_s = v, in the plane ⟂ n̂_h
  const ContactKinematics k = stepped_sphere_sphere_kinematics(g.dx(), g.r, g.R, g.v(), Vec3::Zero(), Vec3::Zero(),
                                                               Vec3::Zero(), TangentialUpdate::synchronized, g.dt);
  EXPECT_NEAR((k.v_slip - g.v()).norm(), 0.0, 1e-14 * g.V);
  V3<double> spring = zero3<double>();
  advance_spring(spring, to_lanes(k), g.dt);
  const Vec3 s = to_vec3(spring);
  EXPECT_NEAR(s.norm(), g.V * g.dt, 1e-15 * g.V * g.dt);
  EXPECT_NEAR(s.dot(k.normal), 0.0, 1e-15 * g.V * g.dt);
  EXPECT_GT(std::abs(s.dot(k.slip_normal)), 0.1 * g.V * g.dt * std::sin(0.5 * g.dt * g.V / (g.R + g.r)));
}

TEST(TangentialUpdate, AtAPhasesFirstEvaluationBothUpdatesGiveTheSameBits) {
  const Rolling g;
  const ContactKinematics s = g.kin(TangentialUpdate::synchronized, 0.0);
  const ContactKinematics h = g.kin(TangentialUpdate::half_step, 0.0);
  EXPECT_TRUE(same_bits(s.slip_normal, h.normal));
  EXPECT_TRUE(same_bits(s.v_slip, h.v_slip));
  EXPECT_EQ(s.overlap_rate, h.overlap_rate);
}

// The roll-off case of `impactdem contact` (R/r = 7.5, θ₀ = 0.3, μ = 10) at
// 0.9 Δt_crit: the closed form θ_s = arccos(2 cos θ₀/3.4) (the grain slips
// just before N → 0, which puts ARKODE 1.6e-3 rad below it).
TEST(TangentialUpdate, RollOffNearTheStabilityLimitIsRightOnlyWhenSynchronized) {
  ContactCase roll = contact_case("roll_off_ratio7p5");
  const double dt_crit = stability_limit(roll.system.contact, roll.system.lightest_effective_mass()).dt_critical;
  const double theta_s = closed_form::roll_off_separation_angle(0.3);
  IntegrateOptions o;
  o.duration = roll.duration;
  auto angle = [&](TangentialUpdate u) {
    IntegratorSettings s;
    s.dt = 0.9 * dt_crit;
    s.tangential_update = u;
    return roll.observables[0].measure(integrate(roll.system, roll.initial, s, o));
  };
  EXPECT_LT(angle(TangentialUpdate::half_step), theta_s - 0.1);
  EXPECT_NEAR(angle(TangentialUpdate::synchronized), theta_s, 5e-3);
  // the cause: the half step's spurious separating rate −V sin α holds the
  // hysteretic law on its soft unloading branch; without the branches
  // (γ_n = 0) the half-step update leaves at the right angle too
  roll.system.contact.gamma_n = 0.0;
  EXPECT_NEAR(angle(TangentialUpdate::half_step), theta_s, 5e-3);
}

// The groove of two fixed spheres at R/r = 3 (`impactdem contact`'s
// groove_ratio3: μ = 10, elastic normal contacts) at the paper's 5 µs,
// against ARKODE (rtol 1e-11: within 1e-4 rad of rtol 1e-6 … 1e-10). ARKODE
// lets the grain leave the groove before 70 % of the run. The half-step
// update holds it to the end and gains energy (a scene whose only loss is
// friction); the synchronized one lets it go within 0.1 % of ARKODE's time
// and 0.01 rad of its angle, and gains none.
TEST(TangentialUpdate, GrooveHeldAndFedEnergyOnlyByTheHalfStepUpdate) {
  const ContactCase groove = contact_case("groove_ratio3");
  IntegrateOptions o;
  o.duration = groove.duration;
  auto run = [&](IntegratorSettings s) { return integrate(groove.system, groove.initial, s, o); };
  IntegratorSettings ark;
  ark.method = IntegratorMethod::arkode;
  ark.rtol = ark.atol = 1e-11;
  const FewBodyResult ref = run(ark);
  const double t_ref = groove.observables[0].measure(ref), theta_ref = groove.observables[1].measure(ref);
  EXPECT_LT(t_ref, 0.7 * groove.duration);

  IntegratorSettings verlet;
  verlet.dt = 5e-6;
  const FewBodyResult half = run(verlet);
  EXPECT_EQ(groove.observables[0].measure(half), half.final_time) << "the half-step update let the grain go";
  EXPECT_GT(half.energy_final, 1.01 * half.energy_initial);

  verlet.tangential_update = TangentialUpdate::synchronized;
  const FewBodyResult sync = run(verlet);
  EXPECT_NEAR(groove.observables[0].measure(sync), t_ref, 1e-3 * t_ref);
  EXPECT_NEAR(groove.observables[1].measure(sync), theta_ref, 0.01);
  EXPECT_LE(sync.energy_final, sync.energy_initial);
}

TEST(TangentialUpdate, SceneKeyIsReadAndRefusedOutsideVerlet) {
  const std::string base = "[integrator]\n";
  const std::string rest =
      "\n[run]\nduration = 1e-4\n[[particle]]\nposition = [0.0, 0.0, 1.0]\nradius = 1e-3\ndensity = 200.0\n";
  EXPECT_EQ(load_scene_from_string(base + rest, "a.toml").integrator.tangential_update, TangentialUpdate::half_step);
  EXPECT_EQ(load_scene_from_string(base + "tangential_update = \"synchronized\"" + rest, "a.toml")
                .integrator.tangential_update,
            TangentialUpdate::synchronized);
  EXPECT_THROW(load_scene_from_string(base + "tangential_update = \"full_step\"" + rest, "a.toml"), SceneError);
  try {
    load_scene_from_string(base + "method = \"rk4\"\ntangential_update = \"synchronized\"" + rest, "a.toml");
    FAIL() << "synchronized with rk4 was accepted";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("tangential_update"), std::string::npos) << e.what();
  }
}
