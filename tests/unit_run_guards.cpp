// Run guards (docs/model.md "Validity", docs/bed.md "Protocol",
// docs/impact.md "Impact guards", docs/arkode.md): the guard module
// (src/guards/) against hand computations; the bed engine's overlap guard at
// every step, not only at samples; what a stopped run says is left to resume
// from; the impact phase's energy guard.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <regex>
#include <string>

#include "engine/bed_engine.hpp"
#include "fewbody/system.hpp"
#include "guards/run_guards.hpp"
#include "checkpoint/checkpoint.hpp"
#include "physics/sphere.hpp"
#include "runs/impact_guards.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using impactdem::test::sh;
using impactdem::test::slurp;

using namespace impactdem;
using namespace impactdem::bed;

// ---- The guard module (src/guards/) ----

// kMaxOverlapFraction = 0.5: against R = 1 mm the limit is 0.5 mm, and the
// guard trips only past it.
TEST(GuardModule, OverlapLimitIsTheFractionOfTheRadius) {
  EXPECT_EQ(kMaxOverlapFraction, 0.5);
  EXPECT_EQ(overlap_limit(1e-3), 5e-4);
  EXPECT_FALSE(overlap_too_deep(5e-4, 1e-3));
  EXPECT_TRUE(overlap_too_deep(5.0001e-4, 1e-3));
  EXPECT_EQ(overlap_past_grain_limit(6e-4, 1e-3), "of 0.0006 m exceeds 0.5 of the grain radius (0.001 m)");
}

TEST(GuardModule, DissipativeMeansDampedOrFrictional) {
  ContactParams c;
  c.gamma_n = 0.0;
  c.mu = 0.0;
  EXPECT_FALSE(is_dissipative(c));
  c.gamma_n = 0.6;
  EXPECT_TRUE(is_dissipative(c));
  c.gamma_n = 0.0;
  c.mu = 0.1;
  EXPECT_TRUE(is_dissipative(c));
}

// E_ref = 2 J, S = 10 J, tolerance 0.1: E up to 3 J holds, past it not; a
// NaN or infinite E never holds; the scale widens only upwards; rebase
// moves the reference.
TEST(GuardModule, EnergyGuardAllowsToleranceTimesScale) {
  EnergyGuard g(2.0, 10.0);
  EXPECT_EQ(g.allowed_growth(0.1), 1.0);
  EXPECT_TRUE(g.holds(3.0, 0.1));
  EXPECT_FALSE(g.holds(3.0 + 1e-12, 0.1));
  EXPECT_TRUE(g.holds(-5.0, 0.1));
  EXPECT_FALSE(g.holds(std::nan(""), 0.1));
  EXPECT_FALSE(g.holds(INFINITY, 0.1));
  g.widen_scale(4.0);
  EXPECT_EQ(g.scale(), 10.0);
  g.widen_scale(20.0);
  EXPECT_EQ(g.scale(), 20.0);
  EXPECT_TRUE(g.holds(4.0, 0.1));
  g.rebase(4.0);
  EXPECT_EQ(g.reference(), 4.0);
  EXPECT_FALSE(g.holds(6.0 + 1e-12, 0.1));
}

// A 1 mm sphere of 200 kg/m³ moving at 1 m/s and spinning at 1000 rad/s:
// m = 8.3776e-7 kg, I = (2/5) m R² = 3.3510e-13 kg m², ½ m v² = 4.1888e-7 J,
// ½ I ω² = 1.6755e-7 J. The kinetic energy every guard counts has both, and
// so does the scale the few-body guards widen by: a growth of 5·10⁻⁸ J
// holds at tolerance 0.1 only because the rotation counts
// (0.1 · 4.1888e-7 = 4.19e-8 J < 5e-8 J < 0.1 · 5.8643e-7 = 5.86e-8 J).
TEST(GuardModule, RotationEnergyCounts) {
  const double m = sphere_mass(1e-3, 200.0), inertia = sphere_inertia(m, 1e-3);
  EXPECT_NEAR(m, 8.37758e-7, 1e-12);
  EXPECT_NEAR(inertia, 3.35103e-13, 1e-18);
  const Vec3 v(1.0, 0, 0), w(0, 0, 1000.0);
  EXPECT_NEAR(body_kinetic_energy(m, inertia, v, Vec3::Zero()), 4.18879e-7, 1e-12);
  EXPECT_NEAR(body_kinetic_energy(m, inertia, Vec3::Zero(), w), 1.67552e-7, 1e-12);
  EXPECT_NEAR(body_kinetic_energy(m, inertia, v, w), 5.86431e-7, 1e-12);

  FewBodySystem sys;
  sys.radius = {1e-3};
  sys.mass = {m};
  sys.inertia = {inertia};
  FewBodyState s;
  s.x = {Vec3::Zero()};
  s.v = {v};
  s.w = {w};
  EXPECT_EQ(kinetic_energy(sys, s), body_kinetic_energy(m, inertia, v, w));
  EnergyGuard g(0.0, 0.0);
  g.widen_scale(kinetic_energy(sys, s));
  EXPECT_TRUE(g.holds(5e-8, kContactEnergyTolerance));
  EnergyGuard translation_only(0.0, 0.0);
  translation_only.widen_scale(body_kinetic_energy(m, inertia, v, Vec3::Zero()));
  EXPECT_FALSE(translation_only.holds(5e-8, kContactEnergyTolerance));
}

namespace {

constexpr double kR = 1e-3;                       // grain radius [m]
constexpr double kMass = 8.377580409572781e-07;  // (4/3) π R³ · 200 kg/m³ [kg]

enum class Kind { grains, floor, projectile };
const char* name(Kind k) { return k == Kind::grains ? "grain-grain" : k == Kind::floor ? "grain-floor" : "projectile-grain"; }

// A contact far too soft for its speed, in a periodic box without gravity:
// two grains head-on at ±20 m/s (grain–grain), a grain onto the floor at
// 40 m/s (grain–floor), or a 2 mm projectile at 40 m/s onto a grain at rest
// (projectile–grain). Loading at (1 + γ_n) k_n, the overlap would peak at
// u/ω ≈ 0.65 mm (head-on: u = 40 m/s, ω = √(1.6 k_n/(m/2))) or 0.92 mm
// (floor, and the projectile, 255 times the grain's mass: ω ≈ √(1.6 k_n/m)),
// past the guard's 0.5 R, a few steps after the touch, which comes 137
// steps in — between two samples of any run.
struct Collision {
  std::unique_ptr<Projectile> projectile;  // (the engine keeps a pointer to it)
  std::unique_ptr<BedEngine> engine;
};

Collision collision(Kind kind) {
  BedState s;
  s.resize(kind == Kind::grains ? 2 : 1);
  for (Index i = 0; i < s.size(); ++i) {
    s.id[i] = i;
    s.radius[i] = kR;
    s.mass[i] = kMass;
    s.inertia[i] = 0.4 * kMass * kR * kR;
  }
  const double gap = 137 * 40.0 * 5e-6;  // closed at 40 m/s in 137 steps of 5 µs
  Collision c;
  if (kind == Kind::floor) {
    s.x[0] = Vec3(0.01, 0.01, kR + gap);
    s.v[0] = Vec3(0, 0, -40.0);
  } else if (kind == Kind::grains) {
    s.x[0] = Vec3(0.02, 0.01, 0.05);
    s.x[1] = Vec3(0.02 + 2 * kR + gap, 0.01, 0.05);
    s.v[0] = Vec3(20.0, 0, 0);
    s.v[1] = Vec3(-20.0, 0, 0);
  } else {
    s.x[0] = Vec3(0.02, 0.01, 0.05);
    c.projectile = std::make_unique<Projectile>();
    Projectile& p = *c.projectile;
    p.radius = 2 * kR;
    p.mass = 255 * kMass;
    p.inertia = 0.4 * p.mass * p.radius * p.radius;
    p.x = Vec3(0.02, 0.01, 0.05 + kR + p.radius + gap);
    p.v = Vec3(0, 0, -40.0);
  }
  s.x_ref = s.x;
  EngineConfig cfg;
  cfg.field.box = {0.1, 0.1, 1.0};
  cfg.field.floor_on = kind == Kind::floor;
  cfg.field.lid_on = false;
  cfg.field.gravity_on = false;
  cfg.dt = 5e-6;
  cfg.max_radius = kR;
  c.engine = std::make_unique<BedEngine>(s, cfg);
  if (c.projectile) c.engine->set_projectile(c.projectile.get());
  c.engine->start_phase();
  return c;
}

// The deepest overlap of the state, from the geometry alone (not the engine's).
double overlap_now(const Collision& c, Kind kind) {
  const BedState& s = c.engine->state();
  if (kind == Kind::floor) return kR - s.x[0].z();
  if (kind == Kind::grains) return 2 * kR - (s.x[0] - s.x[1]).norm();
  return c.projectile->radius + kR - (c.projectile->x - s.x[0]).norm();
}

// The EngineError message of advance(steps), if it threw.
std::optional<std::string> advance_error(BedEngine& e, std::int64_t steps) {
  try {
    e.advance(steps);
  } catch (const EngineError& err) {
    return std::string(err.what());
  }
  return std::nullopt;
}

}  // namespace

// Stepped one step at a time, the guard fires at the first step whose state
// (its geometry, measured here) is past 0.5 R, and at no earlier one; one
// advance() over 1000 steps — a stretch between two samples — names that
// same step.
TEST(StepGuards, OverlapIsCaughtAtTheStepItHappensBetweenSamples) {
  for (const Kind kind : {Kind::grains, Kind::floor, Kind::projectile}) {
    SCOPED_TRACE(name(kind));
    const double limit = overlap_limit(kR);
    Collision one = collision(kind);
    std::int64_t caught = -1;
    for (std::int64_t step = 1; step <= 1000 && caught < 0; ++step) {
      const auto err = advance_error(*one.engine, 1);
      if (!err) {
        ASSERT_LE(overlap_now(one, kind), limit) << "step " << step << ": past the guard, not caught";
        continue;
      }
      caught = step;
      EXPECT_GT(overlap_now(one, kind), limit) << "step " << step << ": caught, but not past the guard";
      EXPECT_NE(err->find("step " + std::to_string(step) + ": a " + name(kind) + " overlap of "), std::string::npos)
          << *err;
      EXPECT_NE(err->find("exceeds 0.5 of the grain radius (0.001 m)"), std::string::npos) << *err;
    }
    ASSERT_GT(caught, 137) << "the guard fired before the touch";
    ASSERT_LT(caught, 150) << "the contact should pass 0.5 R a few steps after the touch";
    Collision chunk = collision(kind);
    const auto err = advance_error(*chunk.engine, 1000);
    ASSERT_TRUE(err) << "1000 steps in one call: the overlap went unseen";
    EXPECT_EQ(err->rfind("step " + std::to_string(caught) + ": ", 0), 0u) << *err;
  }
}

namespace {

// 150 grains settled under 3·10⁴ m/s² instead of 9.8: they hit the floor
// and each other far too fast for k_n, and an overlap passes 0.5 R a few
// hundred steps into settling. Samples every 200 steps.
const char* kCrushedBed = R"([bed]
count = 150
radius = 1e-3
density = 200.0
size = [0.01, 0.01, 0.03]
seed = 5
[growth]
steps = 300
[settle]
steps = 3000
[gravity]
g = [0.0, 0.0, -3e4]
[output]
interval = 1e-3
)";

struct Stopped {
  std::int64_t step = -1;  // the step the stop message names
  std::string output;
};

// Runs the crushed bed into a fresh DIR with `checkpoint_every`; expects the
// guard's stop (exit 3) and returns the step it names.
Stopped run_crushed(const fs::path& dir, std::int64_t checkpoint_every) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "bed.toml") << kCrushedBed << "checkpoint_every = " << checkpoint_every << "\n";
  const auto r = sh(std::string(IMPACTDEM_EXE) + " run " + (dir / "bed.toml").string() + " -o " +
                    (dir / "out").string() + " -q --threads 1");
  EXPECT_EQ(r.code, 3) << r.output;
  Stopped s;
  s.output = r.output;
  std::smatch m;
  if (std::regex_search(r.output, m, std::regex("run stopped: step ([0-9]+): a [a-z-]+ overlap of"))) s.step = std::stoll(m[1]);
  return s;
}

}  // namespace

// The stop names a step between two samples, and its last line says what is
// truly left: the checkpoint at step N in its file (read back: it is that
// step), none yet, or checkpointing off.
TEST(StopMessages, SayWhatIsLeftToResumeFrom) {
  const fs::path dir = fs::temp_directory_path() / ("impactdem_stop_" + std::to_string(::getpid()));
  const fs::path ck = dir / "out" / "checkpoint.bin";

  const Stopped off = run_crushed(dir, 0);
  ASSERT_GT(off.step, 300) << off.output;  // in settling
  EXPECT_NE(off.step % 200, 0) << "the stop should fall between two samples: " << off.output;
  EXPECT_NE(off.output.find("impactdem: checkpointing is off: nothing to resume from; set [output] "
                            "checkpoint_every to keep a last good state"),
            std::string::npos)
      << off.output;
  EXPECT_EQ(off.output.find("last checkpoint"), std::string::npos) << off.output;
  EXPECT_FALSE(fs::exists(ck));

  const Stopped on = run_crushed(dir, 100);
  ASSERT_EQ(on.step, off.step) << on.output;  // checkpoints do not change the run
  const std::int64_t last = on.step / 100 * 100;
  EXPECT_NE(on.output.find("impactdem: the last good state is the checkpoint at step " + std::to_string(last) +
                           " in " + ck.string()),
            std::string::npos)
      << on.output;
  EXPECT_EQ(bed::read_checkpoint(ck).counters.step, last);

  const Stopped late = run_crushed(dir, 100000);
  EXPECT_NE(late.output.find("impactdem: no checkpoint was written before the stop (the first was due at step "
                             "100000): nothing to resume from"),
            std::string::npos)
      << late.output;
  fs::remove_all(dir);
}

// ---- The impact phase's energy guard (runs/impact_guards.hpp) ----

// E adds every term of projectile and bed, each against its closed form:
// a projectile spinning and falling, touching the floor and one grain.
TEST(ImpactGuards, EnergyCountsEveryTermOfProjectileAndBed) {
  BedObservables grains;
  grains.kinetic_translational = 1e-3;
  grains.kinetic_rotational = 2e-4;
  grains.potential = 3e-3;
  grains.elastic = 4e-5;
  ForceField f;
  f.box = {0.1, 0.1, 1.0};
  const ContactParams& law = f.contact;
  Projectile p;
  p.radius = 2e-3;
  p.mass = 2e-4;
  p.inertia = 0.4 * p.mass * p.radius * p.radius;
  p.x = Vec3(0.02, 0.01, 1.5e-3);  // 0.5 mm into the floor
  p.v = Vec3(0, 0, -1.0);
  p.w = Vec3(10.0, 0, 0);
  p.floor_touch = 1;
  p.floor_spring = Vec3(1e-5, 0, 0);
  BedState s;
  s.resize(1);
  s.radius[0] = kR;
  s.x[0] = p.x + Vec3(p.radius + kR - 2e-4, 0, 0);  // 0.2 mm into the projectile
  p.candidate_id = {0};
  p.candidate_index = {0};
  p.spring = {Vec3(0, 2e-5, 0)};
  p.touching = {1};
  const Vec3 g(0, 0, -9.8);
  const ImpactEnergy e = impact_energy(grains, p, s, f, g);
  const double half_kn = 0.5 * (1.0 - law.gamma_n) * law.kn, half_ks = 0.5 * law.ks;
  EXPECT_NEAR(e.kinetic, 1.2e-3 + 0.5 * 2e-4 * 1.0 + 0.5 * p.inertia * 100.0, 1e-15);
  EXPECT_NEAR(e.potential, 3e-3 + 2e-4 * 9.8 * 1.5e-3, 1e-15);
  EXPECT_NEAR(e.elastic, 4e-5 + half_kn * (5e-4 * 5e-4 + 2e-4 * 2e-4) + half_ks * (1e-5 * 1e-5 + 2e-5 * 2e-5), 1e-15);
  EXPECT_EQ(e.bed_potential, 3e-3);
  // the guard: up to the tolerance of the movable scale (E₀ less the bed's m g z) is allowed, past it not
  const ImpactEnergyGuard guard(e);
  const double scale = e.total() - 3e-3;
  EXPECT_DOUBLE_EQ(guard.scale(), scale);
  ImpactEnergy up = e;
  up.kinetic += 0.99 * kImpactEnergyGrowthTolerance * scale;
  EXPECT_FALSE(guard.check(7, 1e-3, up));
  up.kinetic = e.kinetic + 1.01 * kImpactEnergyGrowthTolerance * scale;
  const auto stop = guard.check(7, 1e-3, up);
  ASSERT_TRUE(stop);
  EXPECT_NE(stop->message.find("impact step 7: the energy of projectile + bed grew"), std::string::npos)
      << stop->message;
  up.kinetic = std::nan("");
  EXPECT_TRUE(guard.check(7, 1e-3, up)) << "a NaN energy must stop the run";
}

namespace {

// The tiny bed of unit_bed_match with its 4 mm projectile at 0.5 m/s.
const char* kTinyImpact = R"([bed]
count = 150
radius = 1e-3
density = 200.0
size = [0.01, 0.01, 0.03]
seed = 5
[growth]
steps = 300
[settle]
steps = 600
[projectile]
diameter = 0.004
density = 6394.0
speed = 0.5
[impact]
steps = 400
[output]
interval = 1e-4
)";

}  // namespace

// One sweep, two impacts on the same settled bed: at 5 µs (stable) it
// completes with no guard tripped; at 40 µs — 1.8 × Δt_crit (2.19·10⁻⁵ s,
// the tangential spring), allowed on purpose — the energy grows and the
// energy guard stops it with its message (a few steps in, before the grains
// move more than the skin).
TEST(ImpactGuards, UnstableImpactStopsWithTheEnergyMessageAndAStableOneDoesNot) {
  const fs::path dir = fs::temp_directory_path() / ("impactdem_impact_guard_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "tiny.toml") << kTinyImpact;
  std::ofstream(dir / "sweep.toml") << "[sweep]\nscene = \"tiny.toml\"\nset = [\"integrator.allow_unstable_dt=true\"]\n"
                                       "[[grid]]\nprojectile_density = [6394.0]\nspeed = [0.5]\n"
                                       "grain_density = [200.0]\ndt = [5e-6, 4e-5]\n";
  const auto r = sh(std::string(IMPACTDEM_EXE) + " sweep " + (dir / "sweep.toml").string() + " -o " +
                    (dir / "out").string() + " --threads 1 -q");
  EXPECT_EQ(r.code, 1) << r.output;  // one case failed
  const auto summary = [&](const std::string& id) { return slurp(dir / "out" / "runs" / id / "summary.json"); };
  const std::string stable = summary("rho0200-m0.21g-u0.50"), unstable = summary("rho0200-m0.21g-u0.50-dt40us");
  EXPECT_NE(stable.find("\"status\": \"completed\""), std::string::npos) << stable;
  EXPECT_NE(unstable.find("\"status\": \"stopped\""), std::string::npos) << unstable;
  EXPECT_NE(unstable.find("the energy of projectile + bed grew from"), std::string::npos) << unstable;
  EXPECT_NE(r.output.find("impact stopped: impact step "), std::string::npos) << r.output;
  fs::remove_all(dir);
}

// ---- ARKODE's energy guard (fewbody/arkode_integrator.cpp) ----

namespace {

// validation/bounce_to_rest without normal damping: a grain bouncing on the
// floor, dissipative on paper (μ > 0) but with nothing to dissipate — no
// tangential motion, γ_n = 0 — so E is exactly conserved and any growth is
// the integrator's. Heun–Euler 2(1) adds energy to an oscillation at every
// step (|R(iωh)|² = 1 + (ωh)⁴/4); Dormand–Prince removes a little.
const char* kUndampedBounce = R"([contact]
kn = 1000.0
ks = 1000.0
gamma_n = 0.0
mu = 0.1
[gravity]
g = [0.0, 0.0, -9.8]
[integrator]
method = "arkode"
rtol = 0.1
atol = 0.1
[run]
duration = 0.2
[output]
interval = 1e-4
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
[[particle]]
position = [0.0, 0.0, 0.0012000000000000001]
radius = 0.001
density = 200.0
)";

}  // namespace

// At a loose tolerance the low-order Heun–Euler pair lets the energy grow
// (measured 6·10⁻⁵ of it) and the guard stops the run with its message; the
// default Dormand–Prince at the same tolerance, and Heun–Euler at a tight
// one, do not trip it.
TEST(ArkodeGuards, EnergyGrowthStopsALooseLowOrderRunAndNotTheOthers) {
  const fs::path dir = fs::temp_directory_path() / ("impactdem_arkode_guard_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "bounce.toml") << kUndampedBounce;
  int runs = 0;
  const auto run = [&](const std::string& sets) {  // each into a directory of its own
    return sh(std::string(IMPACTDEM_EXE) + " run " + (dir / "bounce.toml").string() + " -o " +
              (dir / ("out" + std::to_string(++runs))).string() + " -q " + sets);
  };
  const auto heun = run("--set 'integrator.scheme=\"ARKODE_HEUN_EULER_2_1_2\"'");
  EXPECT_EQ(heun.code, 3) << heun.output;
  EXPECT_NE(heun.output.find("energy grew in a dissipative scene"), std::string::npos) << heun.output;
  EXPECT_NE(heun.output.find("rtol 0.1 and atol 0.1 are too loose for scheme ARKODE_HEUN_EULER_2_1_2"),
            std::string::npos)
      << heun.output;
  const auto dopri = run("");
  EXPECT_EQ(dopri.code, 0) << dopri.output;
  const auto tight = run("--set 'integrator.scheme=\"ARKODE_HEUN_EULER_2_1_2\"' --set integrator.rtol=1e-4 "
                         "--set integrator.atol=1e-4 --set run.duration=0.02");
  EXPECT_EQ(tight.code, 0) << tight.output;
  fs::remove_all(dir);
}
