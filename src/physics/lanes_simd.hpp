#pragma once
// LaneOps for T = std::experimental::simd<double, Abi> (physics/lanes.hpp):
// W contacts per instruction, each lane rounded exactly as T = double.
#include <experimental/simd>

#include "physics/lanes.hpp"

namespace impactdem {

namespace stdx = std::experimental;

template <class Abi> struct LaneOps<stdx::simd<double, Abi>> {
  using T = stdx::simd<double, Abi>;
  using Mask = stdx::simd_mask<double, Abi>;
  IMPACTDEM_LANES_INLINE static T select(const Mask& m, const T& a, T b) {
    stdx::where(m, b) = a;
    return b;
  }
  IMPACTDEM_LANES_INLINE static T sqrt(const T& x) { return stdx::sqrt(x); }
  IMPACTDEM_LANES_INLINE static T abs(const T& x) { return stdx::abs(x); }
  IMPACTDEM_LANES_INLINE static T max(const T& a, const T& b) { return stdx::max(a, b); }
  IMPACTDEM_LANES_INLINE static double hmax(const T& x) { return stdx::hmax(x); }
};

}  // namespace impactdem
