// Classical fourth-order Runge–Kutta on y = (q, u, s), y' = f(y) = (u, a, r):
//   k1 = f(y_n), k2 = f(y_n + Δt/2 k1), k3 = f(y_n + Δt/2 k2), k4 = f(y_n + Δt k3)
//   y_{n+1} = y_n + Δt/6 (k1 + 2k2 + 2k3 + k4)
// Order 4, four force evaluations per step. The spring is projected (cap,
// tangent plane) at every stage evaluation. On x'' = −ω²x the stability
// polynomial 1 + z + z²/2 + z³/6 + z⁴/24 has |·| ≤ 1 on the imaginary axis
// up to |z| = ωΔt = 2√2.
#include <cmath>

#include "schemes/factories.hpp"

namespace impactdem::schemes {
namespace {

const SchemeInfo info{IntegratorMethod::rk4, "rk4", 4, 4, 36, 2.0 * std::sqrt(2.0), 2.0 * std::sqrt(2.0), true,
                      "Kutta 1901; Hairer, Nørsett & Wanner 1993, §II.1"};

class Rk4 : public Scheme {
 public:
  const SchemeInfo& info() const override { return schemes::info; }
  void start(SecondOrderSystem&, Phase&, double) override {}
  void step(SecondOrderSystem& sys, Phase& p, double dt) override {
    static constexpr double c[4] = {0.0, 0.5, 0.5, 1.0};   // stage times
    static constexpr double w[4] = {1.0, 2.0, 2.0, 1.0};   // weights /6
    dq_.assign(p.q.size(), 0.0);
    du_.assign(p.u.size(), 0.0);
    ds_.assign(p.s.size(), 0.0);
    a_.resize(p.u.size());
    r_.resize(p.s.size());
    for (int k = 0; k < 4; ++k) {
      if (k == 0) {  // stage 1 at y_n itself: projects the step's starting spring
        evaluate(sys, p.q, p.u, p.s, a_, r_);
        q0_ = p.q;
        u0_ = p.u;
        s0_ = p.s;
        up_ = p.u;
        axpy(w[0], up_, dq_);
        axpy(w[0], a_, du_);
        axpy(w[0], r_, ds_);
        continue;
      }
      // stage state y_n + c_k Δt k_{k−1}: k_q = u, k_u = a, k_s = r of the previous stage
      qs_ = q0_;
      us_ = u0_;
      ss_ = s0_;
      axpy(c[k] * dt, up_, qs_);
      axpy(c[k] * dt, a_, us_);
      axpy(c[k] * dt, r_, ss_);
      evaluate(sys, qs_, us_, ss_, a_, r_);
      up_ = us_;  // k_q of this stage = its velocity
      axpy(w[k], up_, dq_);
      axpy(w[k], a_, du_);
      axpy(w[k], r_, ds_);
    }
    p.q = q0_;
    p.u = u0_;
    p.s = s0_;
    axpy(dt / 6.0, dq_, p.q);
    axpy(dt / 6.0, du_, p.u);
    axpy(dt / 6.0, ds_, p.s);
  }

 private:
  Vector q0_, u0_, s0_, qs_, us_, ss_, dq_, du_, ds_, a_, r_, up_;
};

}  // namespace

std::unique_ptr<Scheme> make_rk4() { return std::make_unique<Rk4>(); }

}  // namespace impactdem::schemes
