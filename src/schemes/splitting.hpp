#pragma once
// Drift–kick splitting schemes (symplectic Euler, velocity and position
// Verlet, Forest–Ruth, Omelyan): a step is a sequence of
//   drift(c):  q += c Δt u,   s += c Δt r(q, u, s)
//   kick(d):   u += d Δt a(q, u, s)
// The force is evaluated lazily: a kick re-evaluates only if q has moved
// since the last evaluation (so velocity Verlet's last kick and the next
// step's first kick share one evaluation, at the half-step velocities, as
// in fewbody/verlet_integrator.cpp).
#include <vector>

#include "schemes/scheme.hpp"

namespace impactdem::schemes {

struct SplitOp {
  bool drift;   // true: drift(c), false: kick(c)
  double c;
};

class SplittingScheme : public Scheme {
 public:
  SplittingScheme(const SchemeInfo& info, std::vector<SplitOp> ops) : info_(info), ops_(std::move(ops)) {}
  const SchemeInfo& info() const override { return info_; }
  void start(SecondOrderSystem& sys, Phase& p, double dt) override;
  void step(SecondOrderSystem& sys, Phase& p, double dt) override;

 private:
  const SchemeInfo& info_;
  std::vector<SplitOp> ops_;
  Vector a_, r_;
  bool force_current_ = false;  // a_ belongs to the current q
};

}  // namespace impactdem::schemes
