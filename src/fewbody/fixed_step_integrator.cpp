// integrate_fixed_step: any fixed-step scheme of src/schemes/ on an explicit
// few-particle scene (docs/integrators.md). The run loop and its guards are
// fewbody/fixed_step_loop.hpp's, the same as velocity Verlet's; the step is
// the scheme's, through FewBodyDynamics.
#include <cmath>
#include <sstream>
#include <utility>

#include "fewbody/few_body_dynamics.hpp"
#include "fewbody/fixed_step_loop.hpp"
#include "fewbody/integrate.hpp"
#include "physics/stability.hpp"
#include "schemes/integrator_names.hpp"
#include "schemes/scheme.hpp"

namespace impactdem {

void check_scheme_time_step(const FewBodySystem& sys, const IntegratorSettings& settings) {
  if (settings.method == IntegratorMethod::arkode || settings.allow_unstable_dt) return;
  if (settings.method == IntegratorMethod::verlet) return check_time_step(sys, settings);
  const schemes::SchemeInfo& info = schemes::scheme_info(settings.method);
  const StabilityLimit lim = law_stability_limit(sys.contact, sys.law, sys.stiffest_contact(), info.k_runtime);
  if (settings.dt <= lim.dt_critical) return;
  std::ostringstream s;
  if (info.k_runtime <= 0.0) {
    s << "[integrator] method = \"" << info.name << "\" is unstable at every Δt on an undamped contact "
      << "(K_crit = 0, docs/integrators.md); set [integrator] allow_unstable_dt = true to run it anyway";
  } else {
    s << "[integrator] dt = " << settings.dt << " s is above the " << info.name << " stability limit "
      << "Δt_crit = K/ω_max = " << lim.dt_critical << " s (K = " << info.k_runtime << ", docs/integrators.md; "
      << "stiffest mode: " << lim.mode << ", ω_max = " << lim.omega_max << " 1/s); use dt ≤ " << lim.dt_safe
      << " s (Δt_crit/10), or set [integrator] allow_unstable_dt = true";
  }
  throw StabilityError(s.str());
}

namespace {

bool finite_phase(const schemes::Phase& p) {
  for (const auto* v : {&p.q, &p.u, &p.s})
    for (double x : *v)
      if (!std::isfinite(x)) return false;
  return true;
}

// A scheme of src/schemes/ as the fixed-step loop's stepper: the phase
// (q, u, s) of FewBodyDynamics; the particles are read from it on demand.
class SchemeStepper final : public FixedStepper {
 public:
  SchemeStepper(const FewBodySystem& sys, const FewBodyState& initial, std::unique_ptr<schemes::Scheme> scheme)
      : dyn_(sys), scheme_(std::move(scheme)), p_(dyn_.to_phase(initial)) {}
  std::string_view name() const override { return scheme_->info().name; }
  bool exact_free_flight() const override { return scheme_->info().exact_free_flight; }
  void start(double dt) override { scheme_->start(dyn_, p_, dt); }
  void step(double dt) override { scheme_->step(dyn_, p_, dt); }
  std::size_t candidate_count() const override { return dyn_.candidates().size(); }
  ContactId candidate(std::size_t c) const override { return dyn_.candidates()[c]; }
  ContactKinematics kinematics(std::size_t c) const override { return dyn_.kinematics(p_.q, p_.u, c); }
  bool finite() const override { return finite_phase(p_); }
  const FewBodyState& state() override { return state_ = dyn_.to_state(p_); }
  ContactHistories histories() const override { return dyn_.histories(p_); }
  void keep_as_good() override { last_good_ = p_; }
  void restore_good() override { p_ = last_good_; }
  std::int64_t force_evals(std::int64_t) const override { return scheme_->force_evals(); }

 private:
  FewBodyDynamics dyn_;
  std::unique_ptr<schemes::Scheme> scheme_;
  schemes::Phase p_, last_good_;
  FewBodyState state_;
};

}  // namespace

FewBodyResult integrate_fixed_step(const FewBodySystem& sys, const FewBodyState& initial,
                                   const IntegratorSettings& settings, const IntegrateOptions& options) {
  check_scheme_time_step(sys, settings);
  return integrate_with_scheme(sys, initial, schemes::make_scheme(settings.method), settings, options);
}

FewBodyResult integrate_with_scheme(const FewBodySystem& sys, const FewBodyState& initial,
                                    std::unique_ptr<schemes::Scheme> scheme, const IntegratorSettings& settings,
                                    const IntegrateOptions& options) {
  SchemeStepper stepper(sys, initial, std::move(scheme));
  return run_fixed_steps(sys, initial, stepper, settings.dt, options);
}

}  // namespace impactdem
