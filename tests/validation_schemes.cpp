// The fixed-step schemes against theory (docs/integrators.md): stability
// limits on x'' = −ω²x, restitution at T/200, and the convergence order on
// the elastic contact (the reduced orders docs/integrators.md §5 derives).
#include <gsl/gsl_fit.h>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fewbody/integrate.hpp"
#include "physics/closed_forms.hpp"
#include "schemes/integrator_names.hpp"
#include "schemes/scheme.hpp"
#include "integrators/integrator_cases.hpp"
#include "integrators/stability_scan.hpp"

using namespace impactdem;

namespace {

StudyCase study_case(const std::string& name) {
  for (StudyCase& c : integrator_cases())
    if (c.name == name) return c;
  throw std::logic_error("no case " + name);
}

FewBodyResult run(const StudyCase& c, IntegratorMethod m, double dt, const FewBodyState& initial) {
  IntegratorSettings s;
  s.method = m;
  s.dt = dt;
  s.allow_unstable_dt = m == IntegratorMethod::euler;  // refused at every Δt otherwise (K_crit = 0)
  IntegrateOptions io;
  io.duration = c.duration;
  io.record_samples = false;
  return integrate(c.system, initial, s, io);
}

// The order docs/integrators.md §5 derives for the velocities after an
// elastic linear-spring contact at a generic phase of the step grid: the
// force's time derivative jumps at touch and separation, which caps every
// scheme of nominal order ≥ 2 at 2 (Tuley et al. 2010); symplectic Euler's
// velocities in free flight are velocity Verlet's, so it shows 2 as well;
// explicit Euler stays at 1.
double expected_elastic_order(IntegratorMethod m) {
  if (m == IntegratorMethod::euler) return 1.0;
  return 2.0;
}

}  // namespace

// K_crit by bisection (integrators/stability_scan.hpp) within 2% of the
// linear-stability value where one is known (Verlet 2, RK4 2√2, ...), and 0
// for explicit Euler.
TEST(SchemeStability, MeasuredKCriticalMatchesTheory) {
  EXPECT_NEAR(schemes::scheme_info(IntegratorMethod::verlet).k_theory.value(), 2.0, 1e-12);
  EXPECT_NEAR(schemes::scheme_info(IntegratorMethod::rk4).k_theory.value(), 2.0 * std::sqrt(2.0), 1e-12);
  for (IntegratorMethod m : schemes::fixed_step_methods()) {
    const auto& info = schemes::scheme_info(m);
    if (!info.k_theory) continue;
    const double k = measure_k_critical(m, 0.0).k_critical;
    if (*info.k_theory == 0.0) EXPECT_EQ(k, 0.0) << info.name;
    else EXPECT_NEAR(k, *info.k_theory, 0.02 * *info.k_theory) << info.name;
  }
}

// Every scheme but explicit Euler at Δt = T/200 gives the binary
// restitution within 1% of e = 0.5. Explicit Euler cannot: each step
// multiplies the oscillation's amplitude by sqrt(1 + (ωΔt)²), so over the
// loading quarter (π/2)/(ω+Δt) steps and the unloading quarter (π/2)/(ω−Δt)
// steps the speed grows by exp((π/4)(ω+ + ω−)Δt) (docs/integrators.md §5):
// 2.8% at T/200. Its restitution is checked against that prediction.
TEST(SchemeAccuracy, RestitutionWithinOnePercentAtT200) {
  const StudyCase c = study_case("binary");
  const ContactParams& p = c.system.contact;
  const double e = closed_form::restitution(p);
  ASSERT_NEAR(e, 0.5, 1e-12);
  const double dt = c.contact_time / 200.0;
  for (IntegratorMethod m : schemes::fixed_step_methods()) {
    const FewBodyResult r = run(c, m, dt, c.initial);
    ASSERT_FALSE(r.failure) << to_string(m) << ": " << r.failure->message;
    ASSERT_EQ(r.contacts.size(), 1u) << to_string(m);
    if (m != IntegratorMethod::euler) {
      EXPECT_NEAR(r.contacts[0].restitution(), e, 0.01 * e) << to_string(m);
      continue;
    }
    const double m_eff = 0.5 * c.system.mass[0];
    const double growth = std::exp(0.25 * std::numbers::pi * dt *
                                   (closed_form::loading_frequency(p, m_eff) + closed_form::unloading_frequency(p, m_eff)));
    EXPECT_GT(std::abs(r.contacts[0].restitution() - e), 0.01 * e) << "Euler met 1%: the derivation is wrong";
    EXPECT_NEAR(r.contacts[0].restitution(), e * growth, 1e-3 * e) << "euler";
  }
}

// Order of the velocity error after the elastic contact, fitted over
// Δt = T/(k φ), k = 20 … 320, φ = golden ratio (so that T/Δt is not an
// integer: on Δt = T/k the touch and separation fall at the same phase of
// a step and their errors cancel for time-symmetric schemes, §5), each
// point the largest error over 8 touch phases (the initial gap shifted by
// j/8 of v₀Δt).
TEST(SchemeAccuracy, ElasticOrderAsDerived) {
  const StudyCase c = study_case("elastic");
  const double v0 = 0.5, e_exact = 1.0;
  const double phi = 0.5 * (1.0 + std::sqrt(5.0));
  for (IntegratorMethod m : schemes::fixed_step_methods()) {
    std::vector<double> lx, ly;
    for (double k : {20.0, 40.0, 80.0, 160.0, 320.0}) {
      const double dt = c.contact_time / (k * phi);
      double err = 0.0;
      for (int j = 0; j < 8; ++j) {
        FewBodyState s = c.initial;
        s.x[0].x() -= 0.5 * v0 * dt * j / 8.0;  // sphere 0 moves at v0/2
        const FewBodyResult r = run(c, m, dt, s);
        ASSERT_FALSE(r.failure) << to_string(m);
        // after the contact: v_0 = −v₀/2 (e = 1, equal masses)
        err = std::max(err, std::abs(r.final_state.v[0].x() + 0.5 * v0 * e_exact) / v0);
      }
      lx.push_back(std::log(dt));
      ly.push_back(std::log(err));
    }
    double order = 0.0;
    // convergence order: the least-squares slope of log error against log Δt (GSL)
    double intercept = 0.0, c00 = 0.0, c01 = 0.0, c11 = 0.0, sumsq = 0.0;
    gsl_fit_linear(lx.data(), 1, ly.data(), 1, lx.size(), &intercept, &order, &c00, &c01, &c11, &sumsq);
    std::cout << to_string(m) << " elastic order " << order << " (error at the finest Δt " << std::exp(ly.back())
              << ")\n";
    EXPECT_NEAR(order, expected_elastic_order(m), 0.3) << to_string(m);
  }
}
