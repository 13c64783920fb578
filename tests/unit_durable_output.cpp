// Durable output (docs/reliability.md): a write that fails — a full disk, an
// unwritable directory — is an error naming the file, exits non-zero, leaves
// no temporary behind and the previous version of every file intact.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/output_dir.hpp"

#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace impactdem;

namespace {

using impactdem::test::Result;
using impactdem::test::sh;
using impactdem::test::slurp;

// Names in `dir` that look like a temporary of write_file_atomic.
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> t;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) t.push_back(e.path().string());
  return t;
}

// One grain dropped on the floor: trajectory.csv, summary.json, provenance.json.
const char* kDrop = R"([run]
duration = 0.002
[output]
interval = 1e-5
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
[[particle]]
position = [0.0, 0.0, 0.0011]
velocity = [0.0, 0.0, -0.5]
radius = 1e-3
density = 200.0
)";

class Durable : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("impactdem_durable_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "drop.toml") << kDrop;
  }
  void TearDown() override { fs::remove_all(dir_); }
  Result run(const fs::path& out, const std::string& env = "", const std::string& extra = "") {
    return sh(env + " " + IMPACTDEM_EXE + " run " + (dir_ / "drop.toml").string() + " -o " + out.string() + " " + extra);
  }
  fs::path dir_;
};

}  // namespace

TEST_F(Durable, ReplacesWholeAndLeavesNoTemporary) {
  write_file_atomic(dir_ / "a.txt", "first");
  write_file_atomic(dir_ / "a.txt", "second version");
  EXPECT_EQ(slurp(dir_ / "a.txt"), "second version");
  EXPECT_TRUE(temporaries(dir_).empty());
}

TEST_F(Durable, UnwritableDirectoryNamesThePathAndKeepsNothingHalfWritten) {
  // A regular file where the directory should be: refused even for root
  // (permission bits do not stop root).
  std::ofstream(dir_ / "not-a-dir") << "x";
  try {
    write_file_atomic(dir_ / "not-a-dir" / "summary.json", "{}");
    FAIL() << "wrote into a file";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find((dir_ / "not-a-dir" / "summary.json").string()), std::string::npos) << m;
    EXPECT_NE(m.find("Not a directory"), std::string::npos) << m;
  }
  EXPECT_EQ(slurp(dir_ / "not-a-dir"), "x");
}

// The test seam IMPACTDEM_FAIL_WRITE_AFTER=3: the run's first three file
// writes (run.json, trajectory.csv and its metadata) succeed, the fourth
// (provenance.json, before the summary) fails half-way with ENOSPC, as on a
// full disk.
TEST_F(Durable, InjectedFullDiskFailsTheRunAndLeavesNoHalfFile) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(run(out).code, 0);
  const std::string trajectory = slurp(out / "trajectory.csv");
  // A longer scene into the same directory (--force: the earlier run's
  // files go first), its provenance failing.
  const Result r = run(out, "IMPACTDEM_FAIL_WRITE_AFTER=3", "--force --set run.duration=0.003");
  EXPECT_NE(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("cannot write " + (out / "provenance.json").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_TRUE(temporaries(out).empty());
  EXPECT_NE(slurp(out / "trajectory.csv"), trajectory);  // the second write did happen (the seam counted right)
  EXPECT_FALSE(fs::exists(out / "provenance.json"));      // the failed one left no half file
  EXPECT_FALSE(fs::exists(out / "summary.json"));         // and no summary vouches for the new trajectory
}

// A real full disk: a 64 KiB tmpfs (needs mount(2), i.e. root with
// CAP_SYS_ADMIN; skipped elsewhere — the injected failure above covers the path).
// summary.json is the completion marker: a run that fails at its N-th write,
// for every N before the first that completes, never leaves a summary beside
// a missing provenance.json, nor an impact's summary beside its checkpoint
// (a bed, then an impact on it, in one run: both directories checked).
TEST_F(Durable, AFailedWriteAtAnyPointNeverLeavesASummaryThatVouchesForMissingFiles) {
  std::ofstream(dir_ / "impact.toml") << impactdem::test::kTinyImpactScene;
  const std::string shorter = " --set growth.steps=300 --set settle.steps=300 --set impact.steps=200";
  int failed_runs = 0;
  for (int n = 0; n < 200; ++n) {
    const fs::path out = dir_ / ("out" + std::to_string(n));
    const Result r = sh("IMPACTDEM_FAIL_WRITE_AFTER=" + std::to_string(n) + " " + IMPACTDEM_EXE + " run " +
                        (dir_ / "impact.toml").string() + " -o " + out.string() + shorter + " -q");
    if (r.code == 0) break;
    ++failed_runs;
    EXPECT_NE(r.output.find("cannot write"), std::string::npos) << "write " << n << ": " << r.output;
    for (const fs::path& d : {out / "bed", out}) {
      if (!fs::exists(d / "summary.json")) continue;
      EXPECT_TRUE(fs::exists(d / "provenance.json")) << "write " << n << ": " << d << " has a summary, no provenance";
    }
    if (fs::exists(out / "summary.json")) {
      EXPECT_FALSE(fs::exists(out / "checkpoint.bin")) << "write " << n << ": a summary beside the impact's checkpoint";
    }
    fs::remove_all(out);
  }
  // the bed and the impact write more than a dozen files: each was a failure point
  EXPECT_GT(failed_runs, 12);
  EXPECT_LT(failed_runs, 200) << "no run completed";
}

TEST_F(Durable, RealFullDiskOnASmallTmpfs) {
  const fs::path mnt = dir_ / "tiny";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (" << std::strerror(errno) << ")";
  const fs::path out = mnt / "out";
  const Result small = run(out);  // ≈ 20 KB of trajectory: fits
  const bool had_trajectory = fs::exists(out / "trajectory.csv");
  // 0.2 s of trajectory (≈ 2 MB) cannot fit (--force: the small run's files go first)
  const Result big = run(out, "", "--force --set run.duration=0.2");
  const bool has_trajectory = fs::exists(out / "trajectory.csv");
  const auto left = temporaries(out);
  ::umount(mnt.c_str());
  ASSERT_EQ(small.code, 0) << small.output;
  EXPECT_NE(big.code, 0) << big.output;
  EXPECT_NE(big.output.find("cannot write " + (out / "trajectory.csv").string()), std::string::npos) << big.output;
  EXPECT_NE(big.output.find("No space left on device"), std::string::npos) << big.output;
  EXPECT_TRUE(had_trajectory);
  EXPECT_FALSE(has_trajectory) << "a trajectory.csv that did not fit is there";
  EXPECT_TRUE(left.empty());
}

// A kill -9 during a write leaves a temporary nothing could remove; the next
// run in the directory removes those of dead processes of this host, and
// leaves a live process's (or another host's) alone.
TEST_F(Durable, StaleTemporariesOfDeadProcessesAreRemovedByTheNextRun) {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  const pid_t dead = ::fork();
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const fs::path out = dir_ / "out";
  fs::create_directories(out / "vtk");
  const std::string h = host;
  const fs::path stale = out / (".series.csv.tmp." + h + "." + std::to_string(dead) + ".3");
  const fs::path stale_vtk = out / "vtk" / (".bed_0.vtp.tmp." + h + "." + std::to_string(dead) + ".0");
  const fs::path live = out / (".summary.json.tmp." + h + "." + std::to_string(::getpid()) + ".0");
  const fs::path other_host = out / (".summary.json.tmp.some-other-host." + std::to_string(dead) + ".0");
  for (const auto& p : {stale, stale_vtk, live, other_host}) std::ofstream(p) << "half";
  ASSERT_EQ(run(out).code, 0);
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_FALSE(fs::exists(stale_vtk));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_TRUE(fs::exists(other_host));
}
