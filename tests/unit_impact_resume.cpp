// Impact checkpoints and resume (docs/impact.md "Checkpoints and resume",
// docs/reliability.md): an impact killed at any moment — in process at
// chosen steps, or by SIGKILL from outside — resumes from its last impact
// checkpoint to series.csv, summary.json (but its wall-time fields) and every
// other file identical to an uninterrupted run, on another thread count too;
// a checkpoint of another build resumes with a warning and a provenance note,
// one of other physics-relevant build options or another format is refused.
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
#include <thread>

#include <nlohmann/json.hpp>

#include "checkpoint/checkpoint.hpp"
#include "io/exit_codes.hpp"
#include "runs/impact_checkpoint.hpp"
#include "runs/impact_run.hpp"
#include "scene/scene.hpp"

#include "test_support.hpp"

using namespace impactdem;
namespace fs = std::filesystem;

namespace {

using impactdem::test::sh;
using impactdem::test::slurp;

// The tiny impact (test_support.hpp) with checkpoints every 333 steps (bed
// phases too; not a multiple of the 20-step sample interval, so resumes
// start between samples), snapshots, and the projectile at 5 m/s: in the unsettled tiny
// bed a flier lifts its start ≈ 3.5 cm above the surface, and at 0.5 m/s it
// would not reach a grain within its 3000 steps; at 5 m/s it meets fliers
// from step ≈ 60 on and ploughs ≈ 3 cm deep, touching up to 8 grains (and
// the floor's neighbourhood), so the checkpoints carry its contact history.
std::string tiny_impact_scene() {
  std::string s = std::string(impactdem::test::kTinyImpactScene) + "checkpoint_every = 333\nvtk_every = 1000\n";
  s.replace(s.find("speed = 0.5"), 11, "speed = 5.0");
  return s;
}
const std::string kScene = tiny_impact_scene();
constexpr std::int64_t kCheckpointEvery = 333;
constexpr std::int64_t kBedSteps = 5000;  // its growth + settle steps

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("impactdem-impact-resume-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  return d;
}

RunOptions options(const fs::path& dir, int threads, bool resume) {
  RunOptions o;
  o.out_dir = dir;
  o.threads = threads;
  o.resume = resume;
  o.progress = false;
  return o;
}

int impact(const Scene& scene, const fs::path& bed, const fs::path& dir, int threads, bool resume,
           std::int64_t kill_after = -1) {
  ImpactRunHooks h;
  h.kill_after_step = kill_after;
  return run_impact_from_bed(scene, bed, options(dir, threads, resume), h);
}

// The step of the bed checkpoint in DIR (−1: none, or not readable yet).
std::int64_t bed_checkpoint_step(const fs::path& dir) {
  try {
    return bed::read_checkpoint(dir / "checkpoint.bin").counters.step;
  } catch (const bed::CheckpointError&) {
    return -1;
  }
}

// The impact step of DIR's impact checkpoint (−1: none, or not readable yet).
std::int64_t checkpoint_step(const fs::path& dir) {
  try {
    return read_impact_checkpoint(dir / kImpactCheckpointFile).impact.impact_step;
  } catch (const bed::CheckpointError&) {
    return -1;
  }
}

nlohmann::json json_of(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }

// Every file of `a` equals its twin in `b`, byte for byte, except
// provenance.json (times, threads, command line, resume facts) and in each
// summary.json the wall-time fields (wall_seconds, particle_steps_per_second)
// and bed_dir (an absolute path, which differs when the two runs have their
// own beds). Runs of two scenes that must give the same results (with and
// without checkpoints) differ in their record too: run.json and the
// summary's scene_hash are then left out.
enum class Scenes { same, differ };
void expect_same_outputs(const fs::path& a, const fs::path& b, Scenes scenes = Scenes::same) {
  const std::vector<std::string> fa = impactdem::test::regular_files(a), fb = impactdem::test::regular_files(b);
  ASSERT_EQ(fa, fb);
  EXPECT_GT(fa.size(), 5u);
  for (const auto& f : fa) {
    SCOPED_TRACE(f);
    const std::string name = fs::path(f).filename().string();
    if (name == "provenance.json") continue;
    if (name == "run.json" && scenes == Scenes::differ) continue;
    if (name == "summary.json") {
      auto ja = json_of(a / f), jb = json_of(b / f);
      for (auto* j : {&ja, &jb}) {
        for (const char* k : {"wall_seconds", "particle_steps_per_second", "bed_dir"}) j->erase(k);
        if (scenes == Scenes::differ) j->erase("scene_hash");
      }
      EXPECT_EQ(ja, jb);
      continue;
    }
    EXPECT_TRUE(slurp(a / f) == slurp(b / f));
  }
}

// One settled tiny bed for the in-process tests.
class ImpactResume : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    bed_ = new fs::path(fresh_dir("bed"));
    const Scene scene = load_scene_from_string(kScene, "impact.toml");
    ASSERT_EQ(prepare_bed(scene, options(*bed_, 1, false)), 0);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*bed_);
    delete bed_;
  }
  static fs::path* bed_;
};
fs::path* ImpactResume::bed_ = nullptr;

// Killed (in process) and resumed at each kill point; the resumed run's
// provenance names the checkpoint's step, and a finished impact leaves no
// checkpoint behind. One thread: in process, OpenMP's spinning barriers
// crawl on a loaded machine (the resume on another thread count is
// ImpactSigkill's, through the command line with passive waiting).
// (The uninterrupted run stays in last_full_ for the caller to look at.)
fs::path last_full_;
void expect_kills_resume_identically(const Scene& scene, const fs::path& bed,
                                     const std::vector<std::int64_t>& kills, const std::string& tag) {
  const fs::path full = last_full_ = fresh_dir(tag + "-full");
  ASSERT_EQ(impact(scene, bed, full, 1, false), 0);
  EXPECT_FALSE(fs::exists(full / kImpactCheckpointFile)) << "a finished impact keeps its checkpoint";
  for (const std::int64_t kill : kills) {
    SCOPED_TRACE(kill);
    const fs::path d = fresh_dir(tag + "-kill" + std::to_string(kill));
    ASSERT_EQ(impact(scene, bed, d, 1, false, kill), kExitKilled);
    const std::int64_t at = checkpoint_step(d);
    ASSERT_EQ(at, kill / kCheckpointEvery * kCheckpointEvery) << "the last checkpoint is not the one before the kill";
    ASSERT_FALSE(fs::exists(d / "summary.json"));
    ASSERT_EQ(impact(scene, bed, d, 1, true), 0);
    expect_same_outputs(full, d);
    EXPECT_EQ(json_of(d / "provenance.json")["resumed_from_step"], at);
    EXPECT_TRUE(json_of(d / "provenance.json")["resumed_with_other_build"].is_null());
    EXPECT_FALSE(fs::exists(d / kImpactCheckpointFile));
    fs::remove_all(d);
  }
}

}  // namespace

// Kill points: right on a checkpoint before the splash (666), between
// checkpoints after the splash step 1000 (1100: the killed run wrote
// splash.csv after its last checkpoint, 999; the resumed one writes it
// again), and deep in the grains (2900, resumed from 2664, whose checkpoint
// carries the projectile's contact history with grains — checked, so that
// the test covers it).
TEST_F(ImpactResume, KilledImpactsResumeToIdenticalOutputs) {
  const Scene scene = load_scene_from_string(kScene, "impact.toml");
  {
    const fs::path d = fresh_dir("touching");
    ASSERT_EQ(impact(scene, *bed_, d, 1, false, 2664), kExitKilled);
    const bed::Projectile p = read_impact_checkpoint(d / kImpactCheckpointFile).impact.projectile;
    EXPECT_GT(std::count(p.touching.begin(), p.touching.end(), 1), 0) << "no projectile–grain contact at step 2664";
    fs::remove_all(d);
  }
  expect_kills_resume_identically(scene, *bed_, {666, 1100, 2900}, "plain");
  fs::remove_all(last_full_);
}

// The rest rule's memory crosses the resume. Rule (a) with thresholds every
// sample meets holds from the first sample it is fed (step 20, t = 1e-4 s:
// the loop feeds it from the first step after the start); its 0.01 s window
// is full at t = 0.0101 s, step 2020, and time_to_rest = 1e-4 s only if the
// resumed detector remembers where the stretch began. With stop_at_rest the
// run ends there (killed before, at 1300: resumed from 999); without, the verdict found at
// step 2020 is carried by the checkpoint after it (2331; killed at 2500).
TEST_F(ImpactResume, TheRestRuleRemembersAcrossTheResume) {
  for (const bool stop : {true, false}) {
    SCOPED_TRACE(stop);
    const Scene scene = load_scene_from_string(
        kScene, "impact.toml",
        {"impact.rest_speed=100.0", "impact.rest_relative_speed=100.0", "impact.rest_window=0.01",
         std::string("impact.stop_at_rest=") + (stop ? "true" : "false")});
    const std::string tag = stop ? "rest-stop" : "rest-go";
    expect_kills_resume_identically(scene, *bed_, {stop ? 1300 : 2500}, tag);
    const auto s = json_of(last_full_ / "summary.json");
    EXPECT_EQ(s["rest_rule"], "relative_speed");
    EXPECT_DOUBLE_EQ(s["time_to_rest"].get<double>(), 1e-4);
    EXPECT_EQ(s["steps"], stop ? 2020 : 3000);
    fs::remove_all(last_full_);
  }
}

// A sweep's case directory with no impact checkpoint (killed before its
// first one) starts afresh under --resume instead of failing. And the
// checkpoints themselves change nothing: the run without them has the
// files of the run with them (docs/impact.md).
TEST_F(ImpactResume, NoImpactCheckpointStartsAfresh) {
  const Scene scene = load_scene_from_string(kScene, "impact.toml", {"output.checkpoint_every=0"});
  const fs::path full = fresh_dir("nock-full"), d = fresh_dir("nock"), with = fresh_dir("nock-with");
  ASSERT_EQ(impact(scene, *bed_, full, 1, false), 0);
  ASSERT_EQ(impact(scene, *bed_, d, 1, false, 1500), kExitKilled);
  ASSERT_FALSE(fs::exists(d / kImpactCheckpointFile));
  ASSERT_EQ(impact(scene, *bed_, d, 1, true), 0);
  expect_same_outputs(full, d);
  EXPECT_TRUE(json_of(d / "provenance.json")["resumed_from_step"].is_null());
  ASSERT_EQ(impact(load_scene_from_string(kScene, "impact.toml"), *bed_, with, 1, false), 0);
  expect_same_outputs(full, with, Scenes::differ);
  for (const auto& p : {full, d, with}) fs::remove_all(p);
}

namespace {

// A work directory for runs interrupted from outside: the scene, the run
// command (its -o left to append) and an uninterrupted run's files in `full`.
struct InterruptedRuns {
  fs::path work, full;
  std::string run;
  int full_rc = -1;
  std::int64_t impact_end = 0;  // the uninterrupted impact's steps
};
InterruptedRuns interrupted_runs(const std::string& name) {
  InterruptedRuns w;
  w.work = fresh_dir(name);
  fs::create_directories(w.work);
  std::ofstream(w.work / "impact.toml") << kScene;
  // passive waiting: OpenMP's spinning barriers crawl on a loaded machine
  ::setenv("OMP_WAIT_POLICY", "passive", 1);
  w.run = std::string(IMPACTDEM_EXE) + " run " + (w.work / "impact.toml").string() + " -q -o ";
  w.full = w.work / "full";
  w.full_rc = sh(w.run + w.full.string() + " --threads 2").code;
  if (w.full_rc == 0) w.impact_end = json_of(w.full / "summary.json")["steps"].get<std::int64_t>();
  return w;
}

// The step of the phase's last checkpoint in `d`: the bed's (DIR/bed) or the impact's (DIR).
std::int64_t phase_checkpoint_step(const fs::path& d, bool in_bed) {
  return in_bed ? bed_checkpoint_step(d / "bed") : checkpoint_step(d);
}

struct Child {
  pid_t pid = -1;
  bool ended = false;  // it ended by itself before the checkpoint was reached
  int status = 0;      // its wait status, when ended
};

// `RUN d --threads 1` as a child process, waited on until the phase's
// checkpoint has reached `after` steps (or the child ended, or 120 s).
Child run_until_checkpoint(const std::string& run, const fs::path& d, bool in_bed, std::int64_t after) {
  Child c;
  c.pid = ::fork();
  if (c.pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + run + d.string() + " --threads 1 >/dev/null 2>&1").c_str(), nullptr);
    _exit(127);
  }
  const auto t0 = std::chrono::steady_clock::now();
  while (c.pid > 0 && phase_checkpoint_step(d, in_bed) < after &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120)) {
    if (::waitpid(c.pid, &c.status, WNOHANG) == c.pid) {
      c.ended = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return c;
}

// `RUN d --resume` with two threads finishes the phase to `full`'s files,
// and its provenance says it resumed from step `at`.
void expect_resumes_to(const std::string& run, const fs::path& full, const fs::path& d, bool in_bed,
                       std::int64_t at) {
  const auto resumed = sh(run + d.string() + " --threads 2 --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  expect_same_outputs(full, d);
  EXPECT_EQ(json_of((in_bed ? d / "bed" : d) / "provenance.json")["resumed_from_step"], at);
}

}  // namespace

// A real kill: `impactdem run` (bed and impact) SIGKILLed from outside once
// its checkpoint (the bed's in DIR/bed, or the impact's in DIR) has reached
// a given step, a little after it; the test proves the kill came mid-phase
// (the process died of SIGKILL, its last checkpoint is short of the end, no
// summary), then `impactdem run --resume` with two threads finishes it.
TEST(ImpactSigkill, RunKilledAtAnyMomentResumesIdentically) {
  const InterruptedRuns w = interrupted_runs("sigkill");
  ASSERT_EQ(w.full_rc, 0);
  const fs::path &work = w.work, &full = w.full;
  const std::string& run = w.run;
  const std::int64_t impact_end = w.impact_end;
  struct Kill {
    bool in_bed;
    std::int64_t after;  // steps of that phase's checkpoint
  };
  for (const Kill k : {Kill{true, 2000}, Kill{false, 1200}, Kill{false, 2400}}) {
    SCOPED_TRACE(std::string(k.in_bed ? "bed " : "impact ") + std::to_string(k.after));
    const fs::path d = work / ("kill-" + std::to_string(k.in_bed) + "-" + std::to_string(k.after));
    fs::create_directories(d);
    if (!k.in_bed) fs::copy(full / "bed", d / "bed", fs::copy_options::recursive);  // the bed is ready: the kill lands in the impact
    const Child child = run_until_checkpoint(run, d, k.in_bed, k.after);
    ASSERT_GT(child.pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
    int status = child.status;
    if (!child.ended) {
      ::kill(child.pid, SIGKILL);
      ::waitpid(child.pid, &status, 0);
    }
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the child was not killed";
    const std::int64_t at = phase_checkpoint_step(d, k.in_bed);
    ASSERT_GE(at, k.after);
    ASSERT_FALSE(fs::exists(d / "summary.json")) << "the child had finished before the kill";
    ASSERT_LT(at, k.in_bed ? kBedSteps : impact_end) << "the child had finished the phase before the kill";
    expect_resumes_to(run, full, d, k.in_bed, at);
  }
  // the override only goes with --resume
  const auto alone = sh(run + (work / "alone").string() + " --resume-any-build");
  EXPECT_NE(alone.code, 0);
  EXPECT_TRUE(alone.output.find("--resume") != std::string::npos) << alone.output;
  EXPECT_FALSE(fs::exists(work / "alone"));
  fs::remove_all(work);
}

// SIGTERM (a cluster's time limit) and SIGINT (^C) stop the run at its next
// step boundary: it writes a checkpoint there and exits 128 + the signal —
// the exit code proves the signal was handled, not fatal — and `--resume`
// goes on to the files of an uninterrupted run.
TEST(ImpactSigterm, StopsWithACheckpointAndExitCodeAndResumesIdentically) {
  const InterruptedRuns w = interrupted_runs("sigterm");
  ASSERT_EQ(w.full_rc, 0);
  const fs::path &work = w.work, &full = w.full;
  const std::string& run = w.run;
  const std::int64_t impact_end = w.impact_end;
  struct Stop {
    bool in_bed;
    std::int64_t after;  // steps of that phase's checkpoint before the signal
    int signal;
  };
  for (const Stop k : {Stop{true, 2000, SIGTERM}, Stop{false, 1200, SIGTERM}, Stop{false, 2400, SIGINT}}) {
    SCOPED_TRACE(std::string(k.in_bed ? "bed " : "impact ") + std::to_string(k.after) + " signal " +
                 std::to_string(k.signal));
    const fs::path d = work / ("stop-" + std::to_string(k.in_bed) + "-" + std::to_string(k.after));
    fs::create_directories(d);
    if (!k.in_bed) fs::copy(full / "bed", d / "bed", fs::copy_options::recursive);
    const Child child = run_until_checkpoint(run, d, k.in_bed, k.after);
    ASSERT_GT(child.pid, 0);
    ASSERT_FALSE(child.ended) << "the child ended before the signal";
    const std::int64_t before = phase_checkpoint_step(d, k.in_bed);
    ::kill(child.pid, k.signal);
    int status = 0;
    ::waitpid(child.pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << "the signal ended the child instead of stopping it";
    ASSERT_EQ(WEXITSTATUS(status), 128 + k.signal);
    const std::int64_t at = phase_checkpoint_step(d, k.in_bed);
    ASSERT_GE(at, before);
    ASSERT_FALSE(fs::exists(d / "summary.json")) << "the child had finished before the signal";
    ASSERT_LT(at, k.in_bed ? kBedSteps : impact_end);
    expect_resumes_to(run, full, d, k.in_bed, at);
  }
  fs::remove_all(work);
}

namespace {

// DIR's impact checkpoint rewritten with `edit` applied (write_checkpoint
// recomputes the checksum: what another build's file would look like).
template <class Edit>
void rewrite_checkpoint(const fs::path& dir, Edit edit) {
  bed::Checkpoint c = bed::read_checkpoint(dir / kImpactCheckpointFile);
  edit(c);
  bed::write_checkpoint(dir / kImpactCheckpointFile, c);
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

// Another build identity (a rebuild: a new commit, compiler or flags) with
// the same physics-relevant options: resumed, with a warning on stderr and
// provenance's "resumed_with_other_build" note.
TEST_F(ImpactResume, CheckpointOfAnotherBuildResumesWithAWarningAndANote) {
  const Scene scene = load_scene_from_string(kScene, "impact.toml");
  const fs::path d = fresh_dir("other-build");
  ASSERT_EQ(impact(scene, *bed_, d, 1, false, 666), kExitKilled);
  const std::string other = "impactdem 0.0.1 (somebody else; GNU 99.0.0;  -O3 -DNDEBUG)";
  rewrite_checkpoint(d, [&](bed::Checkpoint& c) { c.build = other; });
  ::testing::internal::CaptureStderr();
  const int rc = impact(scene, *bed_, d, 1, true);
  const std::string err = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(rc, 0) << err;
  EXPECT_TRUE(has(err, "written by another build") && has(err, other) && has(err, "not promised")) << err;
  const auto note = json_of(d / "provenance.json")["resumed_with_other_build"];
  ASSERT_TRUE(note.is_object()) << note;
  EXPECT_EQ(note["checkpoint_build"], other);
  EXPECT_EQ(note["this_build"], build_identity());
  EXPECT_EQ(note["same_physics_options"], true);
  EXPECT_TRUE(has(note["note"].get<std::string>(), "bitwise identity to an uninterrupted run is not promised"));
  EXPECT_EQ(json_of(d / "provenance.json")["resumed_from_step"], 666);
  EXPECT_EQ(json_of(d / "summary.json")["status"], "completed");
  fs::remove_all(d);
}

// Other physics-relevant build options (here: as if built with
// -ffast-math) are refused unless resume_any_build (--resume-any-build), and
// another checkpoint format always; a refusal leaves the directory as it was.
TEST_F(ImpactResume, OtherPhysicsOptionsNeedTheOverrideAndAnotherFormatIsRefused) {
  const Scene scene = load_scene_from_string(kScene, "impact.toml");
  const fs::path d = fresh_dir("other-options");
  ASSERT_EQ(impact(scene, *bed_, d, 1, false, 666), kExitKilled);
  std::string fast = physics_build_options();
  ASSERT_TRUE(has(fast, "fast_math=0")) << fast;
  fast.replace(fast.find("fast_math=0"), 11, "fast_math=1");
  rewrite_checkpoint(d, [&](bed::Checkpoint& c) { c.physics = fast; });
  const std::string before = slurp(d / kImpactCheckpointFile);
  try {
    impact(scene, *bed_, d, 1, true);
    FAIL() << "a checkpoint of other physics-relevant options was resumed without the override";
  } catch (const bed::CheckpointError& e) {
    const std::string m = e.what();
    EXPECT_TRUE(has(m, "physics-relevant") && has(m, "fast_math=1") && has(m, "--resume-any-build")) << m;
  }
  EXPECT_EQ(slurp(d / kImpactCheckpointFile), before);
  EXPECT_FALSE(fs::exists(d / "summary.json"));
  // with the override: resumed, with the warning and the note
  RunOptions o = options(d, 1, true);
  o.resume_any_build = true;
  ::testing::internal::CaptureStderr();
  const int rc = run_impact_from_bed(scene, *bed_, o);
  const std::string err = ::testing::internal::GetCapturedStderr();
  ASSERT_EQ(rc, 0) << err;
  EXPECT_TRUE(has(err, "other physics-relevant options") && has(err, "not promised")) << err;
  const auto note = json_of(d / "provenance.json")["resumed_with_other_build"];
  EXPECT_EQ(note["same_physics_options"], false) << note;
  EXPECT_EQ(note["checkpoint_physics_options"], fast);
  // another format: the u32 after the magic (docs/bed.md); refused even with the override
  ASSERT_EQ(impact(scene, *bed_, d, 1, false, 666), kExitKilled);
  std::string bytes = slurp(d / kImpactCheckpointFile);
  const std::size_t format_at = std::string("IMPACTDEM-BED-CHECKPOINT\n").size();
  const std::uint32_t other_format = bed::kCheckpointFormat + 1;
  std::memcpy(bytes.data() + format_at, &other_format, sizeof other_format);
  std::ofstream(d / kImpactCheckpointFile, std::ios::binary | std::ios::trunc) << bytes;
  try {
    run_impact_from_bed(scene, *bed_, o);
    FAIL() << "a checkpoint of another format was resumed";
  } catch (const bed::CheckpointError& e) {
    const std::string m = e.what();
    EXPECT_TRUE(has(m, "checkpoint format " + std::to_string(other_format)) &&
                has(m, "reads format " + std::to_string(bed::kCheckpointFormat)))
        << m;
  }
  // a bed's checkpoint is no impact's
  fs::copy_file(*bed_ / "checkpoint.bin", d / kImpactCheckpointFile, fs::copy_options::overwrite_existing);
  try {
    impact(scene, *bed_, d, 1, true);
    FAIL() << "a bed checkpoint was resumed as an impact";
  } catch (const bed::CheckpointError& e) {
    EXPECT_TRUE(has(e.what(), "not of an impact")) << e.what();
  }
  fs::remove_all(d);
}

// The impact section's codec: every field survives encode → decode (the
// projectile's x_ref and candidate springs included: they decide its next
// list rebuild and forces), the bytes re-encode identically, and a damaged
// section is an error, not a crash.
TEST(ImpactCheckpointCodec, EveryFieldRoundTrips) {
  ImpactProgress r;
  r.surface_height = 0.0331;
  r.start_position = Vec3(0.0075, 0.0075, 0.07);
  r.start_gap = 0.0348;
  bed::Projectile& p = r.projectile;
  p.x = Vec3(1, 2, 3);
  p.v = Vec3(-4, 5, -6);
  p.w = Vec3(7, 8, 9);
  p.f = Vec3(0.1, 0.2, 0.3);
  p.t = Vec3(-0.4, 0.5, 0.6);
  p.radius = 2.5e-3;
  p.mass = 4.2e-4;
  p.inertia = 0.4 * p.mass * p.radius * p.radius;
  p.x_ref = Vec3(1.0001, 2, 3);
  p.candidate_id = {3, 17, 40};
  p.spring = {Vec3(1e-6, 0, 0), Vec3(0, 2e-6, 0), Vec3(0, 0, 3e-6)};
  p.touching = {1, 0, 1};
  p.floor_spring = Vec3(4e-6, 5e-6, 0);
  p.floor_touch = 1;
  r.impact_step = 2331;
  r.max_depth = 0.0123;
  r.series = "t,depth\n0,1\n";
  r.grain_snapshots = {{0, 0.0, "vtk/impact_0000000.vtp"}, {1000, 0.005, "vtk/impact_0001000.vtp"}};
  r.projectile_snapshots = {{1000, 0.005, "vtk/projectile_0001000.vtp"}};
  r.rest.quiet_since = RestSample{1e-4, 0.01, 0.5, 0.25};
  r.rest.recent = {RestSample{1e-4, 0.01, 0.5, 0.25}, RestSample{2e-4, 0.011, 0.4, 0.2}};
  r.rest.verdict = RestVerdict{1e-4, 0.01, "relative_speed"};
  r.energy_reference = 1.25e-2;
  r.energy_scale = 3.5e-3;
  const std::string bytes = encode_impact_progress(r);
  const ImpactProgress d = decode_impact_progress(bytes, "test");
  EXPECT_EQ(encode_impact_progress(d), bytes);
  EXPECT_EQ(d.surface_height, r.surface_height);
  EXPECT_EQ(d.start_position, r.start_position);
  EXPECT_EQ(d.start_gap, r.start_gap);
  const bed::Projectile& q = d.projectile;
  for (const auto& [a, b] : {std::pair{q.x, p.x}, {q.v, p.v}, {q.w, p.w}, {q.f, p.f}, {q.t, p.t}, {q.x_ref, p.x_ref},
                             {q.floor_spring, p.floor_spring}})
    EXPECT_EQ(a, b);
  EXPECT_EQ(q.radius, p.radius);
  EXPECT_EQ(q.mass, p.mass);
  EXPECT_EQ(q.inertia, p.inertia);
  EXPECT_EQ(q.candidate_id, p.candidate_id);
  EXPECT_EQ(q.spring, p.spring);
  EXPECT_EQ(q.touching, p.touching);
  EXPECT_EQ(q.floor_touch, p.floor_touch);
  EXPECT_EQ(d.impact_step, r.impact_step);
  EXPECT_EQ(d.max_depth, r.max_depth);
  EXPECT_EQ(d.series, r.series);
  ASSERT_EQ(d.grain_snapshots.size(), 2u);
  EXPECT_EQ(d.grain_snapshots[1].file, "vtk/impact_0001000.vtp");
  EXPECT_EQ(d.grain_snapshots[1].step, 1000);
  ASSERT_EQ(d.projectile_snapshots.size(), 1u);
  ASSERT_TRUE(d.rest.quiet_since && d.rest.verdict);
  EXPECT_EQ(d.rest.quiet_since->relative_speed, 0.25);
  ASSERT_EQ(d.rest.recent.size(), 2u);
  EXPECT_EQ(d.rest.recent[1].depth, 0.011);
  EXPECT_EQ(d.rest.verdict->rule, "relative_speed");
  EXPECT_EQ(d.energy_reference, 1.25e-2);
  ASSERT_TRUE(d.energy_scale);
  EXPECT_EQ(*d.energy_scale, 3.5e-3);
  for (const std::size_t cut : {std::size_t{0}, std::size_t{7}, bytes.size() / 2, bytes.size() - 1})
    EXPECT_THROW(decode_impact_progress(bytes.substr(0, cut), "test"), bed::CheckpointError) << cut;
  EXPECT_THROW(decode_impact_progress(bytes + "x", "test"), bed::CheckpointError);
}
