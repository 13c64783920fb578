// The projectile's candidate grains (engine/projectile.hpp): its own motion
// rebuilds only its candidates, never the grains' neighbour list, and the
// candidates stay complete — at every step the projectile touches exactly
// the grains that a brute-force search over all grains finds overlapping it.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>

#include "engine/bed_engine.hpp"
#include "engine/projectile.hpp"

using namespace impactdem;
using namespace impactdem::bed;

namespace {

constexpr double kR = 1e-3;                       // grain radius [m]
constexpr double kMass = 8.377580409572781e-07;  // (4/3) π R³ · 200 kg/m³ [kg]
constexpr double kDt = 5e-6;                      // [s]

struct Scene {
  std::unique_ptr<Projectile> projectile;  // (the engine keeps a pointer to it)
  std::unique_ptr<BedEngine> engine;
};

// Four square layers of grains at rest, 3 mm apart, the top one at z = 5 cm,
// in a periodic box without gravity, and the paper's 7.5 mm projectile at
// `velocity` from `start`.
Scene layer_and_projectile(const Vec3& start, const Vec3& velocity, double grain_mass = kMass) {
  constexpr int side = 12, layer = side * side;
  BedState s;
  s.resize(4 * layer);
  for (Index i = 0; i < s.size(); ++i) {
    s.id[i] = i;
    s.radius[i] = kR;
    s.mass[i] = grain_mass;
    s.inertia[i] = 0.4 * grain_mass * kR * kR;
    const Index in_layer = i % layer;
    s.x[i] = Vec3(0.0015 + 0.003 * (in_layer % side), 0.0015 + 0.003 * (in_layer / side), 0.05 - 0.003 * (i / layer));
  }
  s.x_ref = s.x;
  Scene c;
  c.projectile = std::make_unique<Projectile>();
  Projectile& p = *c.projectile;
  p.radius = 7.5e-3;
  p.mass = 11.3e-3;
  p.inertia = 0.4 * p.mass * p.radius * p.radius;
  p.x = start;
  p.v = velocity;
  EngineConfig cfg;
  cfg.field.box = {side * 0.003, side * 0.003, 1.0};
  cfg.field.floor_on = false;
  cfg.field.lid_on = false;
  cfg.field.gravity_on = false;
  cfg.dt = kDt;
  cfg.max_radius = kR;
  c.engine = std::make_unique<BedEngine>(s, cfg);
  c.engine->set_projectile(c.projectile.get());
  c.engine->start_phase();
  return c;
}

// Grains whose centres are within R_p + R of the projectile's (nearest images).
int overlapping_by_brute_force(const Scene& c) {
  const BedState& s = c.engine->state();
  const Projectile& p = *c.projectile;
  int n = 0;
  for (Index i = 0; i < s.size(); ++i)
    n += c.engine->field().box.separation(p.x, s.x[i]).norm() < p.radius + s.radius[i];
  return n;
}

}  // namespace

// Flying 2 cm over the layer at 2 m/s (10 µm a step) without touching it,
// 2000 steps: the grains' list is never rebuilt — it was at every skin/2 =
// 0.1 mm of the projectile's path before (200 builds) — while its
// candidates are rebuilt as it goes, each time it has moved past S − skin
// = 0.4 mm: 2 cm / (0.4 mm + at most one step) times.
TEST(ProjectileCandidates, ItsOwnMotionDoesNotRebuildTheGrainsList) {
  Scene c = layer_and_projectile(Vec3(0.005, 0.018, 0.05 + 0.012), Vec3(2.0, 0.0, 0.0));
  const std::int64_t builds = c.engine->counters().builds;
  Vec3 last_ref = c.projectile->x_ref;
  int candidate_builds = 0;
  for (int k = 0; k < 2000; ++k) {
    c.engine->advance(1);
    if (c.projectile->x_ref != last_ref) ++candidate_builds;
    last_ref = c.projectile->x_ref;
  }
  EXPECT_EQ(overlapping_by_brute_force(c), 0) << "it flew over the layer";
  EXPECT_EQ(c.engine->counters().builds, builds);
  const double reach = (kProjectileSkinFactor - 1.0) * c.engine->config().skin;
  EXPECT_LE(candidate_builds, 0.02 / reach);
  EXPECT_GE(candidate_builds, static_cast<int>(0.02 / (reach + 2.0 * kDt)));  // (2 m/s · Δt a step)
}

// Driven down into the layers at 3 m/s (their grains are pushed aside and
// ahead, so both criteria fire): at every step the projectile touches
// exactly the grains that overlap it.
TEST(ProjectileCandidates, TouchExactlyTheGrainsABruteForceSearchFinds) {
  Scene c = layer_and_projectile(Vec3(0.018, 0.018, 0.05 + 0.0086), Vec3(0.0, 0.0, -3.0));
  int most = 0, steps_touching = 0;
  for (int k = 0; k < 1500; ++k) {
    c.engine->advance(1);
    const int want = overlapping_by_brute_force(c);
    ASSERT_EQ(c.projectile->contact_count(), want) << "step " << k + 1;
    most = std::max(most, want);
    steps_touching += want > 0;
  }
  EXPECT_GE(most, 4) << "it went into the layers, not past them";
  EXPECT_GT(steps_touching, 200);
  EXPECT_GT(c.engine->counters().builds, 1) << "the grains moved enough to rebuild their list";
}

// Head-on at 0.1 m/s onto a grain of the top layer that cannot move (10⁶
// times its mass: no grain moves, so the grains' list is never rebuilt),
// from 1.5 mm above it — outside its candidates' first reach (S = 0.6 mm):
// only the projectile's own criterion brings the grain in before the touch,
// and at every step it touches exactly the grains that overlap it. (With
// that criterion 5× too loose the touch is missed for ≈ 1000 steps and the
// test fails.) The contact lasts ≈ π √(m_p / k_n) = 10.5 ms, its overlap
// peaks at u √(m_p / k_n) = 0.34 mm.
TEST(ProjectileCandidates, OnlyItsOwnCriterionBringsInAGrainThatDoesNotMove) {
  const Vec3 below(0.0165, 0.0165, 0.05);  // a grain of the top layer
  Scene c = layer_and_projectile(below + Vec3(0.0, 0.0, kR + 7.5e-3 + 1.5e-3), Vec3(0.0, 0.0, -0.1), 1e6 * kMass);
  const std::int64_t builds = c.engine->counters().builds;
  int steps_touching = 0;
  for (int k = 0; k < 6000; ++k) {
    c.engine->advance(1);
    const int want = overlapping_by_brute_force(c);
    ASSERT_EQ(c.projectile->contact_count(), want) << "step " << k + 1;
    steps_touching += want > 0;
  }
  EXPECT_EQ(c.engine->counters().builds, builds) << "the grains stayed put";
  EXPECT_GT(steps_touching, 1500) << "it touched the grain for most of the contact's 2100 steps";
}
