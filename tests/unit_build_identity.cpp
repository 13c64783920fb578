// The build identity (provenance/build_identity.hpp): what decides whether a
// checkpoint of another build may be resumed.
#include <gtest/gtest.h>

#include <cmath>

#include "provenance/build_identity.hpp"

using namespace impactdem;

// The physics-relevant options of this build (docs/reliability.md): the
// project's flags (CMakeLists.txt) mean no fast-math rewrites, no FMA
// contraction and SSE2 doubles — if a flag change breaks that, this fails.
// And the numbers the contraction probe relies on: fused, a·b + c with
// a = 1 + 2⁻³⁰, b = 1 − 2⁻³⁰, c = −1 is −2⁻⁶⁰ (std::fma, one rounding).
TEST(BuildOptions, NameThisBuildsFloatingPointModel) {
  EXPECT_EQ(physics_build_options(),
            "fast_math=0 finite_math_only=0 associative_math=0 reciprocal_math=0 no_signed_zeros=0 "
            "flt_eval_method=0 mul_add=separate");
  EXPECT_EQ(std::fma(1.0 + 0x1p-30, 1.0 - 0x1p-30, -1.0), -0x1p-60);
}
