// Sweeps under kill -9 and concurrency (docs/reliability.md): a bed killed
// before its first checkpoint recovers; a lock wait says why and gives up
// after its timeout; workers die with their parent; two sweeps on one
// directory, and GNU parallel over --case ids beside --jobs 2, run every case
// exactly once with the results of a plain sweep.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "checkpoint/checkpoint.hpp"
#include "runs/impact_checkpoint.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;

namespace {

using impactdem::test::slurp;

// The tiny impact scene of unit_sweep, with VTK snapshots.
const std::string kScene = std::string(impactdem::test::kTinyImpactScene) + "vtk_every = 1000\n";

const char* kSweep = R"([sweep]
scene = "bed.toml"
[[grid]]
projectile_density = [3000.0, 4500.0, 6394.0]
speed = [0.5]
grain_density = [200.0]
)";

const std::vector<std::string> kCases = {"rho0200-m0.20g-u0.50", "rho0200-m0.29g-u0.50", "rho0200-m0.42g-u0.50"};

int sh(const std::string& cmd, std::string* out = nullptr) {
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  char buf[4096];
  std::string o;
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) o.append(buf, n);
  const int st = pclose(p);
  if (out) *out = o;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

pid_t start(const std::string& cmd) {
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), nullptr);
    _exit(127);
  }
  return pid;
}

// Lines "TIME EVENT ID host pid" of DIR/ledger.txt, counted by "EVENT ID".
std::map<std::string, int> ledger(const fs::path& dir) {
  std::map<std::string, int> n;
  std::istringstream in(slurp(dir / "ledger.txt"));
  std::string time, event, id, rest;
  while (in >> time >> event >> id && std::getline(in, rest)) ++n[event + " " + id];
  return n;
}

bool alive(pid_t pid) {  // a zombie (not reaped by its new parent) counts as gone
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return false;
  std::string line;
  std::getline(stat, line);
  const auto close = line.rfind(')');
  return close != std::string::npos && line.size() > close + 2 && line[close + 2] != 'Z';
}

std::vector<pid_t> children_of(pid_t parent) {
  std::vector<pid_t> kids;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state;
    long ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent) kids.push_back(std::stoi(name));
  }
  return kids;
}

class SweepSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("impactdem_sweep_safety_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "bed.toml") << kScene;
    std::ofstream(dir_ / "sweep.toml") << kSweep;
    // passive waiting: OpenMP's spinning barriers crawl on a loaded machine
    ::setenv("OMP_WAIT_POLICY", "passive", 1);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string sweep(const fs::path& out) const {
    return std::string(IMPACTDEM_EXE) + " sweep " + (dir_ / "sweep.toml").string() +
           " -o " + out.string() + " --threads 1";
  }
  // Every case finished once, as in a plain one-process sweep into `ref`.
  void expect_every_case_once_as_in(const fs::path& out, const fs::path& ref) {
    const auto n = ledger(out);
    EXPECT_EQ(n.count("start-bed rho0200") ? n.at("start-bed rho0200") : 0, 1) << slurp(out / "ledger.txt");
    for (const auto& c : kCases) {
      SCOPED_TRACE(c);
      EXPECT_EQ(n.count("start " + c) ? n.at("start " + c) : 0, 1) << slurp(out / "ledger.txt");
      EXPECT_EQ(n.count("end " + c) ? n.at("end " + c) : 0, 1);
      const fs::path a = out / "runs" / c, b = ref / "runs" / c;
      EXPECT_EQ(slurp(a / "series.csv"), slurp(b / "series.csv"));
      EXPECT_EQ(slurp(a / "splash.csv"), slurp(b / "splash.csv"));
      auto ja = nlohmann::json::parse(slurp(a / "summary.json")), jb = nlohmann::json::parse(slurp(b / "summary.json"));
      for (auto* j : {&ja, &jb})
        for (const char* k : {"wall_seconds", "particle_steps_per_second", "bed_dir"}) j->erase(k);
      EXPECT_EQ(ja, jb);
    }
    EXPECT_EQ(slurp(out / "beds" / "rho0200" / "checkpoint.bin"), slurp(ref / "beds" / "rho0200" / "checkpoint.bin"));
  }
  // One case at 5 m/s (the projectile is in the grains well before step
  // 1200) with an impact checkpoint every 333 steps; returns its id.
  std::string write_fast_sweep() const {
    std::ofstream(dir_ / "bed.toml") << kScene << "checkpoint_every = 333\n";
    std::ofstream(dir_ / "fast.toml") << "[sweep]\nscene = \"bed.toml\"\n[[grid]]\nprojectile_density = [6394.0]\n"
                                         "speed = [5.0]\ngrain_density = [200.0]\n";
    return "rho0200-m0.42g-u5.00";
  }
  std::string fast_sweep(const fs::path& out, const std::string& extra) const {
    return std::string(IMPACTDEM_EXE) + " sweep " + (dir_ / "fast.toml").string() + " -o " + out.string() +
           " --threads 1" + extra;
  }
  // The impact step of a case's checkpoint (−1: none, or not readable yet).
  static std::int64_t checkpoint_step(const fs::path& run) {
    try {
      return impactdem::read_impact_checkpoint(run / impactdem::kImpactCheckpointFile).impact.impact_step;
    } catch (const impactdem::bed::CheckpointError&) {
      return -1;
    }
  }
  fs::path dir_;
};

}  // namespace

// Killed before the bed's first checkpoint (checkpoints are off by default:
// only the final one), the bed directory holds vtk/ and nothing to resume
// from. It must start afresh: "resuming" it fails ("no checkpoint to resume
// from"), and every case on it would be skipped on every retry.
TEST_F(SweepSafety, BedKilledBeforeItsFirstCheckpointStartsAfresh) {
  const fs::path out = dir_ / "s";
  const pid_t pid = start(sweep(out) + " --quiet --bed rho0200 >/dev/null 2>&1");
  const fs::path bed = out / "beds" / "rho0200";
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(bed / "vtk") && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the bed finished before the kill";
  ASSERT_FALSE(fs::exists(bed / "checkpoint.bin"));
  ASSERT_FALSE(fs::is_empty(bed));
  std::string log;
  EXPECT_EQ(sh(sweep(out), &log), 0) << log;
  for (const auto& c : kCases) EXPECT_TRUE(fs::exists(out / "runs" / c / "summary.json")) << c << "\n" << log;
  EXPECT_EQ(ledger(out)["start-bed rho0200"], 2);  // the killed start, and the fresh one
}

// A bed whose lock another process holds: the waiter says what it waits for
// and who holds it, and gives up after --lock-timeout with an error.
TEST_F(SweepSafety, LockWaitSaysWhyAndGivesUpAfterItsTimeout) {
  const fs::path out = dir_ / "s";
  fs::create_directories(out / "beds");
  const int fd = ::open((out / "beds" / "rho0200.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX), 0);
  const std::string holder = "otherhost 4242 2026-01-01T00:00:00Z\n";
  ASSERT_EQ(::write(fd, holder.data(), holder.size()), static_cast<ssize_t>(holder.size()));
  std::string log;
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = sh(sweep(out) + " --bed rho0200 --lock-timeout 2", &log);
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ::close(fd);
  EXPECT_NE(rc, 0) << log;
  EXPECT_GE(waited, 2.0);
  EXPECT_LT(waited, 30.0);
  EXPECT_NE(log.find("waiting for bed rho0200: " + (out / "beds" / "rho0200.lock").string() +
                     " is held by otherhost 4242"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("gave up waiting for bed rho0200 after 2 s"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "beds" / "rho0200" / "checkpoint.bin"));
  // Released (the holder gone): the same command goes through.
  EXPECT_EQ(sh(sweep(out) + " --quiet --bed rho0200 --lock-timeout 2", &log), 0) << log;
}

// `sweep --jobs 2` killed with SIGKILL: its workers go with it (else a rerun
// would start their cases a second time beside them).
TEST_F(SweepSafety, WorkersDieWithTheirParent) {
  const fs::path out = dir_ / "s";
  // Without the tie, the bed worker would go on and finish the bed (≈ 1 s):
  // either it is still alive after 5 s or the bed's summary appears.
  const pid_t parent = start(sweep(out) + " --quiet --jobs 2 >/dev/null 2>&1");
  std::vector<pid_t> workers;
  const auto t0 = std::chrono::steady_clock::now();
  while ((workers = children_of(parent)).empty() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_FALSE(workers.empty()) << "no worker started";
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // past the worker's start-up
  ::kill(parent, SIGKILL);
  ::waitpid(parent, nullptr, 0);
  ASSERT_FALSE(fs::exists(out / "beds" / "rho0200" / "summary.json")) << "the bed finished before the kill";
  const auto t1 = std::chrono::steady_clock::now();
  for (const pid_t w : workers) {
    while (alive(w) && std::chrono::steady_clock::now() - t1 < std::chrono::seconds(5))
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_FALSE(alive(w)) << "worker " << w << " outlived its parent";
    if (alive(w)) ::kill(w, SIGKILL);
  }
  EXPECT_FALSE(fs::exists(out / "beds" / "rho0200" / "summary.json")) << "a worker went on with the bed";
}

TEST_F(SweepSafety, TwoSweepsOnOneDirectoryRunEveryCaseOnce) {
  const fs::path ref = dir_ / "ref", out = dir_ / "s";
  std::string log;
  ASSERT_EQ(sh(sweep(ref) + " --quiet", &log), 0) << log;
  const pid_t a = start(sweep(out) + " --quiet > " + (dir_ / "a.log").string() + " 2>&1");
  const pid_t b = start(sweep(out) + " --quiet > " + (dir_ / "b.log").string() + " 2>&1");
  int sa = 0, sb = 0;
  ::waitpid(a, &sa, 0);
  ::waitpid(b, &sb, 0);
  EXPECT_TRUE(WIFEXITED(sa) && WEXITSTATUS(sa) == 0) << slurp(dir_ / "a.log");
  EXPECT_TRUE(WIFEXITED(sb) && WEXITSTATUS(sb) == 0) << slurp(dir_ / "b.log");
  expect_every_case_once_as_in(out, ref);
}

// The GNU parallel recipe of docs/impact.md (here on one host) beside a
// `--jobs 2` sweep of the same directory.
TEST_F(SweepSafety, GnuParallelBesideJobs2RunsEveryCaseOnce) {
  if (sh("command -v parallel") != 0) GTEST_SKIP() << "GNU parallel is not installed (scripts/setup-deps.sh installs it)";
  const fs::path ref = dir_ / "ref", out = dir_ / "s";
  std::string log;
  ASSERT_EQ(sh(sweep(ref) + " --quiet", &log), 0) << log;
  const std::string exe = IMPACTDEM_EXE, file = (dir_ / "sweep.toml").string();
  const std::string recipe = exe + " sweep " + file + " --list | parallel --will-cite --jobs 2 \"" +
                             exe + " sweep " + file + " -o " + out.string() + " --case {} --threads 1 --quiet\"";
  const pid_t a = start(sweep(out) + " --quiet --jobs 2 > " + (dir_ / "a.log").string() + " 2>&1");
  const pid_t b = start("sh -c '" + recipe + "' > " + (dir_ / "b.log").string() + " 2>&1");
  int sa = 0, sb = 0;
  ::waitpid(a, &sa, 0);
  ::waitpid(b, &sb, 0);
  EXPECT_TRUE(WIFEXITED(sa) && WEXITSTATUS(sa) == 0) << slurp(dir_ / "a.log");
  EXPECT_TRUE(WIFEXITED(sb) && WEXITSTATUS(sb) == 0) << slurp(dir_ / "b.log");
  expect_every_case_once_as_in(out, ref);
}

// A sweep killed (SIGKILL) during an impact case resumes that case from its
// impact checkpoint: the kill is proven to have landed mid-impact (the
// process died of the signal; the case's checkpoint is short of the end; no
// summary), the rerun's ledger says "resume", the case's provenance names the
// checkpoint's step, and its results are those of an uninterrupted sweep.
// At 5 m/s the projectile is in the grains well before the kill point
// (tests/unit_impact_resume.cpp).
TEST_F(SweepSafety, ImpactKilledMidCaseResumesFromItsCheckpoint) {
  const std::string id = write_fast_sweep();
  auto sweep_of = [&](const fs::path& out) { return fast_sweep(out, ""); };
  const fs::path ref = dir_ / "ref", out = dir_ / "s", run = out / "runs" / id;
  ASSERT_EQ(sh(sweep_of(ref) + " --quiet"), 0);
  ASSERT_EQ(sh(sweep_of(out) + " --quiet --bed rho0200"), 0);  // the bed first: the kill lands in the case
  auto step = [&] { return checkpoint_step(run); };
  const pid_t pid = start(sweep_of(out) + " --quiet --case " + id + " >/dev/null 2>&1");
  int status = 0;
  pid_t ended = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (step() < 1200 && (ended = ::waitpid(pid, &status, WNOHANG)) == 0 &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  std::this_thread::sleep_for(std::chrono::milliseconds(15));
  if (ended == 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
  }
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << "the case was not killed";
  const std::int64_t at = step();
  ASSERT_GE(at, 1200);
  ASSERT_LT(at, 3000) << "the case had finished before the kill";
  ASSERT_FALSE(fs::exists(run / "summary.json"));
  std::string log;
  // A checkpoint the case may not resume (here: of other physics-relevant
  // build options) fails the case with the refusal and the file to remove.
  {
    const fs::path ck = run / impactdem::kImpactCheckpointFile;
    const std::string kept = slurp(ck);
    impactdem::bed::Checkpoint c = impactdem::bed::read_checkpoint(ck);
    c.physics = "fast_math=1";
    impactdem::bed::write_checkpoint(ck, c);
    EXPECT_NE(sh(sweep_of(out), &log), 0) << log;
    EXPECT_NE(log.find("physics-relevant"), std::string::npos) << log;
    EXPECT_NE(log.find("remove " + ck.string()), std::string::npos) << log;
    std::ofstream(ck, std::ios::binary | std::ios::trunc) << kept;
  }
  ASSERT_EQ(sh(sweep_of(out), &log), 0) << log;  // the same sweep command again
  EXPECT_NE(log.find("resuming case " + id), std::string::npos) << log;
  const auto n = ledger(out);
  EXPECT_EQ(n.count("start " + id) ? n.at("start " + id) : 0, 1) << slurp(out / "ledger.txt");
  EXPECT_EQ(n.count("resume " + id) ? n.at("resume " + id) : 0, 2) << slurp(out / "ledger.txt");  // refused, then done
  EXPECT_EQ(n.count("failed " + id) ? n.at("failed " + id) : 0, 1) << slurp(out / "ledger.txt");
  EXPECT_EQ(n.count("end " + id) ? n.at("end " + id) : 0, 1) << slurp(out / "ledger.txt");
  EXPECT_EQ(nlohmann::json::parse(slurp(run / "provenance.json"))["resumed_from_step"], at);
  EXPECT_FALSE(fs::exists(run / impactdem::kImpactCheckpointFile)) << "a finished case keeps its checkpoint";
  const fs::path a = ref / "runs" / id;
  EXPECT_EQ(slurp(a / "series.csv"), slurp(run / "series.csv"));
  EXPECT_EQ(slurp(a / "splash.csv"), slurp(run / "splash.csv"));
  EXPECT_EQ(slurp(a / "impact.pvd"), slurp(run / "impact.pvd"));
  auto ja = nlohmann::json::parse(slurp(a / "summary.json")), jb = nlohmann::json::parse(slurp(run / "summary.json"));
  for (auto* j : {&ja, &jb})
    for (const char* k : {"wall_seconds", "particle_steps_per_second", "bed_dir"}) j->erase(k);
  EXPECT_EQ(ja, jb);
}

// SIGTERM to a `sweep --jobs 2` (a cluster's time limit) is passed on to its
// workers: the running case stops at a step boundary with its checkpoint
// (ledger "stopped", no summary), the sweep exits 143 — not ended by the
// signal, which would have killed the workers with it — and the same command
// resumes the case to the results of an uninterrupted sweep.
TEST_F(SweepSafety, Jobs2PassesSigtermToItsWorkersWhichStopWithACheckpoint) {
  const std::string id = write_fast_sweep();
  auto sweep_of = [&](const fs::path& out) { return fast_sweep(out, " --jobs 2"); };
  const fs::path ref = dir_ / "ref", out = dir_ / "s", run = out / "runs" / id;
  ASSERT_EQ(sh(sweep_of(ref) + " --quiet"), 0);
  auto step = [&] { return checkpoint_step(run); };
  const pid_t pid = start(sweep_of(out) + " --quiet > " + (dir_ / "a.log").string() + " 2>&1");
  int status = 0;
  pid_t ended = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (step() < 333 && (ended = ::waitpid(pid, &status, WNOHANG)) == 0 &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ASSERT_EQ(ended, 0) << "the sweep ended before the signal: " << slurp(dir_ / "a.log");
  ::kill(pid, SIGTERM);
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 143) << "status " << status << ": " << slurp(dir_ / "a.log");
  EXPECT_NE(slurp(dir_ / "a.log").find("passing it to 1 workers"), std::string::npos) << slurp(dir_ / "a.log");
  const std::int64_t at = step();
  ASSERT_GE(at, 333);
  ASSERT_LT(at, 3000) << "the case had finished before the signal";
  ASSERT_FALSE(fs::exists(run / "summary.json"));
  auto n = ledger(out);
  EXPECT_EQ(n.count("stopped " + id) ? n.at("stopped " + id) : 0, 1) << slurp(out / "ledger.txt");
  std::string log;
  ASSERT_EQ(sh(sweep_of(out), &log), 0) << log;
  n = ledger(out);
  EXPECT_EQ(n.count("resume " + id) ? n.at("resume " + id) : 0, 1) << slurp(out / "ledger.txt");
  EXPECT_EQ(nlohmann::json::parse(slurp(run / "provenance.json"))["resumed_from_step"], at);
  const fs::path a = ref / "runs" / id;
  EXPECT_EQ(slurp(a / "series.csv"), slurp(run / "series.csv"));
  EXPECT_EQ(slurp(a / "impact.pvd"), slurp(run / "impact.pvd"));
}
