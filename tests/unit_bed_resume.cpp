// Checkpoint and resume (docs/bed.md, "Checkpoints and resume"): a run killed at any moment resumes
// from its last checkpoint and ends with files identical to an
// uninterrupted run — also across thread counts — and a checkpoint of
// another scene, format, physics-relevant build options or a damaged file is
// refused with a clear message; one of another build identity resumes with a
// warning (docs/reliability.md).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "io/exit_codes.hpp"
#include "runs/bed_run.hpp"
#include "runs/impact_run.hpp"
#include "checkpoint/checkpoint.hpp"
#include "scene/scene.hpp"

#include "test_support.hpp"

using namespace impactdem;
namespace fs = std::filesystem;

namespace {

using impactdem::test::slurp;

const char* kScene = R"(
[bed]
count = 1000
radius = 1e-3
density = 200.0
size = [0.015, 0.015, 0.045]
seed = 5
[growth]
steps = 300
[settle]
steps = 300
[output]
interval = 1e-4
checkpoint_every = 100
vtk_every = 150
)";

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("impactdem-bed-resume-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  return d;
}

int run(const Scene& scene, const fs::path& dir, int threads, bool resume, std::int64_t kill_after = -1) {
  RunOptions o;
  o.out_dir = dir;
  o.threads = threads;
  o.resume = resume;
  o.progress = false;
  bed::BedRunHooks h;
  h.kill_after_step = kill_after;
  return bed::run_bed(scene, o, h);
}

// Every file of `a` equals its twin in `b`: bytes, except summary.json
// without its two timing fields; provenance.json records times and threads.
void expect_same_outputs(const fs::path& a, const fs::path& b) {
  const std::vector<std::string> fa = impactdem::test::regular_files(a), fb = impactdem::test::regular_files(b);
  ASSERT_EQ(fa, fb);
  EXPECT_GT(fa.size(), 8u);
  for (const auto& f : fa) {
    SCOPED_TRACE(f);
    if (f == "provenance.json") continue;
    if (f == "summary.json") {
      auto ja = nlohmann::json::parse(slurp(a / f)), jb = nlohmann::json::parse(slurp(b / f));
      for (auto* j : {&ja, &jb}) {
        j->erase("wall_seconds");
        j->erase("particle_steps_per_second");
      }
      EXPECT_EQ(ja, jb);
      continue;
    }
    EXPECT_TRUE(slurp(a / f) == slurp(b / f));
  }
}

}  // namespace

TEST(BedResume, KilledRunsResumeToIdenticalOutputs) {
  const Scene scene = load_scene_from_string(kScene, "resume.toml");
  const fs::path full = fresh_dir("full");
  ASSERT_EQ(run(scene, full, 2, false), 0);
  // killed between checkpoints, right on one, and on the growth/settle boundary
  for (const std::int64_t kill : {250, 400, 300, 599}) {
    SCOPED_TRACE(kill);
    const fs::path d = fresh_dir("kill" + std::to_string(kill));
    ASSERT_EQ(run(scene, d, 1, false, kill), kExitKilled);
    ASSERT_EQ(run(scene, d, 2, true), 0);  // and another thread count
    expect_same_outputs(full, d);
    fs::remove_all(d);
  }
  // a finished run resumes to the same files too
  ASSERT_EQ(run(scene, full, 2, true), 0);
  const fs::path again = fresh_dir("again");
  ASSERT_EQ(run(scene, again, 1, false), 0);
  expect_same_outputs(full, again);
  fs::remove_all(again);
  fs::remove_all(full);
}

// A new run in a directory that holds a finished bed: until it ends, no
// summary there vouches for the half-grown state of the other seed (an
// impact or a sweep started meanwhile, or after a kill, would take it as
// settled); killed part-way, the directory is not a ready bed.
TEST(BedResume, ANewRunOverAFinishedBedLeavesNoSummaryUntilItEnds) {
  const fs::path d = fresh_dir("over");
  const Scene first = load_scene_from_string(std::string(kScene), "over.toml", {});
  ASSERT_EQ(run(first, d, 1, false), 0);
  ASSERT_TRUE(bed_ready(d));
  const Scene other = load_scene_from_string(std::string(kScene), "over.toml", {"bed.seed=6"});
  ASSERT_EQ(run(other, d, 1, false, 200), kExitKilled);  // killed in growth (the hook)
  EXPECT_FALSE(fs::exists(d / "summary.json"));
  EXPECT_FALSE(bed_ready(d));
  fs::remove_all(d);
}

TEST(BedResume, SigkillAtAnyMomentResumesIdentically) {
  // A real kill: a child process runs the scene and is SIGKILLed once its
  // checkpoint has reached a given step (in growth, in settling), a little
  // after that checkpoint; the parent proves the kill came mid-run, then resumes.
  const std::string text = std::string(kScene) + "\n";
  Scene scene = load_scene_from_string(text, "resume.toml", {"bed.count=2000", "bed.size=[0.02,0.02,0.04]",
                                                             "growth.steps=400", "settle.steps=800",
                                                             "output.checkpoint_every=100"});
  const std::int64_t total = 1200;
  const fs::path full = fresh_dir("sig-full");
  ASSERT_EQ(run(scene, full, 2, false), 0);
  for (const std::int64_t kill_after : {100, 600}) {
    SCOPED_TRACE(kill_after);
    const fs::path d = fresh_dir("sig" + std::to_string(kill_after));
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      const int rc = run(scene, d, 1, false);
      ::_exit(rc);
    }
    std::int64_t last_step = -1;  // none yet
    fs::file_time_type last_time{};
    auto checkpoint_step = [&]() {  // decoded only when the file changed
      std::error_code ec;
      const auto t = fs::last_write_time(d / "checkpoint.bin", ec);
      if (ec || t == last_time) return last_step;
      try {
        last_step = bed::read_checkpoint(d / "checkpoint.bin").counters.step;
        last_time = t;
      } catch (const bed::CheckpointError&) {
      }
      return last_step;
    };
    const auto t0 = std::chrono::steady_clock::now();
    while (checkpoint_step() < kill_after && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    // The kill happened, and before the end: the last checkpoint is short of it.
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the child was not killed";
    last_time = {};
    const std::int64_t at = checkpoint_step();
    ASSERT_GE(at, kill_after);
    ASSERT_LT(at, total) << "the child had finished before the kill";
    ASSERT_EQ(run(scene, d, 2, true), 0);
    expect_same_outputs(full, d);
    const auto prov = nlohmann::json::parse(slurp(d / "provenance.json"));
    EXPECT_EQ(prov["resumed_from_step"].get<std::int64_t>(), at);  // it did resume, from there
    fs::remove_all(d);
  }
  fs::remove_all(full);
}

// A finished bed resumed with a longer settle.steps settles on
// (runs/settle_extension.hpp, docs/bed.md "Settling a bed further"): its
// files are those of a run made with the longer settling from the start
// (the old end, step 600, is on the sample grid and on vtk_every), and
// provenance names the settle.steps it was resumed from. A bed past the
// end of a shorter settling is refused.
TEST(BedResume, SettlingFurtherGivesTheFilesOfALongerSettlingFromTheStart) {
  const Scene shorter = load_scene_from_string(kScene, "resume.toml");
  const Scene longer = load_scene_from_string(kScene, "resume.toml", {"settle.steps=500"});
  const fs::path direct = fresh_dir("settle-direct"), further = fresh_dir("settle-further");
  ASSERT_EQ(run(longer, direct, 2, false), 0);
  ASSERT_EQ(run(shorter, further, 1, false), 0);
  ASSERT_EQ(bed::read_checkpoint(further / "checkpoint.bin").counters.step, 600) << "the shorter bed finished";
  ASSERT_EQ(run(longer, further, 2, true), 0);
  EXPECT_EQ(bed::read_checkpoint(further / "checkpoint.bin").counters.step, 800);
  expect_same_outputs(direct, further);
  const auto prov = nlohmann::json::parse(slurp(further / "provenance.json"));
  EXPECT_EQ(prov["resumed_with_other_settle_steps"], 300);
  EXPECT_EQ(prov["resumed_from_step"], 600);
  EXPECT_TRUE(nlohmann::json::parse(slurp(direct / "provenance.json"))["resumed_with_other_settle_steps"].is_null());
  // settled to step 800: a settling that ends at step 500 cannot continue it
  const Scene too_short = load_scene_from_string(kScene, "resume.toml", {"settle.steps=200"});
  try {
    run(too_short, further, 2, true);
    FAIL() << "a bed past the end of the shorter settling was resumed";
  } catch (const bed::CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be settled less"), std::string::npos) << e.what();
  }
  // another change besides settle.steps is still another scene
  const Scene other = load_scene_from_string(kScene, "resume.toml", {"settle.steps=700", "bed.seed=6"});
  EXPECT_THROW(run(other, further, 2, true), bed::CheckpointError);
  fs::remove_all(direct);
  fs::remove_all(further);
}

// A checkpoint that decodes (its checksum recomputed, as another writer's
// would be) is still refused when a value later code relies on is wrong:
// duplicate ids, history offsets that decrease or do not span it, a partner
// id out of range, a non-finite position, a non-positive radius — each named.
TEST(BedResume, ACheckpointWhoseValuesTheEngineCannotUseIsRefusedNamingWhy) {
  const Scene scene = load_scene_from_string(kScene, "resume.toml");
  const fs::path d = fresh_dir("values");
  ASSERT_EQ(run(scene, d, 1, false, 500), kExitKilled);  // in settling: contacts in the history
  const fs::path file = d / "checkpoint.bin";
  const bed::Checkpoint good = bed::read_checkpoint(file);
  ASSERT_GT(good.history.size(), 2u);
  const auto refused = [&](const char* what, auto edit) {
    bed::Checkpoint c = good;
    edit(c);
    bed::write_checkpoint(d / "edited.bin", c);
    try {
      bed::read_checkpoint(d / "edited.bin");
      ADD_FAILURE() << "accepted a checkpoint where " << what;
    } catch (const bed::CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  refused("a particle id appears twice", [](bed::Checkpoint& c) { c.state.id[1] = c.state.id[0]; });
  refused("offsets decrease", [](bed::Checkpoint& c) {
    auto& o = c.history.offset;
    const auto at = std::adjacent_find(o.begin(), o.end(), [](bed::Index a, bed::Index b) { return b > a; });
    ASSERT_NE(at, o.end());
    *(at + 1) = *at - 1;  // the next owner's entries start before this one's
  });
  refused("do not span it", [](bed::Checkpoint& c) { c.history.offset.back() += 1; });
  refused("partner id is out of range",
          [](bed::Checkpoint& c) { c.history.partner_id[0] = static_cast<bed::Index>(c.state.id.size()); });
  refused("is not finite", [](bed::Checkpoint& c) { c.state.x[3].z() = std::nan(""); });
  refused("not a positive finite number", [](bed::Checkpoint& c) { c.state.radius[2] = 0.0; });
  EXPECT_NO_THROW(bed::read_checkpoint(file));  // the untouched file decodes
  fs::remove_all(d);
}

TEST(BedResume, RefusesAnotherSceneAndDamagedFiles) {
  const Scene scene = load_scene_from_string(kScene, "resume.toml");
  const fs::path d = fresh_dir("refuse");
  ASSERT_EQ(run(scene, d, 2, false, 200), kExitKilled);
  // another scene (one value changed)
  const Scene other = load_scene_from_string(kScene, "other.toml", {"bed.seed=6"});
  try {
    run(other, d, 2, true);
    FAIL() << "a checkpoint of another scene was accepted";
  } catch (const bed::CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("another scene"), std::string::npos) << e.what();
  }
  // other physics-relevant build options (as if built with -ffast-math):
  // refused unless resume_any_build (docs/reliability.md)
  {
    bed::Checkpoint c = bed::read_checkpoint(d / "checkpoint.bin");
    std::string fast = physics_build_options();
    ASSERT_NE(fast.find("fast_math=0"), std::string::npos) << fast;
    fast.replace(fast.find("fast_math=0"), 11, "fast_math=1");
    c.physics = fast;
    bed::write_checkpoint(d / "checkpoint.bin", c);
    try {
      run(scene, d, 2, true);
      FAIL() << "a checkpoint of other physics-relevant build options was accepted";
    } catch (const bed::CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find("--resume-any-build"), std::string::npos) << e.what();
    }
  }
  // another format (the u32 after the magic): refused
  {
    std::string bytes = slurp(d / "checkpoint.bin");
    const std::uint32_t other = bed::kCheckpointFormat + 1;
    std::memcpy(bytes.data() + std::string("IMPACTDEM-BED-CHECKPOINT\n").size(), &other, sizeof other);
    std::ofstream(d / "checkpoint.bin", std::ios::binary | std::ios::trunc) << bytes;
    try {
      run(scene, d, 2, true);
      FAIL() << "a checkpoint of another format was accepted";
    } catch (const bed::CheckpointError& e) {
      EXPECT_NE(std::string(e.what()).find("checkpoint format " + std::to_string(other)), std::string::npos)
          << e.what();
    }
  }
  // damaged: one byte flipped, then truncated
  {
    ASSERT_EQ(run(scene, d, 2, false, 200), kExitKilled);
    std::string bytes = slurp(d / "checkpoint.bin");
    bytes[bytes.size() / 2] ^= 0x5a;
    std::ofstream(d / "checkpoint.bin", std::ios::binary | std::ios::trunc) << bytes;
    EXPECT_THROW(run(scene, d, 2, true), bed::CheckpointError);
    std::ofstream(d / "checkpoint.bin", std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 3);
    EXPECT_THROW(run(scene, d, 2, true), bed::CheckpointError);
  }
  fs::remove_all(d);
  // no checkpoint at all
  EXPECT_THROW(run(scene, fresh_dir("none"), 2, true), bed::CheckpointError);
}

// A checkpoint of another build identity with the same physics-relevant
// options (a rebuild) resumes, with a warning on stderr and provenance's
// note; same code here, so the files are still those of an uninterrupted
// run — the note only says that this is not promised.
TEST(BedResume, AnotherBuildResumesWithAWarningAndANote) {
  const Scene scene = load_scene_from_string(kScene, "resume.toml");
  const fs::path full = fresh_dir("build-full"), d = fresh_dir("build");
  ASSERT_EQ(run(scene, full, 1, false), 0);
  ASSERT_EQ(run(scene, d, 1, false, 400), kExitKilled);
  bed::Checkpoint c = bed::read_checkpoint(d / "checkpoint.bin");
  const std::string other = "impactdem 0.0.1 (somebody else; GNU 99.0.0;  -O3 -DNDEBUG)";
  c.build = other;
  bed::write_checkpoint(d / "checkpoint.bin", c);
  ::testing::internal::CaptureStderr();
  const int rc = run(scene, d, 1, true);
  const std::string err = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(rc, 0) << err;
  EXPECT_NE(err.find("written by another build"), std::string::npos) << err;
  EXPECT_NE(err.find(other), std::string::npos) << err;
  const auto note = nlohmann::json::parse(slurp(d / "provenance.json"))["resumed_with_other_build"];
  ASSERT_TRUE(note.is_object()) << note;
  EXPECT_EQ(note["checkpoint_build"], other);
  EXPECT_EQ(note["this_build"], build_identity());
  EXPECT_NE(note["note"].get<std::string>().find("not promised"), std::string::npos);
  expect_same_outputs(full, d);
  EXPECT_TRUE(nlohmann::json::parse(slurp(full / "provenance.json"))["resumed_with_other_build"].is_null());
  fs::remove_all(full);
  fs::remove_all(d);
}
