#pragma once
// InterleavedPair<V>: two vectors V — two independent chains of lanes —
// evaluated side by side as one scalar type T for the contact evaluators
// (simd/lanes.hpp). Every operation is applied to the first half, then to
// the second, so the compiled evaluator interleaves the two dependency
// chains instruction by instruction.
//
// Why: one 8-lane evaluation is a single chain of ≈ 400 instructions through
// square roots and divisions (≈ 150 cycles of latency); alone it leaves the
// core idle while it waits, and a second, independent chain fills those
// cycles (docs/performance.md, "Pair kernels"). Lane by lane the operations
// are those of V, hence of double: the bits are the same as every other
// kernel's.
#include "simd/lanes.hpp"

namespace impactdem {

template <class M> struct InterleavedPairMask {
  M a, b;
};
template <class M>
IMPACTDEM_LANES_INLINE InterleavedPairMask<M> operator&&(const InterleavedPairMask<M>& x,
                                                         const InterleavedPairMask<M>& y) {
  return {x.a && y.a, x.b && y.b};
}

template <class V> struct InterleavedPair {
  V a, b;  // the first chain, the second
  InterleavedPair() = default;
  IMPACTDEM_LANES_INLINE InterleavedPair(const V& first, const V& second) : a(first), b(second) {}
  IMPACTDEM_LANES_INLINE explicit InterleavedPair(double s) : a(s), b(s) {}  // broadcast
};

#define IMPACTDEM_INTERLEAVED_PAIR_ARITHMETIC(op)                                                      \
  template <class V>                                                                                 \
  IMPACTDEM_LANES_INLINE InterleavedPair<V> operator op(const InterleavedPair<V>& x, const InterleavedPair<V>& y) { \
    return {x.a op y.a, x.b op y.b};                                                                 \
  }
IMPACTDEM_INTERLEAVED_PAIR_ARITHMETIC(+)
IMPACTDEM_INTERLEAVED_PAIR_ARITHMETIC(-)
IMPACTDEM_INTERLEAVED_PAIR_ARITHMETIC(*)
IMPACTDEM_INTERLEAVED_PAIR_ARITHMETIC(/)
#undef IMPACTDEM_INTERLEAVED_PAIR_ARITHMETIC

#define IMPACTDEM_INTERLEAVED_PAIR_COMPARISON(op)                                                   \
  template <class V>                                                                              \
  IMPACTDEM_LANES_INLINE auto operator op(const InterleavedPair<V>& x, const InterleavedPair<V>& y) { \
    return InterleavedPairMask<decltype(x.a op y.a)>{x.a op y.a, x.b op y.b};                     \
  }
IMPACTDEM_INTERLEAVED_PAIR_COMPARISON(<)
IMPACTDEM_INTERLEAVED_PAIR_COMPARISON(>)
IMPACTDEM_INTERLEAVED_PAIR_COMPARISON(<=)
IMPACTDEM_INTERLEAVED_PAIR_COMPARISON(>=)
IMPACTDEM_INTERLEAVED_PAIR_COMPARISON(==)
IMPACTDEM_INTERLEAVED_PAIR_COMPARISON(!=)
#undef IMPACTDEM_INTERLEAVED_PAIR_COMPARISON

template <class V> IMPACTDEM_LANES_INLINE InterleavedPair<V> operator-(const InterleavedPair<V>& x) {
  return {-x.a, -x.b};
}

template <class V> struct LaneOps<InterleavedPair<V>> {
  using T = InterleavedPair<V>;
  using Mask = InterleavedPairMask<typename LaneOps<V>::Mask>;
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
