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
  // spring_rate_at_step_start: every drift of a step moves s with the rate
  // of the step's start, r(q_n, u_n, s_n), instead of the current one — an
  // inconsistent time level (Xue et al. 2022), for the study only.
  SplittingScheme(const SchemeInfo& info, std::vector<SplitOp> ops, bool spring_rate_at_step_start = false)
      : info_(info), ops_(std::move(ops)), lagged_(spring_rate_at_step_start) {}
  const SchemeInfo& info() const override { return info_; }
  void start(SecondOrderSystem& sys, Phase& p, double dt) override;
  void step(SecondOrderSystem& sys, Phase& p, double dt) override;

 private:
  const SchemeInfo& info_;
  std::vector<SplitOp> ops_;
  bool lagged_;
  Vector a_, r_;
  bool force_current_ = false;  // a_ belongs to the current q
};

}  // namespace impactdem::schemes
