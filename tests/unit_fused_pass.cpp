// The fused pass (engine/fused_pass.hpp) against the two-pass form it
// replaces in the step: evaluate_pairs, then sum_kick_kick_drift (or
// sum_and_kick on the last step of advance()). From the same state and list
// both must leave bitwise the same state, springs, touch flags and slot
// results, for any chunk size (1 particle per kernel call exercises every
// wait and every particle set aside for the barrier) and thread count.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "engine/fused_pass.hpp"
#include "engine/pair_kernel.hpp"
#include "engine/verlet_step.hpp"
#include "bed_before_pair_pass.hpp"

using namespace impactdem;
using namespace impactdem::bed;

namespace {

using test::BedBeforePairPass;
using test::bed_before_pair_pass;

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_same(const BedBeforePairPass& a, const PairForces& fa, const BedBeforePairPass& b, const PairForces& fb) {
  for (auto m : {&BedState::x, &BedState::v, &BedState::w, &BedState::f, &BedState::t, &BedState::floor_spring})
    EXPECT_TRUE(same_bits(a.state.*m, b.state.*m));
  EXPECT_TRUE(same_bits(a.state.radius, b.state.radius));
  EXPECT_TRUE(same_bits(a.state.floor_touch, b.state.floor_touch));
  EXPECT_TRUE(same_bits(a.list.touching, b.list.touching));
  for (int d = 0; d < 3; ++d) {
    EXPECT_TRUE(same_bits(a.list.spring[d], b.list.spring[d]));
  }
  EXPECT_TRUE(same_bits(fa.slot, fb.slot));
}

TEST(FusedPass, SameBitsAsThePairPassThenTheSumAndKickPass) {
  const BedBeforePairPass start = bed_before_pair_pass();
  const PairKernel kernel = resolve_pair_kernel("auto").run;
  ASSERT_GT(start.list.pairs(), 1000u);
  for (const bool drift : {true, false}) {
    BedBeforePairPass two = start;
    PairForces f_two;
    const double deepest_two = evaluate_pairs(two.state, two.list, two.field, two.dt, kernel, f_two, 1);
    ASSERT_GT(deepest_two, 0.0) << "a bed with overlaps";
    const ParticleForceSum sum(two.state, two.list, f_two, two.field, two.dt);
    DriftResult d_two;
    if (drift)
      d_two = sum_kick_kick_drift(two.state, sum, two.field, two.dt, kRadiiUnchanged, 1);
    else
      sum_and_kick(two.state, sum, 1);
    int touching = 0;
    for (Index p = 0; p < static_cast<Index>(two.list.pairs()); ++p) touching += two.list.touching[p];
    ASSERT_GT(touching, 300) << "a bed with contacts";
    for (const int threads : {1, 2, 3, 4})
      for (const Index chunk : {1, 7, 512}) {
        SCOPED_TRACE(testing::Message() << "drift " << drift << ", " << threads << " threads, chunk " << chunk);
        BedBeforePairPass one = start;
        PairForces f_one;
        const ParticleFinish finish = drift ? ParticleFinish::kicks_and_drift(one.dt) : ParticleFinish::kick_only();
        const FusedResult r_one = fused_pass(
            one.state, one.list, one.field, f_one,
            {.kernel = kernel, .dt_spring = one.dt, .finish = finish, .threads = threads, .chunk = chunk});
        expect_same(one, f_one, two, f_two);
        // the overlap guard's and the drift's reductions too
        EXPECT_EQ(r_one.deepest_overlap, deepest_two);
        if (drift) {
          EXPECT_EQ(r_one.drift.max_displacement2, d_two.max_displacement2);
          EXPECT_EQ(r_one.drift.lowest, d_two.lowest);
          EXPECT_EQ(r_one.drift.highest, d_two.highest);
        }
      }
  }
}

}  // namespace
