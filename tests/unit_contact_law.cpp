// The contact evaluators against the equations of docs/model.md, evaluated by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "physics/closed_forms.hpp"
#include "physics/contact_force.hpp"
#include "physics/sphere.hpp"
#include "physics/stability.hpp"

using namespace impactdem;

TEST(NormalLaw, LoadingIsStifferUnloadingSofter) {
  const ContactParams p;  // Table 1: k_n = 1000, γ_n = 0.6
  const double xi = 1e-5;
  // F_n = k_n ξ (1 + γ sgn ξ̇): exact products, compared to 1 ulp-level rounding.
  EXPECT_DOUBLE_EQ(normal_force(p, xi, +0.3), 1000.0 * xi * 1.6);
  EXPECT_DOUBLE_EQ(normal_force(p, xi, -0.3), 1000.0 * xi * 0.4);
  EXPECT_DOUBLE_EQ(normal_force(p, xi, 0.0), 1000.0 * xi);  // sgn(0) = 0
}

TEST(NormalLaw, DampingOpposesTheNormalMotion) {
  // Power of the damping part on the relative motion, −F_d ξ̇ ≤ 0 on both branches.
  const ContactParams p;
  for (double rate : {-1.0, -1e-9, 1e-9, 1.0}) {
    const double xi = 2e-5;
    const double damping = normal_force(p, xi, rate) - p.kn * xi;
    // F_d ξ̇ ≥ 0: the damping force resists approach (ξ̇ > 0, F_d > 0) and separation (ξ̇ < 0, F_d < 0)
    EXPECT_GT(damping * rate, 0.0) << rate;
  }
}

TEST(ClosedForms, PaperValues) {
  const ContactParams p;
  // e = sqrt(0.4/1.6) = 0.5 exactly (docs/model.md "Normal force")
  EXPECT_NEAR(closed_form::restitution(p), 0.5, 1e-15);
  // Derived numbers (docs/model.md "Stability"): grain mass 8.38e-7 kg, m* = 4.19e-7 kg, loading
  // half-period (π/2) sqrt(m*/(1.6 k)) ≈ 25 µs (given to 2 digits).
  const double m = sphere_mass(1e-3, 200.0);
  EXPECT_NEAR(m, 8.38e-7, 0.005e-7);
  const double m_eff = closed_form::effective_mass(m, m);
  EXPECT_NEAR(0.5 * M_PI / closed_form::loading_frequency(p, m_eff), 25e-6, 0.5e-6);
  const auto band = closed_form::rest_band(p, 1.0);
  EXPECT_DOUBLE_EQ(band.lo, 1.0 / 1600.0);
  EXPECT_DOUBLE_EQ(band.hi, 1.0 / 400.0);
}

TEST(Stability, CriticalStepFromTheStiffestMode) {
  const ContactParams p;
  const double m_eff = 4.19e-7;
  const StabilityLimit s = stability_limit(p, m_eff);
  // ω² = max(1.6 k_n, 3.5 k_s)/m* = 3.5e3/m* (docs/model.md "Stability": tangential is stiffer)
  EXPECT_DOUBLE_EQ(s.omega_max, std::sqrt(3.5e3 / m_eff));
  EXPECT_DOUBLE_EQ(s.dt_critical, 2.0 / std::sqrt(3.5e3 / m_eff));
  EXPECT_EQ(s.mode, "tangential spring");
  EXPECT_GT(s.dt_critical, 5e-6);  // the paper's step is stable
  ContactParams frictionless = p;
  frictionless.mu = 0.0;
  EXPECT_EQ(stability_limit(frictionless, m_eff).mode, "normal loading");
}

TEST(TangentialLaw, RotationKeepsLengthAndTangency) {
  Vec3 spring(1e-6, 2e-6, 3e-7);
  const Vec3 n = Vec3(0.2, -0.1, 1.0).normalized();
  const double len = spring.norm();
  rotate_spring_into_plane(spring, n);
  EXPECT_NEAR(spring.norm(), len, 1e-15 * len * 10);
  EXPECT_NEAR(spring.dot(n), 0.0, 1e-15 * len * 10);
}

TEST(TangentialLaw, StickAccumulatesThenCoulombCapCuts) {
  const ContactParams p;  // k_s = 1000, μ = 0.1
  const Vec3 n = Vec3::UnitZ();
  Vec3 spring = Vec3::Zero();
  const Vec3 vs(0.01, 0.0, 0.0);
  const double dt = 1e-6, fn = 1e-2;
  // Stick: ξ_s = v_s Δt, F_s = −k_s ξ_s (cap μ F_n = 1e-3 N > k_s·1e-8 m = 1e-5 N)
  TangentialResult r = tangential_force_step(p, spring, n, vs, dt, fn);
  EXPECT_FALSE(r.slipping);
  EXPECT_DOUBLE_EQ(spring.x(), 1e-8);
  EXPECT_DOUBLE_EQ(r.force.x(), -1e-5);
  // Slip: a long step makes the trial force exceed μ F_n; the spring is cut to μF_n/k_s.
  r = tangential_force_step(p, spring, n, vs, 1e-3, fn);
  EXPECT_TRUE(r.slipping);
  EXPECT_NEAR(r.force.norm(), p.mu * fn, 1e-18);
  EXPECT_NEAR(spring.norm(), p.mu * fn / p.ks, 1e-21);
  EXPECT_LT(r.force.x(), 0.0);  // opposes the slip
}

TEST(Kinematics, RollingSphereHasNoSlip) {
  // A sphere rolling on a floor: v = ωR x̂ with ω along +y gives v_c = v + ω × (−R ẑ) = 0.
  const double R = 1e-3, w = 50.0;
  const ContactKinematics k = sphere_wall_kinematics(Vec3(0, 0, R * 0.99), R, Vec3(w * R, 0, 0),
                                                     Vec3(0, w, 0), Vec3::Zero(), Vec3::UnitZ());
  EXPECT_NEAR(k.v_slip.norm(), 0.0, 1e-15);
  EXPECT_NEAR(k.overlap, 0.01 * R, 1e-18);
}

TEST(ContactForce, NewtonThirdLawAndLeverArms) {
  const ContactParams p;
  const ContactKinematics k = sphere_sphere_kinematics(Vec3(1.9e-3, 0.1e-3, 0.0), 1e-3, 1e-3,
                                                       Vec3(-0.1, 0.02, 0.0), Vec3::Zero(),
                                                       Vec3(0, 0, 30.0), Vec3(5.0, 0, 0));
  Vec3 spring = Vec3::Zero();
  const ContactForce c = evaluate_contact(p, k, spring, 1e-6);
  // τ_i = r_c,i × F_s with r_c,i = −R_i n̂; the normal part has no moment.
  const Vec3 fs = c.force_i - c.normal * k.normal;
  EXPECT_NEAR((c.torque_i - (-1e-3 * k.normal).cross(fs)).norm(), 0.0, 1e-20);
  EXPECT_NEAR((c.torque_j - (1e-3 * k.normal).cross(-fs)).norm(), 0.0, 1e-20);
  // Equal radii: the two torques are equal (both lever arms point to the contact).
  EXPECT_NEAR((c.torque_i - c.torque_j).norm(), 0.0, 1e-20);
}
