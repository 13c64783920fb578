#pragma once
// Hysteretic linear normal law (He, Zhang & Zhou 2013, eqs. 5–6, docs/model.md "Normal force").
//
//   F_n = k_n ξ_n (1 + γ_n sgn ξ̇_n) n̂      on particle i, sgn(0) = 0
//
// ξ_n  = R_i + R_j − |x_i − x_j|   overlap [m], contact iff ξ_n > 0
// ξ̇_n  = −(v_i − v_j)·n̂           overlap rate [m/s], > 0 while approaching
// n̂    = (x_i − x_j)/|x_i − x_j|  from j to i (for a wall: the wall normal)
//
// Sign convention: the paper prints F_dn = −γ_n |F_cn| sgn(ξ̇_n), which with
// n̂ from j to i would add energy; we take the dissipative reading, so loading
// (ξ̇ > 0) is stiffer, (1+γ_n)k_n, and unloading softer, (1−γ_n)k_n.
// docs/model.md gives the argument.
#include "physics/contact_params.hpp"
#include "simd/lanes.hpp"

namespace impactdem {

// sgn x with sgn(0) = 0, branch-free: (x > 0) − (x < 0).
template <class T>
IMPACTDEM_LANES_INLINE T sign_or_zero(const T& x) {
  return select(x > T(0.0), T(1.0), T(0.0)) - select(x < T(0.0), T(1.0), T(0.0));
}

// Scalar normal force along n̂ [N] for a damping branch s ∈ [−1, 1]:
//   F_n = k_n ξ_n (1 + γ_n s).
// s = sgn ξ̇_n on the smooth branches; ARKODE's Filippov (stuck) mode uses the
// s in between that keeps ξ̇_n = 0.
template <class T>
IMPACTDEM_LANES_INLINE T normal_force_on_branch(const ContactParams& p, const T& overlap, const T& s) {
  return T(p.kn) * overlap * (T(1.0) + T(p.gamma_n) * s);
}

// F_n = k_n ξ_n (1 + γ_n sgn ξ̇_n)  [N], positive = repulsive.
template <class T>
IMPACTDEM_LANES_INLINE T normal_force(const ContactParams& p, const T& overlap, const T& overlap_rate) {
  return normal_force_on_branch(p, overlap, sign_or_zero(overlap_rate));
}

}  // namespace impactdem
