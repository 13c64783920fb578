#include "schemes/splitting.hpp"

namespace impactdem::schemes {

void SplittingScheme::start(SecondOrderSystem& sys, Phase& p, double) {
  a_.assign(sys.dof(), 0.0);
  r_.assign(sys.spring_dof(), 0.0);
  force_current_ = false;
  // velocity Verlet needs F(t₀) before its first kick: evaluated lazily there
  (void)p;
}

void SplittingScheme::step(SecondOrderSystem& sys, Phase& p, double dt) {
  if (lagged_ && !p.s.empty()) sys.spring_rate(p.q, p.u, p.s, r_);  // r(q_n, u_n, s_n) for the whole step
  for (const SplitOp& op : ops_) {
    if (op.drift) {
      // q += c Δt u;  s += c Δt r(q, u, s) (the spring moves with the same drift)
      if (!p.s.empty()) {
        if (!lagged_) sys.spring_rate(p.q, p.u, p.s, r_);
        axpy(op.c * dt, r_, p.s);
      }
      axpy(op.c * dt, p.u, p.q);
      force_current_ = false;
    } else {
      // u += c Δt a(q, u, s)
      if (!force_current_) evaluate(sys, p.q, p.u, p.s, a_, r_);
      force_current_ = true;
      axpy(op.c * dt, a_, p.u);
    }
  }
}

}  // namespace impactdem::schemes
