#pragma once
// Twin<V>: two vectors V evaluated side by side as one scalar type T for the
// contact evaluators (physics/lanes.hpp). Every operation is applied to the
// first half, then to the second, so the compiled evaluator interleaves two
// independent dependency chains instruction by instruction.
//
// Why: one 8-lane evaluation is a single chain of ≈ 400 instructions through
// square roots and divisions (≈ 150 cycles of latency), more than the core
// can hold in flight while it waits; a second, independent chain fills
// those cycles (docs/performance.md, "Pair kernels"). Lane by lane the
// operations are those of V, hence of double: the bits are the same as
// every other kernel's.
#include "physics/lanes.hpp"

namespace impactdem {

template <class M> struct TwinMask {
  M a, b;
};
template <class M> IMPACTDEM_LANES_INLINE TwinMask<M> operator&&(const TwinMask<M>& x, const TwinMask<M>& y) {
  return {x.a && y.a, x.b && y.b};
}

template <class V> struct Twin {
  V a, b;
  Twin() = default;
  IMPACTDEM_LANES_INLINE Twin(const V& first, const V& second) : a(first), b(second) {}
  IMPACTDEM_LANES_INLINE explicit Twin(double s) : a(s), b(s) {}  // broadcast
};

#define IMPACTDEM_TWIN_ARITHMETIC(op)                                                        \
  template <class V> IMPACTDEM_LANES_INLINE Twin<V> operator op(const Twin<V>& x, const Twin<V>& y) { \
    return {x.a op y.a, x.b op y.b};                                                         \
  }
IMPACTDEM_TWIN_ARITHMETIC(+)
IMPACTDEM_TWIN_ARITHMETIC(-)
IMPACTDEM_TWIN_ARITHMETIC(*)
IMPACTDEM_TWIN_ARITHMETIC(/)
#undef IMPACTDEM_TWIN_ARITHMETIC

#define IMPACTDEM_TWIN_COMPARISON(op)                                                         \
  template <class V> IMPACTDEM_LANES_INLINE auto operator op(const Twin<V>& x, const Twin<V>& y) { \
    return TwinMask<decltype(x.a op y.a)>{x.a op y.a, x.b op y.b};                            \
  }
IMPACTDEM_TWIN_COMPARISON(<)
IMPACTDEM_TWIN_COMPARISON(>)
IMPACTDEM_TWIN_COMPARISON(==)
IMPACTDEM_TWIN_COMPARISON(!=)
#undef IMPACTDEM_TWIN_COMPARISON

template <class V> IMPACTDEM_LANES_INLINE Twin<V> operator-(const Twin<V>& x) { return {-x.a, -x.b}; }

template <class V> struct LaneOps<Twin<V>> {
  using T = Twin<V>;
  using Mask = TwinMask<typename LaneOps<V>::Mask>;
  using Half = LaneOps<V>;
  IMPACTDEM_LANES_INLINE static T select(const Mask& m, const T& x, const T& y) {
    return {Half::select(m.a, x.a, y.a), Half::select(m.b, x.b, y.b)};
  }
  IMPACTDEM_LANES_INLINE static T sqrt(const T& x) { return {Half::sqrt(x.a), Half::sqrt(x.b)}; }
  IMPACTDEM_LANES_INLINE static T abs(const T& x) { return {Half::abs(x.a), Half::abs(x.b)}; }
  IMPACTDEM_LANES_INLINE static T max(const T& x, const T& y) { return {Half::max(x.a, y.a), Half::max(x.b, y.b)}; }
  IMPACTDEM_LANES_INLINE static double hmax(const T& x) {
    const double a = Half::hmax(x.a), b = Half::hmax(x.b);
    return a < b ? b : a;
  }
  IMPACTDEM_LANES_INLINE static bool any(const Mask& m) { return Half::any(m.a) || Half::any(m.b); }
};

}  // namespace impactdem
