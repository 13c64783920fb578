#include "integrators/stability_scan.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "schemes/scheme.hpp"

namespace impactdem {
namespace {

// The model problem with ω = 1 (ω+ = 1 when damped), so that K = Δt.
class Oscillator : public schemes::SecondOrderSystem {
 public:
  explicit Oscillator(double gamma) : gamma_(gamma) {}
  std::size_t dof() const override { return 1; }
  std::size_t spring_dof() const override { return 0; }
  void evaluate(const schemes::Vector& q, const schemes::Vector& u, schemes::Vector&, schemes::Vector& a,
                schemes::Vector&) override {
    // x'' = −x (1 + γ s)/(1 + γ): loading (x ẋ > 0) at ω+ = 1, unloading at sqrt((1−γ)/(1+γ))
    const double s = q[0] * u[0] > 0.0 ? 1.0 : -1.0;
    a.assign(1, -q[0] * (1.0 + gamma_ * s) / (1.0 + gamma_));
  }
  void spring_rate(const schemes::Vector&, const schemes::Vector&, const schemes::Vector&,
                   schemes::Vector& r) override {
    r.clear();
  }

 private:
  double gamma_;
};

}  // namespace

bool bounded_at(IntegratorMethod method, double k, double gamma) {
  Oscillator osc(gamma);
  auto scheme = schemes::make_scheme(method);
  schemes::Phase p{{0.0}, {1.0}, {}};
  const double period = 2.0 * std::numbers::pi;  // of ω = 1
  const auto steps = static_cast<long>(std::ceil(1000.0 * period / k));
  const auto block = static_cast<long>(std::ceil(10.0 * period / k));
  scheme->start(osc, p, k);
  double first = 0.0, last = 0.0;
  for (long n = 1; n <= steps; ++n) {
    scheme->step(osc, p, k);
    const double x = std::abs(p.q[0]);
    if (!std::isfinite(x) || !std::isfinite(p.u[0])) return false;
    if (n <= block) first = std::max(first, x);
    if (n > steps - block) last = std::max(last, x);
    if (n > block && x > 1e6 * first) return false;  // grown past any doubt
  }
  return last <= 2.0 * first;
}

// The first loss of boundedness going up from K = 0.05 in steps of 0.05
// (some schemes are bounded again past their limit, e.g. in windows of the
// one-step matrix's trace), then bisection between the last bounded and
// the first unbounded K.
StabilityScan measure_k_critical(IntegratorMethod method, double gamma) {
  double lo = 0.05;
  if (!bounded_at(method, lo, gamma)) return {0.0, 0};
  double hi = lo;
  while (hi < 6.0 && bounded_at(method, hi + 0.05, gamma)) hi += 0.05;
  if (hi >= 6.0) return {hi, 0};
  lo = hi;
  hi = lo + 0.05;
  int n = 0;
  while (hi - lo > 1e-4 * lo) {  // to 1e-4 relative
    const double mid = 0.5 * (lo + hi);
    (bounded_at(method, mid, gamma) ? lo : hi) = mid;
    ++n;
  }
  return {lo, n};
}

}  // namespace impactdem
