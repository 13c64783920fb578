// The bed engine with every contact law of the family (physics/contact_laws.hpp,
// docs/bed.md "Contact laws in the bed"): a small bed grows and settles with
// each law to a sane packing without tripping a guard; the state's bits do
// not depend on the thread count, the kernel or the fusing of steps; and
// Walton–Braun's plastic state ξ_m survives neighbour-list rebuilds and a
// checkpoint, so a resumed run continues bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "bed/bed_observables.hpp"
#include "bed/bed_protocol.hpp"
#include "bed/bed_report.hpp"
#include "checkpoint/checkpoint.hpp"
#include "engine/bed_engine.hpp"
#include "engine/pair_kernel.hpp"

using namespace impactdem;
using namespace impactdem::bed;

namespace {

// 1500 grains of the paper's kind (R = 1 mm, 200 kg/m³) in a 2 × 2 cm
// periodic box whose lid height fills φ = 0.55 at full radius:
// H = N (4/3)πR³/(0.55 Lx Ly).
BedSettings small_bed() {
  BedSettings b;
  b.count = 1500;
  b.radius = 1e-3;
  b.density = 200.0;
  const double volume = 1500.0 * 4.0 / 3.0 * std::numbers::pi * 1e-9;
  b.size = Vec3(0.02, 0.02, volume / (0.55 * 0.02 * 0.02));
  b.seed = 31;
  return b;
}

// Each law with its default keys (docs/scenes.md "[contact]"), and the
// spring–dashpot with tangential damping as well.
std::vector<LawSelection> laws() {
  std::vector<LawSelection> v(3);
  v[0].model = ContactModel::spring_dashpot;
  v[0].spring_dashpot.tangential_damping = 0.5;
  v[1].model = ContactModel::hertz_mindlin;
  v[2].model = ContactModel::walton_braun;
  return v;
}

EngineConfig config(const LawSelection& law, int threads, const std::string& kernel = "auto") {
  const BedSettings b = small_bed();
  EngineConfig c = engine_config(b, ContactParams{}, Vec3(0, 0, -9.8), 5e-6, threads, law);
  c.pair_kernel = kernel;
  return c;
}

// Growth then settling, `chunk` steps per advance() call.
void grow_and_settle(BedEngine& e, std::int64_t growth, std::int64_t settle, std::int64_t chunk) {
  const BedSettings b = small_bed();
  for (const BedPhase& ph : bed_phases(b, growth, settle)) {
    enter_phase(e, ph, b);
    e.start_phase();
    for (std::int64_t s = ph.begin; s < ph.end; s += chunk) e.advance(std::min(chunk, ph.end - s));
  }
}

std::uint64_t run_hash(const LawSelection& law, int threads, std::int64_t chunk, const std::string& kernel = "auto") {
  BedEngine e(random_bed(small_bed()), config(law, threads, kernel));
  EXPECT_EQ(e.pair_kernel().model, law.model);
  grow_and_settle(e, 250, 250, chunk);
  return state_hash(e.state(), e.list());
}

}  // namespace

TEST(BedLaws, TheTimeStepIsStableForEachLaw) {
  // dt = 5 µs against each law's stiffest mode at the bed's stiffest contact
  for (const LawSelection& law : laws())
    EXPECT_NO_THROW(check_bed_time_step(small_bed(), ContactParams{}, law, 5e-6, false)) << to_string(law.model);
  // Hertz from the guard's deepest overlap ξ_b = R/2 with R* = R, m* = m/2,
  // a = √(R ξ_b):
  //   normal      ω² = 2E* a/m*,       E* = E/(2(1 − ν²)),  ζ = α(e)/√6
  //   tangential  ω² = 3.5 · 8G* a/m*, G* = E/(4(2 − ν)(1 + ν)), ζ = 0
  //   Δt_crit = min over the modes of 2/(ω(√(1+ζ²) + ζ))
  LawSelection hertz;
  hertz.model = ContactModel::hertz_mindlin;
  const double m = 4.0 / 3.0 * std::numbers::pi * 1e-9 * 200.0, a = std::sqrt(1e-3 * 0.5e-3);
  const double e_star = 1e7 / (2.0 * (1.0 - 0.09)), g_star = 1e7 / (4.0 * 1.7 * 1.3);
  const double e = 0.5;
  const double alpha = 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * std::pow(e, 3) + 27.467 * std::pow(e, 4) -
                       18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
  const double zeta = alpha / std::sqrt(6.0);
  const double dt_normal = 2.0 / (std::sqrt(2.0 * e_star * a / (0.5 * m)) * (std::sqrt(1.0 + zeta * zeta) + zeta));
  const double dt_tangential = 2.0 / std::sqrt(3.5 * 8.0 * g_star * a / (0.5 * m));
  const double dt_crit = std::min(dt_normal, dt_tangential);
  EXPECT_NEAR(bed_stability_limit(small_bed(), ContactParams{}, hertz).dt_critical, dt_crit, 1e-12 * dt_crit);
  EXPECT_THROW(check_bed_time_step(small_bed(), ContactParams{}, hertz, 1.01 * dt_crit, false), StabilityError);
}

TEST(BedLaws, EachLawGrowsAndSettlesASmallBed) {
  for (const LawSelection& law : laws()) {
    const std::string name = to_string(law.model);
    BedEngine e(random_bed(small_bed()), config(law, 2));
    // 2000 growth + 14000 settling steps (70 ms: a grain falls the lid box's
    // 2.9 cm in √(2H/g) = 76 ms); advance() throws EngineError on a
    // non-finite position or an overlap past the guard
    ASSERT_NO_THROW(grow_and_settle(e, 2000, 14000, 500)) << name;
    const BedAssessment a = assess_bed(e, Vec3(0, 0, -9.8), 1e-3, 2);
    // a packed bed: about random loose (φ ≈ 0.55) to random close (≈ 0.64)
    // packing, with margin for a short settle and a thin bed
    EXPECT_GT(a.surface.bulk_fraction, 0.50) << name;
    EXPECT_LT(a.surface.bulk_fraction, 0.70) << name;
    // a few contacts per grain (a jammed frictional packing has 4–6), and
    // no grain below the floor (grains thrown up when the lid goes may
    // still be in flight: no bound above)
    EXPECT_GT(a.contacts_per_grain, 2.0) << name;
    EXPECT_LT(a.contacts_per_grain, 8.0) << name;
    for (const Vec3& x : e.state().x) ASSERT_GT(x.z(), 0.0) << name;
    // overlaps far below the guard's R/2 = 0.5 mm: the stiffness holds the grains
    EXPECT_LT(a.observables.max_overlap, 0.1e-3) << name;
  }
}

TEST(BedLaws, SameBitsForEveryThreadCountKernelAndFusing) {
  for (const LawSelection& law : laws()) {
    const std::string name = to_string(law.model);
    const std::uint64_t h1 = run_hash(law, 1, 500);
    EXPECT_EQ(run_hash(law, 2, 500), h1) << name;
    EXPECT_EQ(run_hash(law, 3, 500), h1) << name;
    EXPECT_EQ(run_hash(law, 2, 1), h1) << name;  // advance(1): every step unfused
    // (every kernel's bits: tests/unit_pair_kernels.cpp; here the narrowest
    // against the widest that the runs above took)
    EXPECT_EQ(run_hash(law, 2, 500, "scalar"), h1) << name;
  }
  // the laws differ from each other and from the paper's
  const std::vector<LawSelection> l = laws();
  EXPECT_NE(run_hash(l[0], 1, 500), run_hash(LawSelection{}, 1, 500));
  EXPECT_NE(run_hash(l[1], 1, 500), run_hash(l[2], 1, 500));
}

TEST(BedLaws, WaltonBraunPlasticStateCrossesRebuildsAndCheckpoints) {
  const LawSelection law = laws()[2];
  BedEngine e(random_bed(small_bed()), config(law, 2));
  grow_and_settle(e, 1000, 1000, 500);
  const bed::ContactHistory h = e.history();
  ASSERT_GT(h.size(), 500u);
  ASSERT_EQ(h.max_overlap.size(), h.size());
  // ξ_m ≥ ξ_n of every touching contact, and > 0; some contacts have
  // unloaded from their largest overlap (ξ_m > ξ_n)
  const BedState& s = e.state();
  std::size_t unloaded = 0;
  for (Index id = 0; id < s.size(); ++id) {
    const Index i = s.index_of_id[id];
    for (Index q = h.offset[id]; q < h.offset[id + 1]; ++q) {
      const Index j = s.index_of_id[h.partner_id[q]];
      const double xi = s.radius[i] + s.radius[j] - e.field().box.separation(s.x[i], s.x[j]).norm();
      EXPECT_GT(h.max_overlap[q], 0.0);
      if (xi > 0.0) EXPECT_GE(h.max_overlap[q], xi);
      unloaded += h.max_overlap[q] > xi;
    }
  }
  EXPECT_GT(unloaded, 50u);
  // a rebuild (and sort) carries ξ_m by ids
  e.rebuild_now();
  const bed::ContactHistory after = e.history();
  EXPECT_EQ(after.partner_id, h.partner_id);
  EXPECT_EQ(after.max_overlap, h.max_overlap);

  // a checkpoint round trip, then a resumed engine against the uninterrupted one
  Checkpoint ck;
  ck.box = e.field().box;
  ck.counters = e.counters();
  ck.scheduled_steps = 3000;
  ck.state = e.state();
  ck.history = e.history();
  const Checkpoint back = decode_checkpoint(encode_checkpoint(ck), "test");
  EXPECT_EQ(back.history.max_overlap, ck.history.max_overlap);
  EXPECT_EQ(back.state.floor_max_overlap, ck.state.floor_max_overlap);
  BedEngine resumed(back.state, config(law, 3));
  resumed.resume(back.history, back.counters);
  const BedPhase settle = bed_phases(small_bed(), 1000, 1000)[1];
  enter_phase(resumed, settle, small_bed());
  for (BedEngine* x : {&e, &resumed}) x->advance(400);
  EXPECT_EQ(state_hash(resumed.state(), resumed.list()), state_hash(e.state(), e.list()));
}

TEST(BedLaws, APaperCheckpointHasNoPlasticSection) {
  // the paper law's checkpoints stay the bytes of format 2: the same
  // checkpoint with a Walton–Braun state is longer by exactly its ξ_m arrays
  BedEngine e(random_bed(small_bed()), config(LawSelection{}, 2));
  grow_and_settle(e, 300, 0, 300);
  Checkpoint ck;
  ck.box = e.field().box;
  ck.counters = e.counters();
  ck.state = e.state();
  ck.history = e.history();
  const std::size_t paper = encode_checkpoint(ck).size();
  const std::size_t n = ck.state.id.size(), contacts = ck.history.size();
  ck.history.max_overlap.assign(contacts, 0.0);
  ck.state.floor_max_overlap.assign(n, 0.0);
  ck.state.lid_max_overlap.assign(n, 0.0);
  // three vectors, each a u64 length and its doubles
  EXPECT_EQ(encode_checkpoint(ck).size(), paper + 3 * 8 + 8 * (contacts + 2 * n));
  EXPECT_NO_THROW(decode_checkpoint(encode_checkpoint(ck), "test"));
}
