// integrate_arkode: the ARKODE reference path for few-particle scenes
// (docs/arkode.md). The loop below fixes the order of one run:
//   initial modes → (evolve to the next output time | to the next root)
//   → on a root: handle the events, rebuild y, restart the stepper
//   → on an output time: sample.
// The ODE is arkode_model.hpp's, the events arkode_events.hpp's, the
// SUNDIALS objects arkode_stepper.hpp's.
#include "fewbody/arkode_integrator.hpp"

#include <arkode/arkode.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "fewbody/arkode_events.hpp"
#include "fewbody/arkode_model.hpp"
#include "fewbody/arkode_stepper.hpp"
#include "fewbody/sundials_check.hpp"
#include "schemes/integrator_names.hpp"

namespace impactdem {
namespace {

using arkode::Evaluation;
using arkode::Model;

// The Zeno guard (ArkodeDriver::on_roots): more than 100 events within
// 10⁻⁹ of the run's duration of each other. Real events of a contact are
// its duration (≥ 10⁻⁵ of a run here) apart; a chattering one is ulps apart.
constexpr int kMaxEventsInBurst = 100;
constexpr double kEventBurstWindow = 1e-9;

// Bound on the step so that no contact can start and end unseen inside one
// step: roots are only detected through a sign change between step ends,
// and a free pair could pass through each other inside a long step (free
// flight has no local error, so the steps grow without bound). Over a
// quarter of the sum of the radii at the current relative speed (uniform
// gravity does not change a relative velocity), and for walls a quarter of
// the radius at the normal speed plus sqrt(g R). Active contacts need no
// bound: their own error control limits h. 0 = none.
double max_step(const FewBodySystem& sys, const Model& model, const Evaluation& e) {
  double h = std::numeric_limits<double>::infinity();
  const double g = sys.gravity.norm();
  for (const auto& c : model.contacts()) {
    if (c.active()) continue;
    const int i = c.id.i;
    if (c.id.j >= 0) {
      const double u = (e.v[i] - e.v[c.id.j]).norm();
      if (u > 0.0) h = std::min(h, (sys.radius[i] + sys.radius[c.id.j]) / u);
    } else {
      const double u = std::abs(e.v[i].dot(sys.walls[c.id.wall].normal)) + std::sqrt(g * sys.radius[i]);
      if (u > 0.0) h = std::min(h, sys.radius[i] / u);
    }
  }
  return std::isfinite(h) ? 0.25 * h : 0.0;
}

bool all_finite(const std::vector<double>& y) {
  for (const double q : y)
    if (!std::isfinite(q)) return false;
  return true;
}

void check_inputs(const FewBodySystem& sys, const FewBodyState& s,
                  const IntegratorSettings& settings, const IntegrateOptions& options) {
  auto fail = [](const std::string& m) { throw std::invalid_argument("integrate_arkode: " + m); };
  if (sys.size() == 0) fail("no particles");
  if (s.x.size() != sys.size() || s.v.size() != sys.size() || s.w.size() != sys.size())
    fail("the state does not match the system's particle count");
  for (std::size_t p = 0; p < sys.size(); ++p)
    if (!s.x[p].allFinite() || !s.v[p].allFinite() || !s.w[p].allFinite())
      fail("particle " + std::to_string(p) + " has a non-finite initial position or velocity");
  if (!(options.duration > 0.0)) fail("duration must be > 0");
  if (!(settings.rtol > 0.0)) fail("rtol must be > 0");
  if (!(settings.atol > 0.0)) fail("atol must be > 0");
  if (sys.law.model == ContactModel::spring_dashpot && sys.law.spring_dashpot.tangential_damping > 0.0 &&
      sys.law.spring_dashpot.mu > 0.0)
    fail("spring_dashpot with tangential_damping > 0 has no slip mode here (its capped spring depends on the "
         "acceleration): set tangential_damping = 0 or use a fixed-step method");
  if (!find_arkode_table(settings.scheme))
    fail("unknown scheme \"" + settings.scheme + "\"; valid: " + arkode_scheme_list());
}

// One ARKODE run, in the order of the file comment: start() sets the
// initial modes, step() evolves to the next output time or root (and
// handles the events there), finish() records the last good state.
class ArkodeDriver {
 public:
  ArkodeDriver(const FewBodySystem& sys, const IntegratorSettings& settings, const IntegrateOptions& options,
               ArkodeRun& run)
      : sys_(sys), settings_(settings), options_(options), res_(run.result), model_(sys),
        sink_{&run.result.contacts, &run.events}, t_end_(options.duration),
        every_step_(options.record_samples && options.output_interval <= 0.0) {}

  void run(const FewBodyState& initial) {
    if (!start(initial)) return;
    while (t_ < t_end_ && step()) {
    }
    finish();
  }

 private:
  // Initial modes; false when an initial overlap is already past the guard
  // (the run ends at its initial state).
  bool start(const FewBodyState& initial);
  // One evolve call and what it returned; false: the run stops.
  bool step();
  // The roots that fired at t: mode changes, then a restart; false: the run stops.
  bool on_roots();
  void restart();
  double next_output() const;
  // `e_` always holds the decoded, evaluated state at t_.
  void record() {
    if (res_.samples.empty() || res_.samples.back().t < t_) res_.samples.push_back({t_, model_.particles(e_)});
  }
  void finish();
  // The energy guard (docs/arkode.md "5. Step-size cap and guards"): the stop, if the state
  // in e_ at t has more energy than the run started with, past the bound.
  std::optional<RunFailure> energy_growth(double t);

  const FewBodySystem& sys_;
  const IntegratorSettings& settings_;
  const IntegrateOptions& options_;
  FewBodyResult& res_;
  Model model_;
  const arkode::EventSink sink_;
  double t_ = 0.0;
  const double t_end_;
  Evaluation e_;
  std::vector<double> y_;
  double length_ = 0.0;  // ℓ of the initial state (model.length_scale)
  std::vector<arkode::Root> roots_;
  Evaluation root_eval_;
  std::optional<arkode::Stepper> stepper_;
  const bool every_step_;
  std::int64_t k_out_ = 1;
  double t_good_ = 0.0;  // last good state: (t_good, y_good) in the current layout
  std::vector<double> y_good_;
  // A burst of events: those within kEventBurstWindow × t_end of its first.
  // More than kMaxEventsInBurst there is a Zeno chatter (a contact opening
  // and closing again and again a few ulps of time apart), not progress.
  double t_burst_ = -1.0;
  int events_in_burst_ = 0;
  // E_ref = E₀; S = max(|E₀|, the largest kinetic energy seen) (guards/energy_guard.hpp)
  EnergyGuard energy_guard_{0.0, 0.0};
};

bool ArkodeDriver::start(const FewBodyState& initial) {
  model_.load(initial, e_);
  const auto initial_failure = arkode::initialise_modes(model_, t_, e_, sink_);
  model_.encode(e_, y_);
  res_.energy_initial = mechanical_energy(sys_, initial, model_.histories(e_));
  energy_guard_ = EnergyGuard::at_start(res_.energy_initial, kinetic_energy(sys_, initial));
  res_.samples.push_back({t_, initial});
  if (initial_failure) {
    res_.failure = *initial_failure;
    res_.final_state = initial;
    res_.energy_final = res_.energy_initial;
    return false;
  }
  // ℓ of the initial state, kept for the run (a restart at an event, where
  // the relative speeds pass through zero, must not tighten it to nothing).
  length_ = model_.length_scale(e_);
  roots_ = arkode::build_roots(model_);
  const ArkodeTable table = *find_arkode_table(settings_.scheme);  // checked by check_inputs
  stepper_.emplace(
      table.implicit ? arkode::Scheme::implicit_dirk : arkode::Scheme::explicit_rk, settings_.rtol,
      [this](double, const double* yy, double* yd) { return model_.rhs(yy, yd); },
      [this](double, const double* yy, double* g) {
        model_.decode(yy, root_eval_);
        model_.evaluate(root_eval_);
        arkode::evaluate_roots(model_, roots_, root_eval_, g);
      });
  if (settings_.scheme != "explicit" && settings_.scheme != "implicit") stepper_->use_table(std::string(table.name));
  restart();
  t_good_ = t_;
  y_good_ = y_;
  return true;
}

void ArkodeDriver::restart() {
  std::vector<int> directions;
  for (const auto& r : roots_) directions.push_back(r.direction);
  const Model::Tolerances tol = model_.tolerances(settings_.atol, length_);
  stepper_->restart(t_, y_, tol.atol, tol.relative, directions, t_end_, max_step(sys_, model_, e_));
}

double ArkodeDriver::next_output() const {
  if (!options_.record_samples || every_step_) return t_end_;
  const double tk = static_cast<double>(k_out_) * options_.output_interval;
  return tk < t_end_ ? tk : t_end_;
}

bool ArkodeDriver::step() {
  const double tout = next_output();
  if (tout - t_ <= 4.0 * std::numeric_limits<double>::epsilon() * std::abs(tout)) {
    record();  // an event landed on the output time
    ++k_out_;
    return tout < t_end_;
  }
  int flag = 0;
  double t_ret = t_;
  try {
    flag = stepper_->evolve(tout, every_step_, y_, t_ret);
  } catch (const SundialsError& err) {
    res_.failure = RunFailure{std::string("ARKODE failure: ") + err.what(), t_good_};
    return false;
  }
  if (!all_finite(y_)) {
    std::ostringstream msg;
    msg << "non-finite state (NaN/Inf) at t = " << t_ret << " s";
    res_.failure = RunFailure{msg.str(), t_good_};
    return false;
  }
  t_ = t_ret;
  model_.decode(y_.data(), e_);
  model_.evaluate(e_);
  arkode::track_max_overlap(model_, e_, res_.contacts);
  if (auto grown = energy_growth(t_)) {
    res_.failure = std::move(grown);
    return false;
  }
  if (flag == ARK_ROOT_RETURN) return on_roots();
  t_good_ = t_;
  y_good_ = y_;
  record();
  if (!every_step_) ++k_out_;
  stepper_->set_max_step(max_step(sys_, model_, e_));
  return true;
}

bool ArkodeDriver::on_roots() {
  if (t_burst_ >= 0.0 && t_ - t_burst_ <= kEventBurstWindow * t_end_) {
    ++events_in_burst_;
  } else {
    t_burst_ = t_;
    events_in_burst_ = 0;
  }
  const auto failure = arkode::handle_events(model_, roots_, stepper_->roots_found(), t_, e_, sink_);
  model_.encode(e_, y_);
  t_good_ = t_;
  y_good_ = y_;
  if (failure) {
    record();  // the state at the guard is the last good one
    res_.failure = *failure;
    return false;
  }
  if (events_in_burst_ > kMaxEventsInBurst) {
    std::ostringstream msg;
    msg << "event loop: more than " << kMaxEventsInBurst << " events within " << kEventBurstWindow * t_end_
        << " s of t = " << t_burst_ << " s without progress (a contact chattering open and closed)";
    res_.failure = RunFailure{msg.str(), t_};
    record();
    return false;
  }
  roots_ = arkode::build_roots(model_);
  restart();
  if (every_step_) record();
  return true;
}

std::optional<RunFailure> ArkodeDriver::energy_growth(double t) {
  if (!options_.energy_guard || !law_is_dissipative(sys_.contact, sys_.law)) return std::nullopt;
  const FewBodyState now = model_.particles(e_);
  const double e = mechanical_energy(sys_, now, model_.histories(e_));
  energy_guard_.widen_scale(kinetic_energy(sys_, now));
  if (energy_guard_.holds(e, kArkodeEnergyGrowthTolerance)) return std::nullopt;
  const double bound = energy_guard_.allowed_growth(kArkodeEnergyGrowthTolerance);
  std::ostringstream msg;
  msg.precision(10);
  msg << "energy grew in a dissipative scene: E = " << e << " J at t = " << t << " s > E(0) = " << res_.energy_initial
      << " J (+" << bound << " J allowed: " << kArkodeEnergyGrowthTolerance << " of the energy scale); rtol "
      << settings_.rtol << " and atol " << settings_.atol << " are too loose for scheme " << settings_.scheme;
  return RunFailure{msg.str(), t_good_};
}

// Final state: the last good one (the end of the run unless it failed).
void ArkodeDriver::finish() {

  t_ = t_good_;
  model_.decode(y_good_.data(), e_);
  model_.evaluate(e_);
  record();
  res_.final_time = t_good_;
  res_.final_state = model_.particles(e_);
  res_.energy_final = mechanical_energy(sys_, res_.final_state, model_.histories(e_));
  res_.steps = stepper_->steps();
  res_.force_evals = stepper_->rhs_evals();
}

}  // namespace

ArkodeRun integrate_arkode_with_events(const FewBodySystem& sys, const FewBodyState& initial,
                                       const IntegratorSettings& settings,
                                       const IntegrateOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  check_inputs(sys, initial, settings, options);
  ArkodeRun run;
  ArkodeDriver(sys, settings, options, run).run(initial);
  run.result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return run;
}

FewBodyResult integrate_arkode(const FewBodySystem& sys, const FewBodyState& initial,
                               const IntegratorSettings& settings, const IntegrateOptions& options) {
  return integrate_arkode_with_events(sys, initial, settings, options).result;
}

}  // namespace impactdem
