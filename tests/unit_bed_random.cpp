// The project-defined random stream (bed_random.hpp): fixed reference words
// (from an independent transcription of SplitMix64 + xoshiro256** 1.0), the
// uniform mapping, and the bed's use of the stream.
#include <gtest/gtest.h>

#include "bed/bed_protocol.hpp"
#include "bed/bed_random.hpp"

using namespace impactdem;
using namespace impactdem::bed;

TEST(BedRandom, SplitMix64SeedZeroMatchesPublishedSequence) {
  // SplitMix64 from seed 0: the first word published with the reference code.
  std::uint64_t s = 0;
  EXPECT_EQ(splitmix64(s), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(s), 0x6e789e6aa1b965f4ULL);
}

TEST(BedRandom, StreamIsTheDefinedOne) {
  BedRandom r(2013);
  EXPECT_EQ(r.next(), 0x3b167ff11ec44c82ULL);
  EXPECT_EQ(r.next(), 0x470d2f6611da7ff4ULL);
  EXPECT_EQ(r.next(), 0x456f8a74bb107353ULL);
  BedRandom z(0);
  EXPECT_EQ(z.next(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(z.next(), 0xbf6e1f784956452aULL);
}

TEST(BedRandom, UniformIsTopFiftyThreeBits) {
  BedRandom r(2013);
  // exact binary64 values: (word >> 11) · 2⁻⁵³
  EXPECT_EQ(r.uniform(), 0.23081206928942877);
  EXPECT_EQ(r.uniform(), 0.27754493944108016);
  EXPECT_EQ(r.uniform(), 0.2712332282054051);
  BedRandom q(7);
  for (int k = 0; k < 100000; ++k) {
    const double u = q.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(BedRandom, BedPositionsUseThreeDrawsPerGrain) {
  BedSettings b;
  b.count = 3;
  b.seed = 2013;
  b.size = Vec3(0.075, 0.075, 0.25);
  const BedState s = random_bed(b);
  EXPECT_EQ(s.x[0].x(), 0.075 * 0.23081206928942877);
  EXPECT_EQ(s.x[0].y(), 0.075 * 0.27754493944108016);
  EXPECT_EQ(s.x[0].z(), 0.25 * 0.2712332282054051);
  for (Index i = 0; i < 3; ++i) {
    EXPECT_EQ(s.id[i], i);
    EXPECT_EQ(s.radius[i], 0.0);
    EXPECT_GT(s.mass[i], 0.0);
  }
}
