// Beeman's scheme (Beeman 1976, J. Comput. Phys. 20, 130) in its
// predictor–corrector form for velocity-dependent forces:
//   q_{n+1}  = q_n + Δt u_n + Δt²/6 (4 a_n − a_{n−1})
//   u^p      = u_n + Δt/2 (3 a_n − a_{n−1})                (predicted, for the force)
//   s_{n+1}  = s_n + Δt/2 (3 r_n − r_{n−1})                (Adams–Bashforth 2 on s' = r)
//   a_{n+1}, r_{n+1} = a, r(q_{n+1}, u^p, s_{n+1})
//   u_{n+1}  = u_n + Δt/6 (2 a_{n+1} + 5 a_n − a_{n−1})
// Order 2 (its positions are those of Verlet), one force evaluation per
// step, stable for ωΔt < 2 on x'' = −ω²x. Start: a_{−1} = a_0, r_{−1} = r_0.
#include "schemes/factories.hpp"

namespace impactdem::schemes {
namespace {

const SchemeInfo info{IntegratorMethod::beeman, "beeman", 2, 1, 21, 2.0, 2.0, true,
                      "Beeman 1976, J. Comput. Phys. 20, 130; Allen & Tildesley 1987 §3.2.1"};

class Beeman : public Scheme {
 public:
  const SchemeInfo& info() const override { return schemes::info; }
  void start(SecondOrderSystem& sys, Phase& p, double) override {
    a_.assign(sys.dof(), 0.0);
    r_.assign(sys.spring_dof(), 0.0);
    evaluate(sys, p.q, p.u, p.s, a_, r_);
    a_prev_ = a_;
    r_prev_ = r_;
  }
  void step(SecondOrderSystem& sys, Phase& p, double dt) override {
    const std::size_t n = p.q.size();
    up_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      p.q[i] += dt * p.u[i] + dt * dt / 6.0 * (4.0 * a_[i] - a_prev_[i]);
      up_[i] = p.u[i] + 0.5 * dt * (3.0 * a_[i] - a_prev_[i]);
    }
    for (std::size_t i = 0; i < p.s.size(); ++i) p.s[i] += 0.5 * dt * (3.0 * r_[i] - r_prev_[i]);
    a_next_.resize(n);
    r_next_.resize(p.s.size());
    evaluate(sys, p.q, up_, p.s, a_next_, r_next_);
    for (std::size_t i = 0; i < n; ++i) p.u[i] += dt / 6.0 * (2.0 * a_next_[i] + 5.0 * a_[i] - a_prev_[i]);
    a_prev_.swap(a_);
    a_.swap(a_next_);
    r_prev_.swap(r_);
    r_.swap(r_next_);
  }

 private:
  Vector a_, a_prev_, a_next_, r_, r_prev_, r_next_, up_;
};

}  // namespace

std::unique_ptr<Scheme> make_beeman() { return std::make_unique<Beeman>(); }

}  // namespace impactdem::schemes
