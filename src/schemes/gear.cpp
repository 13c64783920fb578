// Gear predictor–corrector (Gear 1971, "Numerical initial value problems in
// ODEs", §9; coefficients as tabulated in Allen & Tildesley 1987, Computer
// Simulation of Liquids, Appendix E), Nordsieck form. gearN keeps N+1 scaled
// derivatives of q (second-order equation) and N of s (first-order):
//   R_k = Δt^k/k! d^k q/dt^k  (k = 0…N),   Z_k = Δt^k/k! d^k s/dt^k  (k = 0…N−1)
// Predict (Taylor, the Pascal triangle):  R_k^p = Σ_{j≥k} C(j,k) R_j,  Z likewise
// Evaluate once:  a, r = a, r(R_0^p, R_1^p/Δt, Z_0^p)
// Correct:        ΔR = Δt²/2 a − R_2^p,  R_k = R_k^p + c_k ΔR
//                 ΔZ = Δt r − Z_1^p,     Z_k = Z_k^p + d_k ΔZ
// Corrector coefficients, second-order equations (c_0 … c_N):
//   gear3 (4 values)  1/6, 5/6, 1, 1/3
//   gear4 (5 values)  19/120, 3/4, 1, 1/2, 1/12
//   gear5 (6 values)  3/20, 251/360, 1, 11/18, 1/6, 1/60
// first-order equations (d_0 … d_{N−1}), for the springs:
//   3 values  5/12, 1, 1/2;   4 values  3/8, 1, 3/4, 1/6;   5 values  251/720, 1, 11/12, 1/3, 1/24
// The velocity used by the force (damping sign, slip) is the predicted
// R_1^p/Δt; one corrector pass (no iteration): one force evaluation per step.
// Nominal order N (local error O(Δt^{N+1})). Start: R_2 = Δt²/2 a(t₀),
// higher derivatives zero. Not exact in free flight after a contact: the
// higher derivatives the contact left in R_3… decay over a few steps only,
// so the flight right after a contact carries a small spurious acceleration.
#include <array>
#include <stdexcept>

#include "schemes/factories.hpp"

namespace impactdem::schemes {
namespace {

// doubles per particle: (N+1) values of x and of θ-with-ω (the θ value itself is not needed: 3N)
const SchemeInfo info3{IntegratorMethod::gear3, "gear3", 3, 1, 21, std::nullopt, 1.41, false,
                       "Gear 1971 §9; Allen & Tildesley 1987, App. E (4-value)"};
const SchemeInfo info4{IntegratorMethod::gear4, "gear4", 4, 1, 27, std::nullopt, 0.32, false,
                       "Gear 1971 §9; Allen & Tildesley 1987, App. E (5-value)"};
const SchemeInfo info5{IntegratorMethod::gear5, "gear5", 5, 1, 33, std::nullopt, 0.40, false,
                       "Gear 1971 §9; Allen & Tildesley 1987, App. E (6-value)"};

constexpr std::array<std::array<double, 6>, 3> c_second = {{
    {1.0 / 6.0, 5.0 / 6.0, 1.0, 1.0 / 3.0, 0.0, 0.0},
    {19.0 / 120.0, 3.0 / 4.0, 1.0, 1.0 / 2.0, 1.0 / 12.0, 0.0},
    {3.0 / 20.0, 251.0 / 360.0, 1.0, 11.0 / 18.0, 1.0 / 6.0, 1.0 / 60.0},
}};
constexpr std::array<std::array<double, 5>, 3> d_first = {{
    {5.0 / 12.0, 1.0, 1.0 / 2.0, 0.0, 0.0},
    {3.0 / 8.0, 1.0, 3.0 / 4.0, 1.0 / 6.0, 0.0},
    {251.0 / 720.0, 1.0, 11.0 / 12.0, 1.0 / 3.0, 1.0 / 24.0},
}};

// R_k ← Σ_{j≥k} C(j,k) R_j, in place (the Nordsieck predictor, exact for a
// polynomial of degree < size): repeated partial sums from the top.
void predict(std::vector<Vector>& r) {
  const int m = static_cast<int>(r.size());
  for (int k = 0; k < m - 1; ++k)
    for (int j = m - 2; j >= k; --j) axpy(1.0, r[j + 1], r[j]);
}

class Gear : public Scheme {
 public:
  explicit Gear(int order) : order_(order) {
    if (order < 3 || order > 5) throw std::invalid_argument("gear: order must be 3, 4 or 5");
  }
  const SchemeInfo& info() const override { return order_ == 3 ? info3 : order_ == 4 ? info4 : info5; }
  void start(SecondOrderSystem& sys, Phase& p, double dt) override {
    a_.assign(sys.dof(), 0.0);
    r_.assign(sys.spring_dof(), 0.0);
    evaluate(sys, p.q, p.u, p.s, a_, r_);
    R_.assign(order_ + 1, Vector(sys.dof(), 0.0));
    Z_.assign(order_, Vector(sys.spring_dof(), 0.0));
    R_[0] = p.q;
    axpy(dt, p.u, R_[1]);
    axpy(0.5 * dt * dt, a_, R_[2]);
    Z_[0] = p.s;
    axpy(dt, r_, Z_[1]);
  }
  void step(SecondOrderSystem& sys, Phase& p, double dt) override {
    predict(R_);
    predict(Z_);
    up_ = R_[1];
    for (double& x : up_) x /= dt;  // predicted velocity R_1^p/Δt
    evaluate(sys, R_[0], up_, Z_[0], a_, r_);
    const auto& c = c_second[order_ - 3];
    const auto& d = d_first[order_ - 3];
    // ΔR = Δt²/2 a − R_2^p;  ΔZ = Δt r − Z_1^p
    dR_ = R_[2];
    for (std::size_t i = 0; i < dR_.size(); ++i) dR_[i] = 0.5 * dt * dt * a_[i] - dR_[i];
    dZ_ = Z_[1];
    for (std::size_t i = 0; i < dZ_.size(); ++i) dZ_[i] = dt * r_[i] - dZ_[i];
    for (int k = 0; k <= order_; ++k) axpy(c[k], dR_, R_[k]);
    for (int k = 0; k < order_; ++k) axpy(d[k], dZ_, Z_[k]);
    p.q = R_[0];
    p.u = R_[1];
    for (double& x : p.u) x /= dt;
    p.s = Z_[0];
  }

 private:
  int order_;
  std::vector<Vector> R_, Z_;
  Vector a_, r_, up_, dR_, dZ_;
};

}  // namespace

std::unique_ptr<Scheme> make_gear(int order) { return std::make_unique<Gear>(order); }

}  // namespace impactdem::schemes
