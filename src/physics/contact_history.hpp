#pragma once
// The per-contact state of every contact law (docs/model.md "Contact laws"):
// created zero when a contact starts (ξ_n crosses 0 upward), deleted when it
// ends (ξ_n ≤ 0). SI units.
//   spring       ξ_s [m]   the tangential history (Cundall–Strack, linear
//                          history, Mindlin), in the tangent plane
//   max_overlap  ξ_m [m]   the largest overlap of the contact so far
//                          (Walton–Braun's plastic state; the other laws
//                          leave it 0)
#include "physics/vec3.hpp"
#include "simd/lanes.hpp"

namespace impactdem {

template <class T>
struct ContactHistoryT {
  V3<T> spring;
  T max_overlap;
};

struct ContactHistory {
  Vec3 spring = Vec3::Zero();
  double max_overlap = 0.0;
  bool empty() const { return max_overlap == 0.0 && spring.squaredNorm() == 0.0; }
};

// The two bodies of a contact as a law sees them (the Hertz and dashpot laws
// need them; the linear laws do not):
//   m* = m_i m_j/(m_i + m_j) [kg]   (wall: m_i)
//   R* = R_i R_j/(R_i + R_j) [m]    (wall: R_i)
template <class T>
struct PairScaleT {
  T m_eff;
  T r_eff;
};
using PairScale = PairScaleT<double>;

// m* and R* of two spheres (the bed's pair kernels and projectile; the
// same expressions as closed_form::effective_mass and the few-body
// FewBodySystem::pair_scale, so both paths give the same bits).
template <class T>
IMPACTDEM_LANES_INLINE PairScaleT<T> pair_scale(const T& mi, const T& mj, const T& ri, const T& rj) {
  return {mi * mj / (mi + mj), ri * rj / (ri + rj)};
}

}  // namespace impactdem
