// Explicit (forward) Euler, the bad baseline:
//   q_{n+1} = q_n + Δt u_n,   s_{n+1} = s_n + Δt r_n,   u_{n+1} = u_n + Δt a(q_n, u_n, s_n)
// Order 1, one force evaluation per step. On x'' = −ω²x the amplification
// factor is |1 + iωΔt| = sqrt(1 + (ωΔt)²) > 1: unstable at every Δt (K_crit = 0).
#include "schemes/factories.hpp"

namespace impactdem::schemes {
namespace {

const SchemeInfo info{IntegratorMethod::euler, "euler", 1, 1, 9, 0.0, 0.0, false,
                      "forward Euler (Hairer, Nørsett & Wanner 1993, §I.7)"};

class Euler : public Scheme {
 public:
  const SchemeInfo& info() const override { return schemes::info; }
  void start(SecondOrderSystem& sys, Phase&, double) override {
    a_.assign(sys.dof(), 0.0);
    r_.assign(sys.spring_dof(), 0.0);
  }
  void step(SecondOrderSystem& sys, Phase& p, double dt) override {
    evaluate(sys, p.q, p.u, p.s, a_, r_);
    axpy(dt, p.u, p.q);  // q += Δt u_n
    axpy(dt, r_, p.s);   // s += Δt r_n
    axpy(dt, a_, p.u);   // u += Δt a_n
  }

 private:
  Vector a_, r_;
};

}  // namespace

std::unique_ptr<Scheme> make_euler() { return std::make_unique<Euler>(); }

}  // namespace impactdem::schemes
