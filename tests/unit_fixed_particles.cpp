// Fixed particles (docs/scenes.md "Explicit scenes"): infinite mass and
// inertia. A grain that strikes a fixed grain head-on meets it as it would a
// wall of the same curvature: m* = m, so the paper law's e = 0.5 and its
// contact time T = (π/2)(1/ω₊ + 1/ω₋) with ω± = √((1 ± γ_n) k_n/m) — on
// every path (Verlet, ARKODE, a fixed-step scheme) — and the fixed grain's
// position, velocity and spin keep their bits. Two fixed grains that touch
// exert nothing on each other; the scene refuses a fixed grain that moves.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "fewbody/integrate.hpp"
#include "fewbody/system.hpp"
#include "scene/scene.hpp"
#include "scene/scene_error.hpp"

using namespace impactdem;

namespace {

// Grain 0 at x = 2R + 1 µm moving −x at 0.5 m/s, grain 1 fixed at the origin.
std::string head_on(const std::string& integrator, double spin) {
  return "[contact]\nkn = 1000.0\nks = 1000.0\ngamma_n = 0.6\nmu = 0.1\n[gravity]\ng = [0.0, 0.0, 0.0]\n"
         "[integrator]\n" + integrator + "\n[run]\nduration = 3e-4\n[output]\ninterval = 1e-5\n"
         "[[particle]]\nposition = [2.001e-3, 0.0, 0.0]\nvelocity = [-0.5, 0.0, 0.0]\n"
         "angular_velocity = [0.0, " + std::to_string(spin) + ", 0.0]\nradius = 1e-3\ndensity = 200.0\n"
         "[[particle]]\nposition = [0.0, 0.0, 0.0]\nradius = 1e-3\ndensity = 200.0\nfixed = true\n";
}

FewBodyResult run(const std::string& text) {
  const Scene s = load_scene_from_string(text, "fixed.toml");
  IntegrateOptions o;
  o.duration = s.run.duration;
  return integrate(make_system(s), make_initial_state(s), s.integrator, o);
}

}  // namespace

TEST(FixedParticles, AGrainMeetsAFixedGrainWithTheWallsEffectiveMass) {
  const double m = 4.0 / 3.0 * std::numbers::pi * 1e-9 * 200.0;
  const double wp = std::sqrt(1.6 * 1000.0 / m), wm = std::sqrt(0.4 * 1000.0 / m);
  const double t_contact = 0.5 * std::numbers::pi * (1.0 / wp + 1.0 / wm);  // m* = m
  struct Path {
    const char* integrator;
    double tolerance;  // relative, on e and T
  };
  for (const Path& p : {Path{"method = \"arkode\"\nrtol = 1e-10\natol = 1e-10", 1e-6},
                        Path{"method = \"verlet\"\ndt = 1e-7", 2e-2}, Path{"method = \"rk4\"\ndt = 1e-7", 2e-2}}) {
    SCOPED_TRACE(p.integrator);
    const FewBodyResult r = run(head_on(p.integrator, 0.0));
    ASSERT_EQ(r.contacts.size(), 1u);
    const ContactEpisode& c = r.contacts.front();
    ASSERT_TRUE(c.ended());
    EXPECT_NEAR(c.restitution(), 0.5, p.tolerance * 0.5);
    EXPECT_NEAR(c.t_end - c.t_start, t_contact, p.tolerance * t_contact);
    // with a spin, friction acts on both: the fixed grain keeps its bits,
    // the free one leaves along +x with less spin
    const FewBodyResult spun = run(head_on(p.integrator, 30.0));
    EXPECT_EQ(spun.final_state.x[1], Vec3::Zero());
    EXPECT_EQ(spun.final_state.v[1], Vec3::Zero());
    EXPECT_EQ(spun.final_state.w[1], Vec3::Zero());
    EXPECT_GT(spun.final_state.v[0].x(), 0.0);
    EXPECT_LT(spun.final_state.w[0].y(), 30.0);
    EXPECT_NE(spun.final_state.v[0].z(), 0.0);  // the friction's impulse
  }
}

TEST(FixedParticles, TwoFixedGrainsThatTouchExertNothing) {
  // two fixed grains overlapping by 1 µm, a free grain falling beside them
  const std::string text =
      "[gravity]\ng = [0.0, 0.0, -9.8]\n[run]\nduration = 1e-3\n[output]\ninterval = 1e-4\n"
      "[[particle]]\nposition = [0.0, 0.0, 0.0]\nradius = 1e-3\ndensity = 200.0\nfixed = true\n"
      "[[particle]]\nposition = [1.999e-3, 0.0, 0.0]\nradius = 1e-3\ndensity = 200.0\nfixed = true\n"
      "[[particle]]\nposition = [0.0, 0.01, 0.0]\nradius = 1e-3\ndensity = 200.0\n";
  for (const char* method : {"verlet", "arkode"}) {
    SCOPED_TRACE(method);
    const FewBodyResult r = run(text + "[integrator]\nmethod = \"" + method + "\"\n");
    EXPECT_TRUE(r.contacts.empty());
    EXPECT_EQ(r.final_state.x[1], Vec3(1.999e-3, 0.0, 0.0));
    // free fall: z = −g t²/2 at t = 1 ms
    EXPECT_NEAR(r.final_state.x[2].z(), -0.5 * 9.8 * 1e-6, 1e-12);
  }
}

TEST(FixedParticles, AFixedGrainThatMovesIsRefusedNamingTheKey) {
  const std::string base = "[run]\nduration = 1e-3\n[[particle]]\nposition = [0.0, 0.0, 0.0]\nradius = 1e-3\n"
                           "density = 200.0\nfixed = true\n";
  for (const char* key : {"velocity", "angular_velocity"}) {
    try {
      load_scene_from_string(base + key + " = [0.0, 0.1, 0.0]\n", "moving.toml");
      ADD_FAILURE() << key << " on a fixed grain was taken";
    } catch (const SceneError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(std::string("] #0 ") + key + ":"), std::string::npos) << m;
      EXPECT_NE(m.find("fixed particle"), std::string::npos) << m;
    }
  }
  // zero is fine, and so is fixed = false with a velocity
  EXPECT_NO_THROW(load_scene_from_string(base + "velocity = [0.0, 0.0, 0.0]\n", "still.toml"));
  EXPECT_NO_THROW(load_scene_from_string(
      "[run]\nduration = 1e-3\n[[particle]]\nposition = [0.0, 0.0, 0.0]\nvelocity = [0.1, 0.0, 0.0]\n"
      "radius = 1e-3\ndensity = 200.0\nfixed = false\n",
      "free.toml"));
}
