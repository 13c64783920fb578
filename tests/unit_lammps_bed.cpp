// A bed from LAMMPS (docs/bed.md "A bed from LAMMPS"): the data file
// export-lammps writes reads back to the same bits (positions, velocities,
// spins), bad files are refused naming file and line, a scene's keys the
// file decides are refused, the impact from an exported start begins where
// the impact on the bed itself begins, and the LAMMPS deck's damping is the
// law's dashpot for each pair's m*.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/lammps_deck.hpp"
#include "io/lammps_export.hpp"
#include "scene/lammps_data.hpp"
#include "scene/scene.hpp"
#include "scene/scene_error.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
using namespace impactdem;
using impactdem::test::sh;
using impactdem::test::slurp;

namespace {

fs::path work_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("impactdem_lammps_bed_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string refusal_of(const fs::path& file, const std::string& text) {
  std::ofstream(file) << text;
  try {
    read_lammps_data(file);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "(read without a refusal)";
}

}  // namespace

TEST(LammpsBed, ExportedDataReadsBackBitForBit) {
  bed::BedState s;
  s.resize(3);
  for (int k = 0; k < 3; ++k) {
    s.id[k] = 2 - k;
    s.radius[k] = 1e-3;
    s.x[k] = Vec3(0.001 + 0.1 / 3.0 * k * 0.07, 0.0123456789012345 * (k + 1), 0.002 + 1e-3 / 7.0 * k);
    s.v[k] = Vec3(0.1 / 3.0, -2.0 / 7.0, 1e-17 * k);
    s.w[k] = Vec3(1.0 / 3.0, 0.0, -5.5 * k);
  }
  s.update_index_of_id();
  bed::Projectile p;
  p.radius = 7.5e-3;
  p.x = Vec3(0.0375, 0.0375, 0.3);
  p.v = Vec3(0.0, 0.0, -1.73);
  const fs::path d = work_dir("roundtrip");
  std::ofstream(d / "bed.data") << bed::lammps_data(s, bed::PeriodicBox{0.075, 0.075, 0.25}, 200.0, "t", &p, 6394.0);
  const LammpsData r = read_lammps_data(d / "bed.data");
  ASSERT_EQ(r.atoms.size(), 4u);
  EXPECT_TRUE(r.has_velocities);
  EXPECT_EQ(r.hi[0], 0.075);
  for (int id = 0; id < 3; ++id) {
    const LammpsAtom& a = r.atoms[id];
    const int i = s.index_of_id[id];
    EXPECT_EQ(a.id, id + 1);
    EXPECT_EQ(a.type, 1);
    EXPECT_EQ(a.diameter, 2e-3);
    EXPECT_EQ(a.density, 200.0);
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(a.x[c], s.x[i][c]);
      EXPECT_EQ(a.v[c], s.v[i][c]);
      EXPECT_EQ(a.w[c], s.w[i][c]);
    }
  }
  EXPECT_EQ(r.atoms[3].type, 2);
  EXPECT_EQ(r.atoms[3].density, 6394.0);
  EXPECT_EQ(r.atoms[3].v.z(), -1.73);
  fs::remove_all(d);
}

TEST(LammpsBed, BadFilesAreRefusedNamingFileAndLine) {
  const fs::path d = work_dir("bad");
  const std::string head = "title\n\n2 atoms\n1 atom types\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms # sphere\n\n";
  const fs::path f = d / "b.data";
  EXPECT_NE(refusal_of(f, head + "1 1 0.002 200 0.5 0.5 0.5\n1 1 0.002 200 0.5 0.5 0.6\n").find(":12: atom id 1 appears twice"),
            std::string::npos);
  EXPECT_NE(refusal_of(f, head + "1 1 0.002 200 0.5 0.5 0.5\n2 3 0.002 200 0.5 0.5 0.6\n").find(":12: atom 2: type 3"),
            std::string::npos);
  EXPECT_NE(refusal_of(f, head + "1 1 0.002 200 0.5 0.5 0.5\n2 1 -0.002 200 0.5 0.5 0.6\n").find("must be > 0"),
            std::string::npos);
  EXPECT_NE(refusal_of(f, head + "1 1 0.002 200 0.5 0.5 0.5\n2 1 0.002 200 0.5 nan 0.6\n").find("\"nan\" is not a finite number"),
            std::string::npos);
  EXPECT_NE(refusal_of(f, head + "1 1 0.002 200 0.5 0.5 0.5\n").find("the header says 2 atoms, Atoms has 1"),
            std::string::npos);
  EXPECT_NE(refusal_of(f, head + "1 1 0.002 200 0.5 0.5 0.5\n2 1 0.002 200 0.5 0.5 0.6\n\nVelocities\n\n1 0 0 0 0 0 0\n")
                .find("Velocities has 1 lines for 2 atoms"),
            std::string::npos);
  EXPECT_NE(refusal_of(f, head + "1 1 0.002 200 0.5 0.5 1.5\n2 1 0.002 200 0.5 0.5 0.6\n").find("z outside"),
            std::string::npos);
  EXPECT_NE(refusal_of(f, head + "1 1 0.002 200 0.5 0.5 0.5\n2 1 0.002 200 0.5 0.5 0.6\n\nMasses\n\n1 1.0\n")
                .find("only Atoms and Velocities are read"),
            std::string::npos);
  fs::remove_all(d);
}

// The keys the file decides are refused; the path is taken relative to the
// scene's directory and written absolute into the resolved scene.
TEST(LammpsBed, TheFileDecidesCountRadiusDensityAndSize) {
  const fs::path d = work_dir("scene");
  std::ofstream(d / "b.data") << "t\n\n2 atoms\n1 atom types\n0 0.02 xlo xhi\n0 0.03 ylo yhi\n0 0.05 zlo zhi\n\n"
                                 "Atoms # sphere\n\n1 1 0.003 250 0.005 0.005 0.0015\n2 1 0.003 250 0.01 0.01 0.0045\n";
  const Scene s = load_scene_from_string("[bed]\nfrom_lammps = \"b.data\"\n[growth]\nsteps = 0\n",
                                         (d / "bed.toml").string());
  ASSERT_TRUE(s.bed && s.bed->lammps);
  EXPECT_EQ(s.bed->count, 2);
  EXPECT_EQ(s.bed->radius, 1.5e-3);
  EXPECT_EQ(s.bed->density, 250.0);
  EXPECT_EQ(s.bed->size, Vec3(0.02, 0.03, 0.05));
  EXPECT_NE(s.resolved_toml.find("from_lammps = \"" + (d / "b.data").string() + "\""), std::string::npos)
      << s.resolved_toml;
  try {
    load_scene_from_string("[bed]\nfrom_lammps = \"b.data\"\ncount = 2\n", (d / "bed.toml").string());
    FAIL() << "count beside from_lammps was taken";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("count: comes from the from_lammps file"), std::string::npos) << e.what();
  }
  // grains of two diameters: the bed's grains share one radius
  std::ofstream(d / "two.data") << "t\n\n2 atoms\n1 atom types\n0 0.02 xlo xhi\n0 0.03 ylo yhi\n0 0.05 zlo zhi\n\n"
                                   "Atoms # sphere\n\n1 1 0.002 250 0.005 0.005 0.001\n2 1 0.003 250 0.01 0.01 0.0015\n";
  try {
    load_scene_from_string("[bed]\nfrom_lammps = \"two.data\"\n", (d / "bed.toml").string());
    FAIL() << "grains of two diameters were taken";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("must have one diameter (atom 2: 0.0030000000000000001 m"), std::string::npos)
        << e.what();
  }
  fs::remove_all(d);
}

// The deck's damping: LAMMPS mass_velocity damping is η_n0 m*, so
// η_n0 = 2ζ√(k_n/m*) for each pair's m* gives the law's dashpot c = 2ζ√(m* k_n).
TEST(LammpsBed, TheDeckDampsEachPairWithTheLawsDashpot) {
  const Scene s = load_scene_from_string(
      "[contact]\nmodel = \"spring_dashpot\"\nkn = 2000.0\nkt = 1500.0\nrestitution = 0.5\nmu = 0.3\n"
      "[integrator]\ndt = 2e-6\n[run]\nduration = 1e-3\n[[particle]]\nposition = [0.0, 0.0, 0.0]\nradius = 1e-3\ndensity = 200.0\n",
      "sd.toml");
  LammpsDeckInputs in;
  in.data_file = "start.data";
  in.grain_mass = 8e-7;
  in.projectile_mass = 1e-2;
  in.projectile_id = 1101;
  in.steps = 4000;
  in.dump_every = 200;
  const std::string deck = lammps_impact_deck(s, in);
  // ζ(e = 0.5) = ln 2/√(π² + ln² 2) = 0.21545376…
  const double zeta = std::log(2.0) / std::sqrt(M_PI * M_PI + std::log(2.0) * std::log(2.0));
  char want[200];
  std::snprintf(want, sizeof want, "pair_coeff      1 1 hooke 2000 %.17g damping mass_velocity tangential linear_history 1500 0 0.29999999999999999",
                2.0 * zeta * std::sqrt(2000.0 / 4e-7));
  EXPECT_NE(deck.find(want), std::string::npos) << deck;
  EXPECT_NE(deck.find("timestep        1.9999999999999999e-06"), std::string::npos) << deck;
  EXPECT_NE(deck.find("variable        zp equal z[1101]"), std::string::npos) << deck;
  EXPECT_NE(deck.find("run             4000"), std::string::npos) << deck;
  const std::string particle = "[run]\nduration = 1e-3\n[[particle]]\nposition = [0.0, 0.0, 0.0]\nradius = 1e-3\ndensity = 200.0\n";
  const Scene hertz = load_scene_from_string("[contact]\nmodel = \"hertz_mindlin\"\n" + particle, "h.toml");
  EXPECT_THROW(lammps_impact_deck(hertz, in), std::invalid_argument);
}

// The paper law's deck: the project's styles (lammps/src) with the scene's
// k_n, k_s, γ_n, μ, one law for every pair and the floor.
TEST(LammpsBed, ThePaperLawsDeckUsesTheProjectsStyles) {
  const Scene s = load_scene_from_string(
      "[contact]\nkn = 1000.0\nks = 800.0\ngamma_n = 0.6\nmu = 0.1\n[run]\nduration = 1e-3\n"
      "[[particle]]\nposition = [0.0, 0.0, 0.0]\nradius = 1e-3\ndensity = 200.0\n", "p.toml");
  LammpsDeckInputs in;
  in.data_file = "start.data";
  in.projectile_id = 7;
  in.steps = 10;
  const std::string deck = lammps_impact_deck(s, in);
  EXPECT_NE(deck.find("pair_style      impactdem/paper 1000 800 0.59999999999999998 0.10000000000000001\n"
                      "pair_coeff      * *\n"), std::string::npos) << deck;
  EXPECT_NE(deck.find("fix             floor all wall/impactdem/paper 1000 800 0.59999999999999998 "
                      "0.10000000000000001 zplane 0.0 NULL\n"), std::string::npos) << deck;
  EXPECT_EQ(deck.find("granular"), std::string::npos) << deck;
}

// export-lammps --scene writes the start of the scene's impact on a settled
// bed; an impact from that file (from_lammps, its projectile type 2) begins
// where the impact on the bed itself begins: the same first row of
// series.csv (projectile, depth from the same surface, grain kinetic energy).
TEST(LammpsBed, AnImpactFromAnExportedStartBeginsWhereTheBedsImpactBegins) {
  const fs::path d = work_dir("impact");
  std::ofstream(d / "impact.toml") << impactdem::test::kTinyImpactScene;
  const std::string exe = IMPACTDEM_EXE;
  ASSERT_EQ(sh(exe + " run " + (d / "impact.toml").string() + " -o " + (d / "direct").string() + " -q --threads 1").code, 0);
  const auto exported = sh(exe + " export-lammps " + (d / "direct" / "bed").string() + " -o " + (d / "start.data").string() +
                           " --scene " + (d / "impact.toml").string());
  ASSERT_EQ(exported.code, 0) << exported.output;
  std::ofstream(d / "from.toml") << "[bed]\nfrom_lammps = \"start.data\"\n[growth]\nsteps = 0\n[settle]\nsteps = 0\n"
                                    "[projectile]\n[impact]\nsteps = 3000\nsplash_time = 0.005\n[output]\ninterval = 1e-4\n";
  const auto from = sh(exe + " run " + (d / "from.toml").string() + " -o " + (d / "from").string() + " -q --threads 1");
  ASSERT_EQ(from.code, 0) << from.output;
  auto second_line = [](const std::string& csv) {
    const auto a = csv.find('\n') + 1;
    return csv.substr(a, csv.find('\n', a) - a);
  };
  EXPECT_EQ(second_line(slurp(d / "from" / "series.csv")), second_line(slurp(d / "direct" / "series.csv")));
  // the keys the file decides are refused for the projectile too
  std::ofstream(d / "bad.toml") << "[bed]\nfrom_lammps = \"start.data\"\n[growth]\nsteps = 0\n[projectile]\nspeed = 1.0\n"
                                   "[impact]\nsteps = 10\n";
  const auto bad = sh(exe + " run " + (d / "bad.toml").string() + " -o " + (d / "bad").string() + " -q");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.output.find("speed: comes from the from_lammps file's projectile"), std::string::npos) << bad.output;
  EXPECT_FALSE(fs::exists(d / "bad"));
  fs::remove_all(d);
}
