#pragma once
// LaneOps for T = std::experimental::simd<double, Abi> (simd/lanes.hpp):
// W contacts per instruction, each lane rounded exactly as T = double.
#include <experimental/simd>

#include "simd/lanes.hpp"

namespace impactdem {

namespace stdx = std::experimental;

template <class Abi> struct LaneOps<stdx::simd<double, Abi>> {
  using T = stdx::simd<double, Abi>;
  using Mask = stdx::simd_mask<double, Abi>;
  IMPACTDEM_LANES_INLINE static T select(const Mask& m, const T& a, T b) {
#if defined(__clang__)
    // libstdc++ 12's masked assignment is wrong under clang for AVX-512's
    // bitmask masks: its _S_blend_avx512 reads, under #ifdef __clang__,
    // "FIXME: this does a boolean choice, not a blend" — `k ? a : b` on the
    // whole register, so where(m, b) = a leaves b (or takes a) in every lane
    // whenever any lane is set (docs/reliability.md, "Sanitizers and
    // fuzzing"). A lane-by-lane choice is exact on every ABI; only clang
    // builds (TSan, fuzzing) take it.
    return T([&](auto l) { return m[l] ? a[l] : b[l]; });
#else
    stdx::where(m, b) = a;
    return b;
#endif
  }
  IMPACTDEM_LANES_INLINE static T sqrt(const T& x) { return stdx::sqrt(x); }
  IMPACTDEM_LANES_INLINE static T abs(const T& x) { return stdx::abs(x); }
  IMPACTDEM_LANES_INLINE static T max(const T& a, const T& b) { return stdx::max(a, b); }
  IMPACTDEM_LANES_INLINE static double hmax(const T& x) { return stdx::hmax(x); }
  IMPACTDEM_LANES_INLINE static bool any(const Mask& m) { return stdx::any_of(m); }
};

}  // namespace impactdem
