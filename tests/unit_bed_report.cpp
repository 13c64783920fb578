// The bed report's measurements: sphere–slab volumes, the packing-fraction
// profile, the free-surface height on a bed of known height and packing, the
// LAMMPS data file, and the VTK files' structure.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "bed/bed_random.hpp"
#include "bed/surface_profile.hpp"
#include "output/lammps_export.hpp"
#include "output/vtk_writer.hpp"
#include "physics/sphere.hpp"
#include <cstring>
#include <unistd.h>

using namespace impactdem;
using namespace impactdem::bed;

TEST(BedSurface, SphereSlabVolumesAddUpToTheSphere) {
  const double r = 1e-3, c = 0.0123;
  double sum = 0.0;
  for (int k = 0; k < 100; ++k) sum += sphere_slab_volume(c, r, k * 0.3e-3, (k + 1) * 0.3e-3);
  // exact up to rounding of ~10 terms: relative 1e-13
  EXPECT_NEAR(sum, sphere_volume(r), 1e-13 * sum);
  // a hemisphere
  EXPECT_NEAR(sphere_slab_volume(c, r, c, 1.0), 0.5 * sphere_volume(r), 1e-22);
  EXPECT_EQ(sphere_slab_volume(c, r, c + r, 1.0), 0.0);
}

TEST(BedSurface, SimpleCubicColumnHasKnownHeightAndFraction) {
  // Simple cubic packing of spheres of radius R with spacing 2R: φ = π/6,
  // layers fill [0, 2R·layers] exactly, so h_s = 2R·layers within a slab.
  const double R = 1e-3;
  const int per = 10, layers = 60;
  BedState s;
  s.resize(per * per * layers);
  Index k = 0;
  for (int l = 0; l < layers; ++l)
    for (int i = 0; i < per; ++i)
      for (int j = 0; j < per; ++j, ++k) {
        s.id[k] = k;
        s.x[k] = Vec3((2 * i + 1) * R, (2 * j + 1) * R, (2 * l + 1) * R);
        s.radius[k] = R;
      }
  s.update_index_of_id();
  const PeriodicBox box{2 * R * per, 2 * R * per, 1.0};
  const PackingProfile p = packing_profile(s, box, 0.5 * R);
  const SurfaceEstimate e = surface_height(p, s, box, R);
  EXPECT_NEAR(e.bulk_fraction, std::numbers::pi / 6.0, 0.01);  // layering averages out over whole layers
  EXPECT_NEAR(e.height, 2 * R * layers, 0.5 * R);
  EXPECT_NEAR(e.global_fraction, std::numbers::pi / 6.0, 0.01);
}

TEST(BedSurface, RandomLooseColumnFindsItsTop) {
  // Grains uniform in [R, h − R] (no layering): the half-bulk crossing sits
  // at h within a grain radius, and a few splashed grains far above do not
  // move it.
  const double R = 1e-3, h = 0.05;
  BedRandom r(1);
  const int n = 20000;
  BedState s;
  s.resize(n + 3);
  for (int k = 0; k < n + 3; ++k) {
    s.id[k] = k;
    s.x[k] = Vec3(0.03 * r.uniform(), 0.03 * r.uniform(), k < n ? R + (h - 2 * R) * r.uniform() : 0.2 + 0.01 * k / n);
    s.radius[k] = R;
  }
  s.update_index_of_id();
  const PeriodicBox box{0.03, 0.03, 1.0};
  const SurfaceEstimate e = surface_height(packing_profile(s, box, 0.5 * R), s, box, R);
  EXPECT_NEAR(e.height, h - R, 1.5 * R);
}

TEST(BedExport, LammpsDataFileFormat) {
  BedState s;
  s.resize(2);
  for (int k = 0; k < 2; ++k) {
    s.id[k] = 1 - k;
    s.radius[k] = 1e-3;
  }
  s.x[0] = Vec3(0.074999, 0.01, 0.001);
  s.x[1] = Vec3(-1e-4, 0.02, 0.0035);  // outside the period: written wrapped
  s.update_index_of_id();
  const std::string d = lammps_data(s, PeriodicBox{0.075, 0.075, 0.25}, 200.0, "test bed");
  std::istringstream in(d);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("LAMMPS data file", 0), 0u);
  EXPECT_NE(d.find("\n2 atoms\n1 atom types\n"), std::string::npos);
  EXPECT_NE(d.find("\n0 0.074999999999999997 xlo xhi\n"), std::string::npos);
  EXPECT_NE(d.find("\nAtoms # sphere\n\n"), std::string::npos);
  // id 1 is the particle with id 0 (index 1), wrapped into [0, L)
  const std::size_t at = d.find("\n1 1 0.002 200 ");
  ASSERT_NE(at, std::string::npos) << d;
  std::istringstream row(d.substr(at + 1));
  int id, type;
  double diameter, density, x, y, z;
  row >> id >> type >> diameter >> density >> x >> y >> z;
  EXPECT_EQ(x, 0.075 - 1e-4);
  EXPECT_EQ(z, 0.0035);
}

TEST(BedVtk, PolyDataHasTheFieldsAndRawAppendedBlocks) {
  BedState s;
  s.resize(3);
  for (int k = 0; k < 3; ++k) {
    s.id[k] = k;
    s.radius[k] = 1e-3;
    s.x[k] = Vec3(k, 0, 0);
  }
  s.update_index_of_id();
  const std::string doc = vtp_document(s, {1, 2, 0}, 0.5);
  for (const char* name : {"\"position\"", "\"radius\"", "\"velocity\"", "\"angular_velocity\"", "\"contact_count\"",
                           "NumberOfPoints=\"3\"", "encoding=\"raw\"", "header_type=\"UInt64\""})
    EXPECT_NE(doc.find(name), std::string::npos) << name;
  // the appended section: '_' then the first block's UInt64 size (3 Int32 ids = 12 bytes)
  const std::size_t us = doc.find('_', doc.find("<AppendedData"));
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, doc.data() + us + 1, 8);
  EXPECT_EQ(bytes, 12u);
  const std::string pvd = pvd_document({{0, 0.0, "vtk/a.vtp"}, {10, 5e-5, "vtk/b.vtp"}});
  EXPECT_NE(pvd.find("timestep=\"5.0000000000000002e-05\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("file=\"vtk/b.vtp\""), std::string::npos);
}

// The benchmark's outputs (not its speed: timings are not tests).
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include "runs/bench.hpp"

TEST(BedBench, WritesBenchJsonAndTheLammpsBedAndReusesIt) {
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
