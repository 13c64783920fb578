#pragma once
// What a fixed-step scheme advances (docs/integrators.md §1). A mechanical
// system in second-order form, with first-order history variables beside it:
//   position level  q:  q' = u                 (x' = v, and θ' = ω)
//   velocity level  u:  u' = a(q, u, s)        (F/m + g, τ/I)
//   springs         s:  s' = r(q, u, s)        (tangential springs, ξ_s' = v_s)
// θ is the rotation angle vector; no force reads it, it only makes the
// rotation a second-order equation like the translation, so every scheme
// treats ω exactly as it treats v. The springs are position-level variables
// (their rate is a velocity), so each scheme advances s with the same
// update it uses for q: one time level for x and ξ_s.
// evaluate() may project s in place: the tangential law's rotation into the
// tangent plane, the Coulomb cap, and zero for an open contact.
#include <cstddef>
#include <vector>

namespace impactdem::schemes {

using Vector = std::vector<double>;

struct Phase {
  Vector q, u, s;
};

class SecondOrderSystem {
 public:
  virtual ~SecondOrderSystem() = default;
  virtual std::size_t dof() const = 0;         // length of q and u
  virtual std::size_t spring_dof() const = 0;  // length of s
  // One force evaluation: a = u'(q, u, s) and r = s'(q, u, s); projects s.
  virtual void evaluate(const Vector& q, const Vector& u, Vector& s, Vector& a, Vector& r) = 0;
  // The spring rate alone (kinematics, no force): for the drifts of the
  // splitting schemes, which move s with the current velocities.
  virtual void spring_rate(const Vector& q, const Vector& u, const Vector& s, Vector& r) = 0;
};

// y += c x (the one vector operation the schemes need)
inline void axpy(double c, const Vector& x, Vector& y) {
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += c * x[i];
}

}  // namespace impactdem::schemes
