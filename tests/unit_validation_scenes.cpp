// Each validation/<case>/scene.toml describes the same setup as its case in
// src/validation/contact_cases.cpp: loaded with the scene loader and turned
// into a few-body system by make_system, it must give the case's contact
// law, gravity, walls, particles (masses and inertias included) and a run
// at least as long as the case's. (The two are written independently: the
// TOML with literal numbers, the case from the paper's constants.)
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "fewbody/system.hpp"
#include "scene/scene.hpp"
#include "validation/contact_cases.hpp"

using namespace impactdem;
namespace fs = std::filesystem;

namespace {

const fs::path kValidationDir = fs::path(IMPACTDEM_SOURCE_DIR) / "validation";

// The TOML spells numbers as decimal literals (8.501e-3), the case computes
// them (R + R_p + 1e-6): equal up to a few ulps of the larger.
void expect_close(double toml, double code, const std::string& what) {
  EXPECT_LE(std::abs(toml - code), 1e-13 * std::max({std::abs(toml), std::abs(code), 1e-300})) << what;
}
void expect_close(const Vec3& toml, const Vec3& code, const std::string& what) {
  for (int d = 0; d < 3; ++d) expect_close(toml[d], code[d], what + "[" + std::to_string(d) + "]");
}

// Every law's cases: the paper's (validation/<case>/) and the others'
// (validation/<law>-<case>/).
std::vector<ContactCase> all_cases() {
  std::vector<ContactCase> all;
  for (ContactModel m : kContactModels)
    for (ContactCase& c : law_contact_cases(m)) all.push_back(std::move(c));
  return all;
}

}  // namespace

TEST(ValidationScenes, EveryCaseHasAFolderAndEveryFolderACase) {
  std::set<std::string> cases, folders;
  for (const ContactCase& c : all_cases()) cases.insert(c.name);
  for (const auto& entry : fs::directory_iterator(kValidationDir))
    if (entry.is_directory()) folders.insert(entry.path().filename().string());
  EXPECT_EQ(cases, folders);
}

TEST(ValidationScenes, EachSceneDescribesItsCase) {
  for (const ContactCase& c : all_cases()) {
    SCOPED_TRACE(c.name);
    const fs::path file = kValidationDir / c.name / "scene.toml";
    ASSERT_TRUE(fs::exists(file)) << file;
    const Scene scene = load_scene(file.string());
    ASSERT_TRUE(scene.is_explicit());
    const FewBodySystem sys = make_system(scene);
    const FewBodyState initial = make_initial_state(scene);

    EXPECT_EQ(sys.contact.kn, c.system.contact.kn);
    EXPECT_EQ(sys.contact.ks, c.system.contact.ks);
    EXPECT_EQ(sys.contact.gamma_n, c.system.contact.gamma_n);
    EXPECT_EQ(sys.contact.mu, c.system.contact.mu);
    const LawSelection& a = sys.law;
    const LawSelection& b = c.system.law;
    EXPECT_EQ(a.model, b.model);
    EXPECT_EQ(a.spring_dashpot.kn, b.spring_dashpot.kn);
    EXPECT_EQ(a.spring_dashpot.kt, b.spring_dashpot.kt);
    EXPECT_EQ(a.spring_dashpot.restitution, b.spring_dashpot.restitution);
    EXPECT_EQ(a.spring_dashpot.mu, b.spring_dashpot.mu);
    EXPECT_EQ(a.spring_dashpot.tangential_damping, b.spring_dashpot.tangential_damping);
    EXPECT_EQ(a.hertz_mindlin.youngs_modulus, b.hertz_mindlin.youngs_modulus);
    EXPECT_EQ(a.hertz_mindlin.poisson_ratio, b.hertz_mindlin.poisson_ratio);
    EXPECT_EQ(a.hertz_mindlin.restitution, b.hertz_mindlin.restitution);
    EXPECT_EQ(a.hertz_mindlin.mu, b.hertz_mindlin.mu);
    EXPECT_EQ(a.walton_braun.k_load, b.walton_braun.k_load);
    EXPECT_EQ(a.walton_braun.k_unload, b.walton_braun.k_unload);
    EXPECT_EQ(a.walton_braun.kt, b.walton_braun.kt);
    EXPECT_EQ(a.walton_braun.mu, b.walton_braun.mu);
    expect_close(sys.gravity, c.system.gravity, "gravity");

    ASSERT_EQ(sys.walls.size(), c.system.walls.size());
    for (std::size_t w = 0; w < sys.walls.size(); ++w) {
      expect_close(sys.walls[w].point, c.system.walls[w].point, "wall point");
      expect_close(sys.walls[w].normal, c.system.walls[w].normal, "wall normal");
    }

    ASSERT_EQ(sys.size(), c.system.size());
    for (std::size_t i = 0; i < sys.size(); ++i) {
      const std::string p = "particle " + std::to_string(i) + " ";
      expect_close(sys.radius[i], c.system.radius[i], p + "radius");
      expect_close(sys.mass[i], c.system.mass[i], p + "mass");
      expect_close(sys.inertia[i], c.system.inertia[i], p + "inertia");
      EXPECT_EQ(sys.is_fixed(static_cast<int>(i)), c.system.is_fixed(static_cast<int>(i))) << p << "fixed";
      expect_close(initial.x[i], c.initial.x[i], p + "position");
      expect_close(initial.v[i], c.initial.v[i], p + "velocity");
      expect_close(initial.w[i], c.initial.w[i], p + "angular velocity");
    }

    // The scene's duration is the case's, rounded up (its README says by how much).
    EXPECT_GE(scene.run.duration, c.duration);
    EXPECT_LE(scene.run.duration, 2.0 * c.duration);
    if (c.output_interval > 0.0) expect_close(scene.output.interval, c.output_interval, "output interval");
  }
}
