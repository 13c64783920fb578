// Run guards (docs/bed.md "Run guards", docs/impact.md "Impact guards",
// docs/arkode.md): the bed engine's overlap guard at every step, not only at
// samples; what a stopped run says is left to resume from.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <string>

#include "engine/bed_engine.hpp"
#include "output/checkpoint.hpp"
#include "physics/run_guards.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using impactdem::test::sh;
using impactdem::test::slurp;

using namespace impactdem;
using namespace impactdem::bed;

namespace {

constexpr double kR = 1e-3;                       // grain radius [m]
constexpr double kMass = 8.377580409572781e-07;  // (4/3) π R³ · 200 kg/m³ [kg]

// Two grains head-on at ±20 m/s in a periodic box without walls or gravity
// (grain–grain), or one grain falling onto the floor at 40 m/s
// (grain–floor). Either contact is far too soft for the speed: loading at
// (1 + γ_n) k_n, the overlap would peak at u/ω ≈ 0.65 mm (head-on: u =
// 40 m/s, ω = √(1.6 k_n/(m/2))) and 0.92 mm (floor: ω = √(1.6 k_n/m)), past
// the guard's 0.5 R, a few steps after the touch, which comes 137 steps in —
// between two samples of any run.
BedEngine collision(bool floor) {
  BedState s;
  s.resize(floor ? 1 : 2);
  for (Index i = 0; i < s.size(); ++i) {
    s.id[i] = i;
    s.radius[i] = kR;
    s.mass[i] = kMass;
    s.inertia[i] = 0.4 * kMass * kR * kR;
  }
  const double gap = 137 * 40.0 * 5e-6;  // closed at 40 m/s in 137 steps of 5 µs
  if (floor) {
    s.x[0] = Vec3(0.01, 0.01, kR + gap);
    s.v[0] = Vec3(0, 0, -40.0);
  } else {
    s.x[0] = Vec3(0.02, 0.01, 0.05);
    s.x[1] = Vec3(0.02 + 2 * kR + gap, 0.01, 0.05);
    s.v[0] = Vec3(20.0, 0, 0);
    s.v[1] = Vec3(-20.0, 0, 0);
  }
  s.x_ref = s.x;
  EngineConfig cfg;
  cfg.field.box = {0.1, 0.1, 1.0};
  cfg.field.floor_on = floor;
  cfg.field.lid_on = false;
  cfg.field.gravity_on = false;
  cfg.dt = 5e-6;
  cfg.max_radius = kR;
  BedEngine e(s, cfg);
  e.start_phase();
  return e;
}

// The deepest overlap of the state, from the geometry alone (not the engine's).
double overlap_now(const BedEngine& e, bool floor) {
  const BedState& s = e.state();
  if (floor) return kR - s.x[0].z();
  return 2 * kR - (s.x[0] - s.x[1]).norm();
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
  for (const bool floor : {false, true}) {
    SCOPED_TRACE(floor ? "grain-floor" : "grain-grain");
    const double limit = kMaxOverlapFraction * kR;
    BedEngine one = collision(floor);
    std::int64_t caught = -1;
    for (std::int64_t step = 1; step <= 1000 && caught < 0; ++step) {
      const auto err = advance_error(one, 1);
      if (!err) {
        ASSERT_LE(overlap_now(one, floor), limit) << "step " << step << ": past the guard, not caught";
        continue;
      }
      caught = step;
      EXPECT_GT(overlap_now(one, floor), limit) << "step " << step << ": caught, but not past the guard";
      EXPECT_NE(err->find("step " + std::to_string(step) + ": a " + (floor ? "grain-floor" : "grain-grain") +
                          " overlap of "),
                std::string::npos)
          << *err;
      EXPECT_NE(err->find("exceeds 0.5 of the grain radius (0.001 m)"), std::string::npos) << *err;
    }
    ASSERT_GT(caught, 137) << "the guard fired before the touch";
    ASSERT_LT(caught, 150) << "the contact should pass 0.5 R a few steps after the touch";
    BedEngine chunk = collision(floor);
    const auto err = advance_error(chunk, 1000);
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
