#pragma once
// The scalar type of the contact evaluators. Every law in src/physics is a
// template on T, written branch-free (selects instead of early returns), so
// one source serves two kinds of caller:
//   T = double                                   few-body paths, walls, projectile
//   T = std::experimental::simd<double, Abi>     the bed's pair pass, W contacts at once
// Per lane, a simd evaluation performs exactly the IEEE operations of the
// double one, in the same order (+ − × ÷ and √ are correctly rounded in SIMD
// too, and the project builds with -ffp-contract=off), so both give bitwise
// the same forces and springs (tests/unit_pair_kernels.cpp).
//
// This header has no Eigen and every helper is always_inline: the bed compiles
// it into translation units with ISA flags (-mavx2, -mavx512f), and no
// out-of-line copy may be emitted there that the linker could pick for a
// baseline caller (src/engine/pair_kernel_*.cpp). The simd half of LaneOps is
// in simd/lanes_simd.hpp, included only by those units (it is a heavy
// header).
#include <cmath>

#define IMPACTDEM_LANES_INLINE inline __attribute__((always_inline))

namespace impactdem {

// LaneOps<T>: the mask type (the result of comparing two T) and the
// operations that are not plain arithmetic.
template <class T> struct LaneOps;
template <> struct LaneOps<double> {
  using Mask = bool;
  IMPACTDEM_LANES_INLINE static double select(bool m, double a, double b) { return m ? a : b; }
  IMPACTDEM_LANES_INLINE static double sqrt(double x) { return std::sqrt(x); }
  IMPACTDEM_LANES_INLINE static double abs(double x) { return std::fabs(x); }
  IMPACTDEM_LANES_INLINE static double max(double a, double b) { return a < b ? b : a; }
  IMPACTDEM_LANES_INLINE static double hmax(double x) { return x; }
  IMPACTDEM_LANES_INLINE static bool any(bool m) { return m; }
};
template <class T> using Mask = typename LaneOps<T>::Mask;

// select(m, a, b) = m ? a : b, lane by lane; √x; |x|.
template <class T>
IMPACTDEM_LANES_INLINE T select(const Mask<T>& m, const T& a, const T& b) { return LaneOps<T>::select(m, a, b); }
template <class T> IMPACTDEM_LANES_INLINE T lane_sqrt(const T& x) { return LaneOps<T>::sqrt(x); }
template <class T> IMPACTDEM_LANES_INLINE T lane_abs(const T& x) { return LaneOps<T>::abs(x); }
// max(a, b) lane by lane, and the largest lane of x (exact: any order gives
// the same result, so a reduction by max is bitwise thread-count independent).
template <class T> IMPACTDEM_LANES_INLINE T lane_max(const T& a, const T& b) { return LaneOps<T>::max(a, b); }
template <class T> IMPACTDEM_LANES_INLINE double lane_hmax(const T& x) { return LaneOps<T>::hmax(x); }
// Whether any lane of m is set (lane_any<T>(m)): for skipping work that no
// lane needs, a whole vector at once — the lanes' results must not depend on it.
template <class T> IMPACTDEM_LANES_INLINE bool lane_any(const Mask<T>& m) { return LaneOps<T>::any(m); }

// A 3-vector of T. Every operation is written out so that the order of the
// roundings is the same for every T: a·b = (a_x b_x + a_y b_y) + a_z b_z.
template <class T>
struct V3 {
  T x, y, z;
};

template <class T> IMPACTDEM_LANES_INLINE V3<T> operator+(const V3<T>& a, const V3<T>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> IMPACTDEM_LANES_INLINE V3<T> operator-(const V3<T>& a, const V3<T>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> IMPACTDEM_LANES_INLINE V3<T> operator-(const V3<T>& a) { return {-a.x, -a.y, -a.z}; }
template <class T> IMPACTDEM_LANES_INLINE V3<T> operator*(const T& s, const V3<T>& a) { return {s * a.x, s * a.y, s * a.z}; }
template <class T> IMPACTDEM_LANES_INLINE V3<T> operator*(const V3<T>& a, const T& s) { return {a.x * s, a.y * s, a.z * s}; }
template <class T> IMPACTDEM_LANES_INLINE V3<T> operator/(const V3<T>& a, const T& s) { return {a.x / s, a.y / s, a.z / s}; }
template <class T> IMPACTDEM_LANES_INLINE T dot(const V3<T>& a, const V3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T> IMPACTDEM_LANES_INLINE T squared_norm(const V3<T>& a) { return dot(a, a); }
template <class T>
IMPACTDEM_LANES_INLINE V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T> IMPACTDEM_LANES_INLINE V3<T> zero3() { return {T(0.0), T(0.0), T(0.0)}; }
template <class T>
IMPACTDEM_LANES_INLINE V3<T> select(const Mask<T>& m, const V3<T>& a, const V3<T>& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

}  // namespace impactdem
