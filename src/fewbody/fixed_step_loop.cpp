#include "fewbody/fixed_step_loop.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "fewbody/contact_tracker.hpp"
#include "guards/run_guards.hpp"

namespace impactdem {
namespace {

double smallest_radius(const FewBodySystem& sys) {
  double r_min = sys.radius.empty() ? 0.0 : sys.radius[0];
  for (double r : sys.radius) r_min = std::min(r_min, r);
  return r_min;
}

// One run of the loop: the stepper, the contact episodes and the guards'
// state between steps.
class FixedStepRun {
 public:
  FixedStepRun(const FewBodySystem& sys, FixedStepper& stepper, double dt, const IntegrateOptions& options)
      : sys_(sys), stepper_(stepper), dt_(dt), min_radius_(smallest_radius(sys)),
        energy_guarded_(law_is_dissipative(sys.contact, sys.law) && options.energy_guard) {}

  // ξ_n of every candidate at time t: the tracker's episodes, whether any
  // contact is open and the deepest overlap.
  void observe(double t) {
    any_contact_ = false;
    deepest_ = 0.0;
    for (std::size_t c = 0; c < stepper_.candidate_count(); ++c) {
      const ContactKinematics k = stepper_.kinematics(c);
      tracker_.observe(c, stepper_.candidate(c), t, k.overlap, k.overlap_rate);
      any_contact_ = any_contact_ || k.overlap > 0.0;
      deepest_ = std::max(deepest_, k.overlap);
    }
  }

  // E₀ of the initial state; the guard's scale starts at max(|E₀|, K₀).
  double start(const FewBodyState& initial) {
    observe(0.0);
    stepper_.start(dt_);
    const double e0 = mechanical_energy(sys_, initial, stepper_.histories());
    energy_ = EnergyGuard::at_start(e0, kinetic_energy(sys_, initial));
    stepper_.keep_as_good();
    return e0;
  }

  // The run guards after a step, in order: finite state, overlap, energy.
  std::optional<std::string> guard_failure() {
    if (!stepper_.finite()) return "state became NaN/Inf";
    if (overlap_too_deep(deepest_, min_radius_)) {
      std::ostringstream m;
      m << "overlap " << deepest_ << " m exceeds " << kMaxOverlapFraction << " of the smallest radius (" << min_radius_
        << " m): the contact is too soft for this impact (raise kn or lower the speed)";
      return m.str();
    }
    return energy_guarded_ ? energy_failure() : std::nullopt;
  }

  ContactTracker& tracker() { return tracker_; }

 private:
  // Between contacts E may not rise above its last contact-free value by
  // more than rounding (kFreeFlightEnergyTolerance; checked only for a
  // scheme exact in free flight), inside contacts not by more than
  // kContactEnergyTolerance of the scale.
  std::optional<std::string> energy_failure() {
    const FewBodyState& s = stepper_.state();
    const double e = mechanical_energy(sys_, s, stepper_.histories());
    energy_.widen_scale(kinetic_energy(sys_, s));
    const double tolerance = any_contact_ ? kContactEnergyTolerance : kFreeFlightEnergyTolerance;
    std::optional<std::string> failure;
    if ((any_contact_ || stepper_.exact_free_flight()) && !energy_.holds(e, tolerance)) {
      std::ostringstream m;
      m << "energy grew in a dissipative scene: E = " << e << " J > " << energy_.reference() << " J (+"
        << energy_.allowed_growth(tolerance) << " J tolerance) "
        << (any_contact_ ? "during a contact" : "between contacts") << "; Δt = " << dt_
        << " s is too large for this scene";
      failure = m.str();
    }
    if (!any_contact_) energy_.rebase(e);
    return failure;
  }

  const FewBodySystem& sys_;
  FixedStepper& stepper_;
  const double dt_;
  const double min_radius_;
  const bool energy_guarded_;
  ContactTracker tracker_;
  EnergyGuard energy_{0.0, 0.0};
  bool any_contact_ = false;
  double deepest_ = 0.0;
};

}  // namespace

// The steps, each followed by the guards; a tripped guard rolls the state,
// time and step count back to the last good step.
FewBodyResult run_fixed_steps(const FewBodySystem& sys, const FewBodyState& initial, FixedStepper& stepper, double dt,
                              const IntegrateOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  FewBodyResult result;
  FixedStepRun run(sys, stepper, dt, options);
  result.energy_initial = run.start(initial);
  result.samples.push_back({0.0, initial});
  double next_output = options.output_interval;

  const std::int64_t steps = static_cast<std::int64_t>(std::ceil(options.duration / dt - 1e-9));
  double t = 0.0;
  std::int64_t step = 0;
  for (step = 1; step <= steps; ++step) {
    stepper.step(dt);
    t = static_cast<double>(step) * dt;
    run.observe(t);
    if (const std::optional<std::string> failure = run.guard_failure()) {
      std::ostringstream m;
      m << stepper.name() << " stopped at t = " << t << " s (step " << step << "): " << *failure;
      result.failure = RunFailure{m.str(), t};
      stepper.restore_good();
      t -= dt;
      --step;
      break;
    }
    stepper.keep_as_good();
    if (options.record_samples && t >= next_output - 1e-9 * dt) {
      result.samples.push_back({t, stepper.state()});
      next_output = options.output_interval > 0.0
                        ? options.output_interval * std::floor(t / options.output_interval + 1.0 + 1e-9)
                        : 0.0;
    }
  }
  if (step > steps) step = steps;
  result.final_state = stepper.state();
  if (result.samples.back().t != t) result.samples.push_back({t, result.final_state});
  result.steps = step;
  result.force_evals = stepper.force_evals(step);
  result.contacts = run.tracker().episodes();
  result.energy_final = mechanical_energy(sys, result.final_state, stepper.histories());
  result.final_time = t;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace impactdem
