// What made an output directory (docs/reliability.md, "What made a
// directory"): run.json and the summary's "files", the refusal of an -o that
// holds another run's files unless --resume or --force, and the readers
// (bed_ready, the impact's bed check, fit) that refuse files their summary
// does not vouch for.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "runs/impact_run.hpp"
#include "runs/output_record.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using impactdem::test::sh;
using impactdem::test::slurp;

namespace {

// FNV-1a 64 written out here (h₀ = 0xcbf29ce484222325; per byte h = (h ⊕ b) ·
// 0x100000001b3), as 16 hex digits: the record's hashes checked against the
// published algorithm, not against the project's own function.
std::string fnv1a_hex(const std::string& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const unsigned char b : bytes) h = (h ^ b) * 0x100000001b3ULL;
  char out[17];
  std::snprintf(out, sizeof out, "%016llx", static_cast<unsigned long long>(h));
  return out;
}

class OutputRecord : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("impactdem_record_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "impact.toml") << impactdem::test::kTinyImpactScene;
    // the same grains without the impact: a bed scene
    std::string bed = impactdem::test::kTinyImpactScene;
    bed.erase(bed.find("[projectile]"), bed.find("[output]") - bed.find("[projectile]"));
    std::ofstream(dir_ / "bed.toml") << bed;
  }
  void TearDown() override { fs::remove_all(dir_); }
  impactdem::test::Result run(const std::string& scene, const fs::path& out, const std::string& extra = "") const {
    return sh(std::string(IMPACTDEM_EXE) + " run " + (dir_ / scene).string() + " -o " + out.string() +
              " --threads 1 -q " + extra);
  }
  static nlohmann::json json(const fs::path& p) { return nlohmann::json::parse(slurp(p)); }
  fs::path dir_;
};

}  // namespace

// run.json names the kind, the scene (and its hash) and the build; the
// summary repeats the hash and lists every other file with its size and
// FNV-1a, computed here from the files themselves.
TEST_F(OutputRecord, TheRecordAndTheSummaryNameTheRunAndItsFiles) {
  const fs::path out = dir_ / "o";
  ASSERT_EQ(run("impact.toml", out).code, 0);
  const auto rec = json(out / "run.json"), bed_rec = json(out / "bed" / "run.json");
  EXPECT_EQ(rec["kind"], "impact");
  EXPECT_EQ(bed_rec["kind"], "bed");
  const std::string resolved = rec["scene_resolved"];
  const std::string hash = fnv1a_hex(resolved);
  EXPECT_EQ(rec["scene_hash"], hash);
  EXPECT_EQ(json(out / "summary.json")["scene_hash"], hash);
  EXPECT_EQ(resolved, json(out / "provenance.json")["scene_resolved"]);
  const auto files = json(out / "summary.json")["files"];
  ASSERT_TRUE(files.contains("series.csv"));
  EXPECT_TRUE(files.contains("splash.csv"));
  EXPECT_FALSE(files.contains("provenance.json"));
  EXPECT_FALSE(files.contains("bed/checkpoint.bin")) << "the bed is its own run";
  for (const auto& [name, f] : files.items()) {
    const std::string bytes = slurp(out / name);
    EXPECT_EQ(f["bytes"], bytes.size()) << name;
    EXPECT_EQ(f["fnv1a"], fnv1a_hex(bytes)) << name;
  }
  EXPECT_TRUE(json(out / "bed" / "summary.json")["files"].contains("checkpoint.bin"));
}

// `run -o DIR` over another run's files: refused (nothing changed), unless
// --resume (same scene only) or --force (files removed first).
TEST_F(OutputRecord, AnotherRunsFilesAreRefusedUnlessResumeOrForce) {
  const fs::path out = dir_ / "o";
  ASSERT_EQ(run("bed.toml", out).code, 0);
  const std::string summary = slurp(out / "summary.json");

  auto again = run("bed.toml", out);
  EXPECT_EQ(again.code, 1) << again.output;
  EXPECT_NE(again.output.find("holds the files of a finished bed run"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("--resume"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("--force"), std::string::npos) << again.output;
  EXPECT_EQ(slurp(out / "summary.json"), summary) << "a refusal changed the directory";

  auto other = run("impact.toml", out);
  EXPECT_EQ(other.code, 1) << other.output;
  EXPECT_NE(other.output.find("it is of a bed run, this scene makes a impact run"), std::string::npos) << other.output;
  EXPECT_FALSE(fs::exists(out / "bed")) << "the refused impact started its bed";

  auto edited = run("bed.toml", out, "--resume --set bed.seed=12");
  EXPECT_EQ(edited.code, 1) << edited.output;
  EXPECT_NE(edited.output.find("from another scene: [bed] seed = 11 (the run's) against seed = 12 (this scene's)"),
            std::string::npos)
      << edited.output;
  EXPECT_EQ(slurp(out / "summary.json"), summary);

  // settling the bed further: the one edit --resume takes (docs/bed.md)
  auto further = run("bed.toml", out, "--resume --set settle.steps=4500");
  EXPECT_EQ(further.code, 0) << further.output;
  EXPECT_EQ(json(out / "summary.json")["steps"], 5500);

  std::ofstream(out / "notes.txt") << "mine\n";  // not a run file: kept
  auto forced = run("bed.toml", out, "--force --set bed.seed=12");
  ASSERT_EQ(forced.code, 0) << forced.output;
  EXPECT_EQ(json(out / "summary.json")["steps"], 5000);
  EXPECT_NE(json(out / "run.json")["scene_resolved"].get<std::string>().find("seed = 12"), std::string::npos);
  EXPECT_EQ(slurp(out / "notes.txt"), "mine\n");

  auto both = run("bed.toml", out, "--force --resume");
  EXPECT_NE(both.code, 0) << "--force and --resume together must be refused";
}

// --force on an impact keeps DIR/bed when it is this scene's finished bed
// (it is the bed a fresh run would grow, byte for byte), and replaces it
// when it is another scene's.
TEST_F(OutputRecord, ForceKeepsOnlyThisScenesFinishedBed) {
  const fs::path out = dir_ / "o";
  ASSERT_EQ(run("impact.toml", out).code, 0);
  const auto kept = fs::last_write_time(out / "bed" / "checkpoint.bin");
  fs::remove(out / "summary.json");  // the impact's own files go either way
  auto forced = run("impact.toml", out, "--force --set projectile.speed=0.6");
  ASSERT_EQ(forced.code, 0) << forced.output;
  EXPECT_EQ(fs::last_write_time(out / "bed" / "checkpoint.bin"), kept) << "this scene's bed was not kept";
  EXPECT_EQ(json(out / "summary.json")["projectile"]["speed"], 0.6);

  auto reseeded = run("impact.toml", out, "--force --set bed.seed=12");
  ASSERT_EQ(reseeded.code, 0) << reseeded.output;
  EXPECT_NE(json(out / "bed" / "run.json")["scene_resolved"].get<std::string>().find("seed = 12"), std::string::npos)
      << "another scene's bed was kept";
}

// A finished file that is not the one its summary vouches for is refused by
// every reader: fit (series.csv), bed_ready (a missing file), the impact's
// bed check (a checkpoint of other contents, same size).
TEST_F(OutputRecord, ReadersRefuseFilesTheirSummaryDoesNotVouchFor) {
  const fs::path out = dir_ / "o";
  ASSERT_EQ(run("impact.toml", out).code, 0);
  ASSERT_EQ(sh(std::string(IMPACTDEM_EXE) + " fit " + out.string() + " -o " + (dir_ / "f").string()).code, 0);

  std::ofstream(out / "series.csv", std::ios::app) << "0,0,0\n";
  auto fit = sh(std::string(IMPACTDEM_EXE) + " fit " + out.string() + " -o " + (dir_ / "f2").string());
  EXPECT_EQ(fit.code, 1) << fit.output;
  EXPECT_NE(fit.output.find("series.csv has"), std::string::npos) << fit.output;

  const fs::path bed = out / "bed";
  EXPECT_TRUE(impactdem::bed_ready(bed));
  std::string ck = slurp(bed / "checkpoint.bin");
  ck[ck.size() / 2] ^= 1;  // same size, other contents
  std::ofstream(bed / "checkpoint.bin", std::ios::binary) << ck;
  EXPECT_TRUE(impactdem::bed_ready(bed)) << "bed_ready checks sizes only";
  ASSERT_EQ(sh("mkdir -p " + (dir_ / "o2").string() + " && cp -r " + bed.string() + " " + (dir_ / "o2").string()).code,
            0);
  auto impact = run("impact.toml", dir_ / "o2", "--resume --set projectile.speed=0.6");
  EXPECT_NE(impact.code, 0) << impact.output;
  EXPECT_NE(impact.output.find("checkpoint.bin is not the file its summary.json vouches for"), std::string::npos)
      << impact.output;

  fs::remove(bed / "profile.csv");
  EXPECT_FALSE(impactdem::bed_ready(bed));
  EXPECT_NE(impactdem::bed_not_ready(bed)->find("profile.csv is missing"), std::string::npos);
}
