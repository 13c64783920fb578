// The benchmark's outputs (not its speed: timings are not tests): bench.json,
// the LAMMPS data file of its bed, and the bed reused on the second run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "bench/bench.hpp"

using namespace impactdem;
using namespace impactdem::bed;

TEST(Bench, WritesBenchJsonAndTheLammpsBedAndReusesIt) {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("impactdem-bench-" + std::to_string(::getpid()));
  fs::remove_all(d);
  BenchOptions o;
  o.grains = 3000;
  o.steps = 20;
  o.warmup = 10;
  o.repeats = 1;
  o.threads = 2;
  o.prep_growth = 150;
  o.prep_settle = 150;
  o.out_dir = d;
  o.progress = false;
  ASSERT_EQ(run_bench(o, "test"), 0);
  std::ifstream in(d / "bench.json");
  const auto j = nlohmann::json::parse(in);
  for (const char* k : {"particle_steps_per_second", "bytes_per_particle", "neighbors_per_particle", "grains"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["grains"], 3000);
  EXPECT_LT(j["bytes_per_particle"].get<double>(), 1024.0);
  EXPECT_TRUE(fs::exists(d / "bed.lammps.data"));
  EXPECT_TRUE(j["bed_prepared_now"].get<bool>());
  ASSERT_EQ(run_bench(o, "test"), 0);  // the second time the bed is reused
  std::ifstream in2(d / "bench.json");
  EXPECT_FALSE(nlohmann::json::parse(in2)["bed_prepared_now"].get<bool>());
  o.grains = 500;  // too few for the box
  EXPECT_THROW(run_bench(o, "test"), std::runtime_error);
  fs::remove_all(d);
}
