// The laws of the family against hand-evaluated equations: every expected
// value is computed here from the formula with numbers (docs/model.md
// "Contact laws"), never by the code under test. Tolerances: 1e-12 relative
// (a handful of roundings of O(1) numbers).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "physics/contact_kinematics.hpp"
#include "physics/contact_laws.hpp"
#include "physics/law_closed_forms.hpp"
#include "scene/scene.hpp"
#include "scene/scene_error.hpp"

using namespace impactdem;

namespace {

// ζ = −ln e/√(π² + ln² e) of e = 0.5
const double kZeta = -std::log(0.5) / std::sqrt(std::numbers::pi * std::numbers::pi + std::log(0.5) * std::log(0.5));

void expect_rel(double got, double want, double tol = 1e-12) {
  EXPECT_LE(std::abs(got - want), tol * std::abs(want)) << "got " << got << ", want " << want;
}

// Sphere on a wall z = 0, R = 1 mm, overlap 1e-5 m, approaching at 0.3 m/s,
// sliding along +x at 0.2 m/s, no spin.
Kinematics<double> wall_contact() {
  return sphere_wall_kinematics(V3<double>{0, 0, 1e-3 - 1e-5}, 1e-3, V3<double>{0.2, 0, -0.3},
                                V3<double>{0, 0, 0}, V3<double>{0, 0, 0}, V3<double>{0, 0, 1});
}

}  // namespace

TEST(ContactLaws, SpringDashpotNormalForceAndDamping) {
  SpringDashpotParams p;  // k_n = 1000, e = 0.5
  const double m = 1e-6;
  // ζ = −ln 0.5/√(π² + ln² 0.5) = 0.693147…/√(9.869604 + 0.480453) = 0.2154537…
  const double zeta = 0.69314718055994531 / std::sqrt(9.8696044010893586 + 0.48045301391820144);
  // c = 2ζ√(m k) = 2ζ √(1e-3)
  const double c = 2.0 * zeta * std::sqrt(1e-3);
  ContactHistoryT<double> h{{0, 0, 0}, 0.0};
  const ContactForceT<double> f = SpringDashpotLaw::evaluate(p, wall_contact(), {m, 1e-3}, h, 0.0);
  // F_n = 1000 · 1e-5 + c · 0.3
  expect_rel(f.normal, 1e-2 + c * 0.3);
  expect_rel(f.force_i.z, 1e-2 + c * 0.3);
}

TEST(ContactLaws, SpringDashpotClosedFormsAreTheDampedOscillator) {
  SpringDashpotParams p;
  p.restitution = 0.5;
  const double m = 1e-6;
  // e = exp(−ζ ω₀ T) with T = π/ω_d gives back 0.5
  expect_rel(closed_form::spring_dashpot::restitution(p, m), 0.5, 1e-14);
  // ω₀ = √(1000/1e-6) = 31622.78; ω_d = ω₀ √(1 − ζ²); T = π/ω_d
  const double zeta = kZeta;
  expect_rel(closed_form::spring_dashpot::contact_duration(p, m),
             3.14159265358979 / (31622.776601683792 * std::sqrt(1.0 - zeta * zeta)), 1e-10);
}

TEST(ContactLaws, SpringDashpotSlipCapsTheForceAndResetsTheSpring) {
  SpringDashpotParams p;
  p.mu = 0.1;
  p.tangential_damping = 0.5;
  const double m = 1e-6, c = 2.0 * kZeta * std::sqrt(1e-3);
  ContactHistoryT<double> h{{0, 0, 0}, 0.0};
  const double dt = 1e-4;
  const ContactForceT<double> f = SpringDashpotLaw::evaluate(p, wall_contact(), {m, 1e-3}, h, dt);
  // ξ_s = v_s Δt = 2e-5 x̂; trial F = −1000·2e-5 − 0.5c·0.2 = −0.02 − 0.1c; cap μ F_n = 0.1(0.01 + 0.3c)
  const double cap = 0.1 * (1e-2 + 0.3 * c);
  ASSERT_TRUE(f.slipping);
  expect_rel(f.force_i.x, -cap, 1e-10);
  // ξ_s = −(F_s + η_t v_s)/k_t = (cap − 0.5c·0.2)/1000
  expect_rel(h.spring.x, (cap - 0.1 * c) / 1000.0, 1e-10);
}

TEST(ContactLaws, HertzMindlinForcesAtOneOverlap) {
  HertzMindlinParams p;  // E = 1e7, ν = 0.3, e = 0.5
  const double m = 1e-6, r = 1e-3;
  // E* = 1e7/(2·0.91) = 5494505.49…; a = √(1e-3·1e-5) = 1e-4
  const double es = 1e7 / 1.82, a = 1e-4;
  // k_n = (4/3)E* a; F_ne = k_n ξ; α(0.5) = 0.340740625; η = α√(m k_n)
  const double kn = 4.0 / 3.0 * es * a;
  const double alpha = 1.2728 - 4.2783 * 0.5 + 11.087 * 0.25 - 22.348 * 0.125 + 27.467 * 0.0625 -
                       18.022 * 0.03125 + 4.8218 * 0.015625;
  EXPECT_NEAR(alpha, 0.340740625, 1e-12);
  ContactHistoryT<double> h{{0, 0, 0}, 0.0};
  const ContactForceT<double> f = HertzMindlinLaw::evaluate(p, wall_contact(), {m, r}, h, 0.0);
  expect_rel(f.normal, kn * 1e-5 + alpha * std::sqrt(m * kn) * 0.3);
  // G* = E/(4(2 − ν)(1 + ν)) = 1e7/(4·1.7·1.3); k_t = 8 G* a; one step of 1e-6 s: ξ_s = 2e-7
  const double gs = 1e7 / (4.0 * 1.7 * 1.3);
  ContactHistoryT<double> h2{{0, 0, 0}, 0.0};
  const ContactForceT<double> g = HertzMindlinLaw::evaluate(p, wall_contact(), {m, r}, h2, 1e-6);
  ASSERT_FALSE(g.slipping);
  expect_rel(g.force_i.x, -8.0 * gs * a * 2e-7, 1e-10);
  // stored (8/15) E* √R ξ^{5/2}
  expect_rel(HertzMindlinLaw::normal_energy(p, {m, r}, 1e-5, {}), 8.0 / 15.0 * es * std::sqrt(1e-3) * std::pow(1e-5, 2.5),
             1e-12);
}

TEST(ContactLaws, HertzElasticContactTimeConstant) {
  // 2 (2/5) B(2/5, 1/2) (15/16)^{2/5} = 2.8683 to five digits (Johnson 1985)
  EXPECT_NEAR(closed_form::hertz::elastic_time_constant(), 2.8683, 5e-5);
}

TEST(ContactLaws, TsujiRestitutionOfItsOwnDefinition) {
  // α = 0: the elastic ODE returns e = 1; α(0.5) gives ≈ 0.6161, not 0.5
  // (an independent RK4 of x'' = −x^{3/2} − α x^{1/4} x' at Δτ = 5e-5 gives 0.61607611)
  EXPECT_NEAR(closed_form::hertz::tsuji_restitution(0.0), 1.0, 1e-9);
  EXPECT_NEAR(closed_form::hertz::tsuji_restitution(0.340740625), 0.616076, 2e-6);
}

TEST(ContactLaws, WaltonBraunLoadsUnloadsAndLeavesAtThePlasticOverlap) {
  WaltonBraunParams p;  // k₁ = 1000, k₂ = 4000
  ContactHistoryT<double> h{{0, 0, 0}, 0.0};
  Kinematics<double> k = wall_contact();
  k.overlap = 1e-5;
  // loading at ξ = 1e-5: F = k₁ ξ = 0.01, ξ_m = 1e-5
  EXPECT_DOUBLE_EQ(WaltonBraunLaw::evaluate(p, k, {1e-6, 1e-3}, h, 0.0).normal, 1000.0 * 1e-5);
  EXPECT_EQ(h.max_overlap, 1e-5);
  // unloading at ξ = 0.9e-5: ξ₀ = 1e-5 (1 − 1/4) = 0.75e-5; F = 4000 (0.9e-5 − 0.75e-5) = 0.006
  k.overlap = 0.9e-5;
  expect_rel(WaltonBraunLaw::evaluate(p, k, {1e-6, 1e-3}, h, 0.0).normal, 4000.0 * 0.15e-5, 1e-10);
  // below ξ₀: no force
  k.overlap = 0.7e-5;
  EXPECT_EQ(WaltonBraunLaw::evaluate(p, k, {1e-6, 1e-3}, h, 0.0).normal, 0.0);
  // e = √(k₁/k₂) = 0.5; T = (π/2)(√(m/k₁) + √(m/k₂)) + ξ₀/(e v₀)
  expect_rel(closed_form::walton_braun::restitution(p), 0.5, 1e-15);
  const double m = 1e-6, v0 = 0.5, xm = v0 * std::sqrt(m / 1000.0);
  expect_rel(closed_form::walton_braun::contact_duration(p, v0, m),
             0.5 * std::numbers::pi * (std::sqrt(m / 1000.0) + std::sqrt(m / 4000.0)) + 0.75 * xm / (0.5 * v0), 1e-12);
}

TEST(ContactLaws, StabilityLimitOfADampedMode) {
  // Δt_crit = (2/ω)(√(1 + ζ²) − ζ): spring–dashpot k = 1000, m* = 1e-6, e = 0.5, μ = 0
  SpringDashpotParams p;
  p.mu = 0.0;
  const StabilityLimit s = SpringDashpotLaw::stability(p, {1e-6, 1e-3}, 0.0);
  const double zeta = kZeta, w = std::sqrt(1e9);
  expect_rel(s.dt_critical, 2.0 / w * (std::sqrt(1.0 + zeta * zeta) - zeta), 1e-12);
}

TEST(ContactLaws, SceneSelectsAModelAndRefusesForeignKeys) {
  const std::string head = "[run]\nduration = 1e-4\n[[particle]]\nposition = [0,0,0]\nradius = 1e-3\ndensity = 200.0\n";
  const Scene s = load_scene_from_string(head + "[contact]\nmodel = \"walton_braun\"\nk_load = 500.0\n", "t.toml");
  EXPECT_EQ(s.law.model, ContactModel::walton_braun);
  EXPECT_EQ(s.law.walton_braun.k_load, 500.0);
  auto error_of = [&](const std::string& contact) {
    try {
      load_scene_from_string(head + "[contact]\n" + contact, "t.toml");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  // a key of another model, naming file, line and key
  EXPECT_NE(error_of("model = \"hertz_mindlin\"\nkn = 1.0\n").find("t.toml:9:6: [contact] kn: is a key of model"),
            std::string::npos);
  // an unknown model lists the four
  EXPECT_NE(error_of("model = \"jkr\"\n").find("\"paper\", \"spring_dashpot\", \"hertz_mindlin\", \"walton_braun\""),
            std::string::npos);
  // unphysical values
  EXPECT_NE(error_of("model = \"spring_dashpot\"\nrestitution = 0.0\n").find("restitution"), std::string::npos);
  EXPECT_NE(error_of("model = \"walton_braun\"\nk_load = 5000.0\n").find("k_unload"), std::string::npos);
  EXPECT_NE(error_of("model = \"hertz_mindlin\"\npoisson_ratio = 0.6\n").find("poisson_ratio"), std::string::npos);
}

TEST(ContactLaws, BedSceneTakesEveryLaw) {
  // the bed engine runs every law (docs/bed.md "Contact laws in the bed"),
  // with that law's keys
  const Scene sd = load_scene_from_string("[contact]\nmodel = \"spring_dashpot\"\nkn = 2000.0\n[bed]\ncount = 10\n",
                                          "bed.toml");
  EXPECT_EQ(sd.law.model, ContactModel::spring_dashpot);
  EXPECT_EQ(sd.law.spring_dashpot.kn, 2000.0);
  EXPECT_TRUE(sd.bed.has_value());
  for (const char* model : {"hertz_mindlin", "walton_braun"})
    EXPECT_EQ(to_string(load_scene_from_string(std::string("[contact]\nmodel = \"") + model + "\"\n[bed]\ncount = 10\n",
                                               "bed.toml")
                            .law.model),
              std::string(model));
  // a key of another model is still refused in a bed scene
  EXPECT_THROW(load_scene_from_string("[contact]\nmodel = \"walton_braun\"\nkn = 1.0\n[bed]\ncount = 10\n", "bed.toml"),
               SceneError);
}

// The torque levers of the laws but the paper's (docs/model.md "Contact
// laws"): F_s at R − ξ/2 on either sphere of a pair, at R on a wall. Two
// spheres R_i = 1 mm, R_j = 2 mm along x at ξ = 10 µm, sticking friction
// from a spring ξ_s = 0.5 µm ŷ: F_s = −k_t ξ_s = −5e-4 N ŷ (v_s = 0, Δt = 0;
// below the cap μ k_n ξ = 1e-3 N), u = n̂ × F_s = −5e-4 N ẑ, so
//   τ_i = −(R_i − ξ/2) u = +(0.995e-3)(5e-4) ẑ,  τ_j = +(1.995e-3)(5e-4) ẑ.
TEST(ContactLaws, TorqueLeversReachTheMiddleOfThePairsOverlapAndTheWallsSurface) {
  SpringDashpotParams p;  // k_t = 1000 N/m, μ = 0.1
  const Vec3 zero = Vec3::Zero();
  const Kinematics<double> k = sphere_sphere_kinematics(to_v3(Vec3(2.99e-3, 0, 0)), 1e-3, 2e-3, to_v3(zero),
                                                        to_v3(zero), to_v3(zero), to_v3(zero));
  ContactHistoryT<double> h{to_v3(Vec3(0, 0.5e-6, 0)), 0.0};
  const PairScaleT<double> s{1e-6, 2e-3 / 3.0};
  const ContactForceT<double> f = SpringDashpotLaw::evaluate(p, k, s, h, 0.0);
  EXPECT_FALSE(f.slipping);
  EXPECT_NEAR(to_vec3(f.torque_i).z(), 0.995e-3 * 5e-4, 1e-18);
  EXPECT_NEAR(to_vec3(f.torque_j).z(), 1.995e-3 * 5e-4, 1e-18);
  EXPECT_NEAR(to_vec3(f.torque_i).x(), 0.0, 1e-20);
  // the wall: the sphere's lever R, whatever the overlap
  Kinematics<double> w = wall_contact();
  ContactHistoryT<double> hw{to_v3(Vec3(1e-6, 0, 0)), 0.0};
  const ContactForceT<double> fw = SpringDashpotLaw::evaluate(p, w, PairScaleT<double>{1e-6, 1e-3}, hw, 0.0);
  const Vec3 u = to_vec3(fw.n_cross_fs);
  EXPECT_EQ(to_vec3(fw.torque_i), Vec3(-w.radius_i * u));
  EXPECT_EQ(to_vec3(fw.torque_j), Vec3::Zero());
}
