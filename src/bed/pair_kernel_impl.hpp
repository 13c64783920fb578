#pragma once
// The body of every pair kernel: contact_force.hpp's evaluator on a scalar
// type T (double or a std::experimental::simd of doubles), over a PairBatch
// in steps of W = lanes(T) entries. Included only by pair_kernel_*.cpp, each
// built with its own instruction-set flags.
#include "bed/pair_kernel.hpp"
#include "physics/contact_force.hpp"
#include "physics/contact_kinematics.hpp"
#include "physics/lanes.hpp"
#include "physics/lanes_simd.hpp"

namespace impactdem::bed {

template <class T> struct LaneIO;
template <> struct LaneIO<double> {
  static constexpr int lanes = 1;
  static double load(const double* p) { return *p; }
  static void store(double v, double* p) { *p = v; }
};
template <class Abi> struct LaneIO<stdx::simd<double, Abi>> {
  using T = stdx::simd<double, Abi>;
  static constexpr int lanes = static_cast<int>(T::size());
  IMPACTDEM_LANES_INLINE static T load(const double* p) { return T(p, stdx::element_aligned); }
  IMPACTDEM_LANES_INLINE static void store(const T& v, double* p) { v.copy_to(p, stdx::element_aligned); }
};

template <class T>
IMPACTDEM_LANES_INLINE void evaluate_batch(PairBatch& b, const ContactParams& p, double dt) {
  using IO = LaneIO<T>;
  const auto load3 = [](const double (&a)[3][PairBatch::kCapacity], int c) {
    return V3<T>{IO::load(&a[0][c]), IO::load(&a[1][c]), IO::load(&a[2][c])};
  };
  const auto store3 = [](const V3<T>& v, double (&a)[3][PairBatch::kCapacity], int c) {
    IO::store(v.x, &a[0][c]);
    IO::store(v.y, &a[1][c]);
    IO::store(v.z, &a[2][c]);
  };
  for (int c = 0; c < b.size; c += IO::lanes) {
    const Kinematics<T> k = sphere_sphere_kinematics(load3(b.dx, c), IO::load(&b.ri[c]), IO::load(&b.rj[c]),
                                                     load3(b.vi, c), load3(b.vj, c), load3(b.wi, c),
                                                     load3(b.wj, c));
    V3<T> spring = load3(b.spring, c);
    const ContactForceT<T> f = evaluate_contact(p, k, spring, T(dt));
    // ξ_n > 0: a contact, its results count; else the spring is deleted
    const Mask<T> in = k.overlap > T(0.0);
    store3(select(in, spring, zero3<T>()), b.spring, c);
    store3(f.force_i, b.force, c);
    store3(f.torque_i, b.torque_i, c);
    store3(f.torque_j, b.torque_j, c);
    IO::store(select(in, T(1.0), T(0.0)), &b.contact[c]);
  }
}

}  // namespace impactdem::bed
