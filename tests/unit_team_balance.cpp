// The fused pass's split of the particles among threads (engine/team_balance.hpp):
// its update against the rule written out by hand, its convergence on a
// bed whose particles cost unequal amounts, its clamp, its reset — and a
// fused pass on a split moved far from equal giving bitwise the same
// result as on equal counts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "engine/fused_pass.hpp"
#include "engine/pair_kernel.hpp"
#include "engine/team_balance.hpp"
#include "bed_before_pair_pass.hpp"

using namespace impactdem;
using namespace impactdem::bed;

namespace {

// kPasses passes in which thread t is busy seconds(t, range) each.
template <class Busy>
void run_passes(TeamBalance& b, int team, std::int32_t n, Busy seconds) {
  for (int p = 0; p < TeamBalance::kPasses; ++p) {
    b.begin_pass(team, n);
    for (int t = 0; t < team; ++t) b.record(t, seconds(t, b.range(t, team, n)));
    b.end_pass();
  }
}

TEST(TeamBalance, EqualCountsUntilTheFirstAdjustment) {
  TeamBalance b;
  b.begin_pass(3, 1000);
  EXPECT_EQ(b.range(0, 3, 1000).begin, 0);
  EXPECT_EQ(b.range(0, 3, 1000).end, 333);
  EXPECT_EQ(b.range(1, 3, 1000).end, 666);
  EXPECT_EQ(b.range(2, 3, 1000).end, 1000);
}

// Thread 0 three times as slow per particle: target shares ∝ particles/busy
// = (0.5/3, 0.5/1) → (1/4, 3/4); half-way from (1/2, 1/2): (3/8, 5/8).
TEST(TeamBalance, MovesHalfWayToEqualBusyTimes) {
  TeamBalance b;
  const std::int32_t n = 8000;
  run_passes(b, 2, n, [](int t, IndexRange r) { return (t == 0 ? 3e-9 : 1e-9) * (r.end - r.begin); });
  ASSERT_EQ(b.shares().size(), 2u);
  EXPECT_NEAR(b.shares()[0], 3.0 / 8.0, 1e-12);
  EXPECT_NEAR(b.shares()[1], 5.0 / 8.0, 1e-12);
  EXPECT_EQ(b.range(0, 2, n).end, 3000);
  EXPECT_EQ(b.range(1, 2, n).begin, 3000);
  EXPECT_EQ(b.range(1, 2, n).end, n);
}

// Particles of the lower half cost twice those of the upper (as a floor
// layer's, with their wall contacts): three threads' busy times become
// equal, each with a third of the total cost.
TEST(TeamBalance, ConvergesOnUnequalCosts) {
  const std::int32_t n = 30000;
  const auto cost = [n](IndexRange r) {  // Σ cost over [begin, end)
    const double half = n / 2.0;
    const double lower = std::max(0.0, std::min<double>(r.end, half) - r.begin);
    return 1e-9 * (2.0 * lower + (r.end - r.begin - lower));
  };
  TeamBalance b;
  for (int round = 0; round < 40; ++round) run_passes(b, 3, n, [&](int, IndexRange r) { return cost(r); });
  // total cost 1.5 n, each thread 0.5 n: thread 0 takes n/4 (cost 2 each),
  // thread 1 the next n/4 of the lower half and n/4 of the upper, thread 2 the last n/2
  EXPECT_NEAR(b.range(0, 3, n).end, n / 4, n * 0.002);
  EXPECT_NEAR(b.range(1, 3, n).end, n / 2, n * 0.002);
  for (int t = 0; t < 3; ++t) EXPECT_NEAR(cost(b.range(t, 3, n)), 0.5e-9 * n, 0.005e-9 * n) << t;
}

TEST(TeamBalance, SharesStayWithinHalfAndOneAndAHalfOfEqual) {
  TeamBalance b;
  for (int round = 0; round < 20; ++round)
    run_passes(b, 2, 1000, [](int t, IndexRange r) { return (t == 0 ? 1e3 : 1.0) * (r.end - r.begin); });
  EXPECT_NEAR(b.shares()[0], 0.25, 1e-12);
  EXPECT_NEAR(b.shares()[1], 0.75, 1e-12);
}

TEST(TeamBalance, AnotherTeamOrBedStartsFromEqualCounts) {
  TeamBalance b;
  run_passes(b, 2, 1000, [](int t, IndexRange r) { return (t == 0 ? 3.0 : 1.0) * (r.end - r.begin); });
  ASSERT_NE(b.range(0, 2, 1000).end, 500);
  EXPECT_EQ(b.range(0, 4, 1000).end, 250);  // another team: equal counts
  EXPECT_EQ(b.range(0, 2, 999).end, 499);   // another bed: equal counts
  b.begin_pass(2, 999);
  EXPECT_NEAR(b.shares()[0], 0.5, 1e-15);
}

// A fused pass on a split far from equal: the same bits as on equal counts.
TEST(TeamBalance, AFusedPassOnAnySplitGivesTheSameBits) {
  const test::BedBeforePairPass start = test::bed_before_pair_pass();
  const PairKernel kernel = resolve_pair_kernel("auto").run;
  const Index n = start.state.size();
  const auto pass = [&](int threads, TeamBalance* balance) {
    BedState st = start.state;
    NeighborList l = start.list;
    PairForces f;
    fused_pass(st, l, start.field, f,
               {.kernel = kernel, .dt_spring = start.dt, .finish = ParticleFinish::kicks_and_drift(start.dt),
                .threads = threads, .chunk = 64, .balance = balance});
    return std::make_pair(st, f);
  };
  const auto [equal_state, equal_forces] = pass(1, nullptr);
  for (const int threads : {2, 3}) {
    TeamBalance skewed;  // thread 0 "slow": pushed to its smallest share
    for (int round = 0; round < 10; ++round)
      run_passes(skewed, threads, n, [](int t, IndexRange r) { return (t == 0 ? 50.0 : 1.0) * (r.end - r.begin); });
    ASSERT_NEAR(skewed.shares()[0], 0.5 / threads, 0.01);
    const auto [st, f] = pass(threads, &skewed);
    for (auto m : {&BedState::x, &BedState::v, &BedState::w, &BedState::f, &BedState::t})
      EXPECT_EQ(std::memcmp((st.*m).data(), (equal_state.*m).data(), n * sizeof(Vec3)), 0) << threads;
    EXPECT_EQ(std::memcmp(f.slot.data(), equal_forces.slot.data(), f.slot.size() * sizeof(SlotResult)), 0);
  }
}

}  // namespace
