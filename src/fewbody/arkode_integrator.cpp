// integrate_arkode: the ARKODE reference path for few-particle scenes
// (SPEC §3). The loop below fixes the order of one run:
//   initial modes → (evolve to the next output time | to the next root)
//   → on a root: handle the events, rebuild y, restart the stepper
//   → on an output time: sample.
// The ODE is arkode_model.hpp's, the events arkode_events.hpp's, the
// SUNDIALS objects arkode_stepper.hpp's.
#include "fewbody/arkode_integrator.hpp"

#include <arkode/arkode.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "fewbody/arkode_events.hpp"
#include "fewbody/arkode_model.hpp"
#include "fewbody/arkode_stepper.hpp"
#include "fewbody/sundials_check.hpp"
#include "scene/integrator_names.hpp"

namespace impactdem {
namespace {

using arkode::Evaluation;
using arkode::Model;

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
  if (!find_arkode_table(settings.scheme))
    fail("unknown scheme \"" + settings.scheme + "\"; valid: " + arkode_scheme_list());
}

}  // namespace

ArkodeRun integrate_arkode_with_events(const FewBodySystem& sys, const FewBodyState& initial,
                                       const IntegratorSettings& settings,
                                       const IntegrateOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  check_inputs(sys, initial, settings, options);

  ArkodeRun run;
  FewBodyResult& res = run.result;
  Model model(sys);
  const arkode::EventSink sink{&res.contacts, &run.events};

  double t = 0.0;
  const double t_end = options.duration;
  Evaluation e;
  model.load(initial, e);
  const auto initial_failure = arkode::initialise_modes(model, t, e, sink);
  std::vector<double> y;
  model.encode(e, y);
  res.energy_initial = mechanical_energy(sys, initial, model.springs(e));
  res.samples.push_back({t, initial});
  if (initial_failure) {
    res.failure = RunFailure{*initial_failure, t};
    res.final_state = initial;
    res.energy_final = res.energy_initial;
    res.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return run;
  }

  // ℓ of the initial state, kept for the run (a restart at an event, where
  // the relative speeds pass through zero, must not tighten it to nothing).
  const double length = model.length_scale(e);
  std::vector<arkode::Root> roots = arkode::build_roots(model);
  Evaluation root_eval;
  const ArkodeTable table = *find_arkode_table(settings.scheme);  // checked above
  arkode::Stepper stepper(
      table.implicit ? arkode::Scheme::implicit_dirk : arkode::Scheme::explicit_rk,
      settings.rtol, [&model](double, const double* yy, double* yd) { return model.rhs(yy, yd); },
      [&](double, const double* yy, double* g) {
        model.decode(yy, root_eval);
        model.evaluate(root_eval);
        arkode::evaluate_roots(model, roots, root_eval, g);
      });
  if (settings.scheme != "explicit" && settings.scheme != "implicit") stepper.use_table(std::string(table.name));
  auto restart = [&]() {
    std::vector<int> directions;
    for (const auto& r : roots) directions.push_back(r.direction);
    const Model::Tolerances tol = model.tolerances(settings.atol, length);
    stepper.restart(t, y, tol.atol, tol.relative, directions, t_end, max_step(sys, model, e));
  };
  restart();

  const bool every_step = options.record_samples && options.output_interval <= 0.0;
  std::int64_t k_out = 1;
  auto next_output = [&]() {
    if (!options.record_samples || every_step) return t_end;
    const double tk = static_cast<double>(k_out) * options.output_interval;
    return tk < t_end ? tk : t_end;
  };
  // `e` always holds the decoded, evaluated state at t.
  auto record = [&]() {
    if (res.samples.empty() || res.samples.back().t < t) res.samples.push_back({t, model.particles(e)});
  };

  double t_good = t;              // last good state: (t_good, y_good) in the current layout
  std::vector<double> y_good = y;
  double t_last_event = -1.0;
  int events_at_same_time = 0;
  while (t < t_end) {
    const double tout = next_output();
    if (tout - t <= 4.0 * std::numeric_limits<double>::epsilon() * std::abs(tout)) {
      record();  // an event landed on the output time
      ++k_out;
      if (tout >= t_end) break;
      continue;
    }
    int flag = 0;
    double t_ret = t;
    try {
      flag = stepper.evolve(tout, every_step, y, t_ret);
    } catch (const SundialsError& err) {
      res.failure = RunFailure{std::string("ARKODE failure: ") + err.what(), t_good};
      break;
    }
    if (!all_finite(y)) {
      std::ostringstream msg;
      msg << "non-finite state (NaN/Inf) at t = " << t_ret << " s";
      res.failure = RunFailure{msg.str(), t_good};
      break;
    }
    t = t_ret;
    model.decode(y.data(), e);
    model.evaluate(e);
    arkode::track_max_overlap(model, e, res.contacts);

    if (flag == ARK_ROOT_RETURN) {
      events_at_same_time = t == t_last_event ? events_at_same_time + 1 : 0;
      t_last_event = t;
      const auto failure = arkode::handle_events(model, roots, stepper.roots_found(), t, e, sink);
      model.encode(e, y);
      t_good = t;
      y_good = y;
      if (failure) {
        record();  // the state at the guard is the last good one
        res.failure = RunFailure{*failure, t};
        break;
      }
      if (events_at_same_time > 100) {
        std::ostringstream msg;
        msg << "event loop: more than 100 events at t = " << t << " s without progress";
        res.failure = RunFailure{msg.str(), t};
        record();
        break;
      }
      roots = arkode::build_roots(model);
      restart();
      if (every_step) record();
      continue;
    }
    t_good = t;
    y_good = y;
    record();
    if (!every_step) ++k_out;
    stepper.set_max_step(max_step(sys, model, e));
  }

  // Final state: the last good one (the end of the run unless it failed).
  t = t_good;
  model.decode(y_good.data(), e);
  model.evaluate(e);
  record();
  res.final_time = t_good;
  res.final_state = model.particles(e);
  res.energy_final = mechanical_energy(sys, res.final_state, model.springs(e));
  res.steps = stepper.steps();
  res.force_evals = stepper.rhs_evals();
  res.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return run;
}

FewBodyResult integrate_arkode(const FewBodySystem& sys, const FewBodyState& initial,
                               const IntegratorSettings& settings, const IntegrateOptions& options) {
  return integrate_arkode_with_events(sys, initial, settings, options).result;
}

}  // namespace impactdem
