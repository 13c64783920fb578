// impactdem integrators: the runs, the references, the fits
// (docs/integrators.md §3). The report is integrator_report.cpp's.
#include "integrators/integrator_study.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>

#include "fewbody/integrate.hpp"
#include "schemes/integrator_names.hpp"
#include "schemes/scheme.hpp"
#include "integrators/integrator_cases.hpp"
#include "integrators/integrator_report.hpp"
#include "integrators/law_study_cases.hpp"
#include "physics/contact_laws.hpp"
#include "integrators/stability_scan.hpp"

namespace impactdem {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double reference_rtol = 1e-12;  // the tight ARKODE reference (rtol = atol)

struct Measured {
  FewBodyResult result;
  double wall_seconds = 0.0;
};

// A scheme of the study: a method, or (no method) the study-only variant
// verlet_lagged_spring (schemes/scheme.hpp).
struct StudyScheme {
  std::string name;
  std::optional<IntegratorMethod> method;
  TangentialUpdate update = TangentialUpdate::half_step;  // verlet_synchronized: physics/tangential_update.hpp
};

FewBodyResult integrate_study(const StudyCase& c, const StudyScheme& scheme, const IntegratorSettings& s,
                              const IntegrateOptions& io) {
  if (scheme.method) return integrate(c.system, c.initial, s, io);
  return integrate_with_scheme(c.system, c.initial, schemes::make_velocity_verlet_lagged_spring(), s, io);
}

// Median wall time of up to 3 repeats while the total stays under 20 ms
// (tiny runs are noisy); the last result is kept.
Measured run_once(const StudyCase& c, const StudyScheme& scheme, const IntegratorSettings& s, bool fast) {
  IntegrateOptions io;
  io.duration = c.duration;
  io.output_interval = 0.0;
  io.record_samples = false;
  io.energy_guard = false;  // a scheme's energy error is measured, not stopped (NaN and overlap guards stay)
  std::vector<double> times;
  Measured m;
  double total = 0.0;
  do {
    m.result = integrate_study(c, scheme, s, io);
    times.push_back(m.result.wall_seconds);
    total += m.result.wall_seconds;
  } while (!fast && total < 0.02 && times.size() < 3 && !m.result.failure);
  std::sort(times.begin(), times.end());
  m.wall_seconds = times[times.size() / 2];
  return m;
}

std::vector<std::vector<double>> measure_all(const StudyCase& c, const FewBodyResult& r) {
  std::vector<std::vector<double>> v;
  for (const auto& o : c.observables) v.push_back(o.measure(r));
  return v;
}

double observable_error(const StudyObservable& o, const std::vector<double>& x, const std::vector<double>& ref) {
  if (x.size() != ref.size()) return nan;
  double e = 0.0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    const double d = std::abs(x[k] - ref[k]) / (o.scale > 0.0 ? o.scale : std::abs(ref[k]));
    if (!std::isfinite(d)) return nan;
    e = std::max(e, d);
  }
  return e;
}

StudyRun make_run(const std::string& scheme, const StudyCase& c, const Measured& m,
                  const std::vector<std::vector<double>>& ref) {
  StudyRun run;
  run.scheme = scheme;
  run.case_name = c.name;
  run.wall_seconds = m.wall_seconds;
  run.force_evals = m.result.force_evals;
  if (m.result.failure) run.failure = m.result.failure->message;
  const auto values = measure_all(c, m.result);
  run.max_error = 0.0;
  for (std::size_t k = 0; k < c.observables.size(); ++k) {
    const double e = run.failure.empty() ? observable_error(c.observables[k], values[k], ref[k]) : nan;
    run.errors.emplace_back(c.observables[k].key, e);
    run.max_error = std::isfinite(e) && std::isfinite(run.max_error) ? std::max(run.max_error, e) : nan;
  }
  return run;
}

// Least-squares slope of log(error of `key`) against log(Δt) over Δt ≤ T/20,
// leaving out stopped runs and errors at rounding level (≤ 1e-13).
SchemeSummary::Order fit_order(const std::vector<StudyRun>& runs, const StudyCase& c) {
  std::vector<double> lx, ly;
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const auto& r : runs) {
    if (!r.dt || *r.dt > c.contact_time / 20.0 * (1.0 + 1e-9)) continue;
    for (const auto& [key, e] : r.errors)
      if (key == c.order_key && std::isfinite(e) && e > 1e-13) {
        lx.push_back(std::log(*r.dt));
        ly.push_back(std::log(e));
        lo = std::min(lo, c.contact_time / *r.dt);
        hi = std::max(hi, c.contact_time / *r.dt);
      }
  }
  SchemeSummary::Order o{c.name, nan, static_cast<int>(lx.size()), hi, lo};
  if (lx.size() < 3) return o;
  // convergence order: the least-squares slope of log error against log Δt (GSL)
  double intercept = 0.0, c00 = 0.0, c01 = 0.0, c11 = 0.0, sumsq = 0.0;
  gsl_fit_linear(lx.data(), 1, ly.data(), 1, lx.size(), &intercept, &o.order, &c00, &c01, &c11, &sumsq);
  return o;
}

template <class T, class Name>
std::vector<T> select_by_name(const std::vector<T>& all, const std::vector<std::string>& wanted, Name name,
                              const std::string& what) {
  if (wanted.empty()) return all;
  std::vector<T> out;
  for (const auto& w : wanted) {
    auto it = std::find_if(all.begin(), all.end(), [&](const T& x) { return name(x) == w; });
    if (it == all.end()) {
      std::string valid;
      for (const auto& x : all) valid += (valid.empty() ? "" : ", ") + std::string(name(x));
      throw std::invalid_argument("integrators: unknown " + what + " \"" + w + "\"; valid: " + valid);
    }
    out.push_back(*it);
  }
  return out;
}

}  // namespace

std::vector<double> dt_fractions(bool fast) {
  if (fast) return {5, 20, 80, 320, 640};
  return {5, 10, 20, 40, 80, 160, 320, 640, 1280};
}

std::vector<double> rtol_ladder(bool fast) {
  if (fast) return {1e-4, 1e-7, 1e-10};
  return {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11};
}

namespace {

// The schemes' summaries before the runs: nominal order, cost, the measured
// stability limits (the paper law: K on the model oscillator; another law:
// Δt on its binary contact).
std::vector<SchemeSummary> scheme_summaries(const std::vector<StudyScheme>& methods, const StudyCase* law_binary) {
  std::vector<SchemeSummary> summaries;
  for (const StudyScheme& scheme : methods) {
    SchemeSummary s;
    s.name = scheme.name;
    const IntegratorMethod m = scheme.method.value_or(IntegratorMethod::verlet);
    if (m == IntegratorMethod::arkode) {
      s.order_nominal = 5;  // Dormand–Prince 5(4), the default explicit table
    } else {
      const auto& info = schemes::scheme_info(m);  // the lagged variant: Verlet's (the same x, v update)
      s.order_nominal = info.order_nominal;
      s.force_evals_per_step = info.force_evals_per_step;
      s.doubles_per_particle = info.doubles_per_particle;
      s.k_theory = info.k_theory;
      if (law_binary && scheme.method) {
        const LawStability l = measure_law_stability(*law_binary, m);
        s.dt_critical_predicted = l.dt_predicted;
        s.dt_critical_measured = l.dt_measured;
      } else if (!law_binary) {
        s.k_critical = measure_k_critical(m, 0.0).k_critical;
        s.k_critical_damped = measure_k_critical(m, 0.6).k_critical;
      }
    }
    summaries.push_back(s);
  }
  return summaries;
}

// The case's reference: ARKODE at reference_rtol, or, where that run stops
// (ARKODE's step limit near a contact's vanishing force), the first of 10×
// and 100× looser that finishes, said on stderr.
Measured reference_run(const StudyCase& c) {
  IntegratorSettings s;
  s.method = IntegratorMethod::arkode;
  for (double rtol = reference_rtol; rtol <= 100.0 * reference_rtol * (1.0 + 1e-9); rtol *= 10.0) {
    s.rtol = s.atol = rtol;
    Measured m = run_once(c, {"arkode", IntegratorMethod::arkode}, s, true);
    if (!m.result.failure) return m;
    std::cerr << "integrators: " << c.name << ": the ARKODE reference at rtol " << rtol
              << " stopped (" << m.result.failure->message << "); trying " << 10.0 * rtol << "\n";
  }
  throw std::runtime_error("integrators: " + c.name + ": no ARKODE reference run finished");
}

// One loop over cases × schemes, then the summaries; kept together so the
// order of the runs (and of integrators.json) is visible in one place.
void run_cases(const IntegratorStudyOptions& options, const std::vector<StudyScheme>& methods,
               const std::vector<StudyCase>& cases, std::vector<SchemeSummary>& summaries) {
  std::vector<StudyRun> runs;
  for (const StudyCase& c : cases) {
    std::cerr << "integrators: " << c.name << "\n";
    const Measured reference = reference_run(c);
    const auto ref_values = measure_all(c, reference.result);
    std::vector<std::vector<double>> ref;
    for (std::size_t k = 0; k < c.observables.size(); ++k)
      ref.push_back(c.observables[k].closed_form ? *c.observables[k].closed_form : ref_values[k]);
    for (std::size_t mi = 0; mi < methods.size(); ++mi) {
      std::vector<StudyRun> mine;
      if (methods[mi].method == IntegratorMethod::arkode) {
        for (double rtol : rtol_ladder(options.fast)) {
          IntegratorSettings s;
          s.method = IntegratorMethod::arkode;
          s.rtol = s.atol = rtol;
          mine.push_back(make_run(summaries[mi].name, c, run_once(c, methods[mi], s, options.fast), ref));
          mine.back().rtol = rtol;
        }
      } else {
        for (double k : dt_fractions(options.fast)) {
          IntegratorSettings s;
          s.method = methods[mi].method.value_or(IntegratorMethod::verlet);
          s.tangential_update = methods[mi].update;
          s.dt = c.contact_time / k;
          s.allow_unstable_dt = true;  // the ladder measures what happens past the limit too
          mine.push_back(make_run(summaries[mi].name, c, run_once(c, methods[mi], s, options.fast), ref));
          mine.back().dt = s.dt;
        }
        summaries[mi].orders.push_back(fit_order(mine, c));
      }
      runs.insert(runs.end(), mine.begin(), mine.end());
    }
  }
  write_integrator_report(options, cases, summaries, runs);
}

}  // namespace

int run_integrator_study(const IntegratorStudyOptions& options) {
  std::vector<StudyScheme> all;
  for (IntegratorMethod m : schemes::fixed_step_methods()) all.push_back({std::string(to_string(m)), m});
  all.push_back({"verlet_synchronized", IntegratorMethod::verlet, TangentialUpdate::synchronized});
  all.push_back({"verlet_lagged_spring", std::nullopt});
  all.push_back({"arkode", IntegratorMethod::arkode});
  const auto methods = select_by_name(all, options.schemes, [](const StudyScheme& s) { return s.name; }, "scheme");
  const std::vector<std::string> laws = options.laws.empty() ? std::vector<std::string>{"paper"} : options.laws;
  for (const std::string& name : laws) {
    const std::optional<ContactModel> model = parse_contact_model(name);
    if (!model)
      throw std::invalid_argument("integrators: unknown law \"" + name + "\"; valid: " + contact_model_list());
    IntegratorStudyOptions o = options;
    const bool paper = *model == ContactModel::paper;
    if (!paper) o.out_dir = options.out_dir / name;
    const std::vector<StudyCase> all_cases = paper ? integrator_cases() : law_study_cases(*model);
    const auto cases = select_by_name(all_cases, options.cases, [](const StudyCase& c) { return c.name; },
                                      "case of law " + name);
    std::cerr << "integrators: law " << name << "\n";
    const auto binary = std::find_if(all_cases.begin(), all_cases.end(), [](const StudyCase& c) { return c.name == "binary"; });
    std::vector<SchemeSummary> summaries = scheme_summaries(methods, paper ? nullptr : &*binary);
    run_cases(o, methods, cases, summaries);
  }
  return 0;
}

nlohmann::json study_json(const std::vector<SchemeSummary>& schemes, const std::vector<StudyRun>& runs) {
  auto num = [](std::optional<double> v) {
    return v && std::isfinite(*v) ? nlohmann::json(*v) : nlohmann::json(nullptr);
  };
  nlohmann::json js = nlohmann::json::array();
  for (const auto& s : schemes) {
    nlohmann::json orders = nlohmann::json::object();
    for (const auto& o : s.orders) orders[o.case_name] = num(o.order);
    js.push_back({{"name", s.name},
                  {"order_nominal", s.order_nominal},
                  {"force_evals_per_step", s.force_evals_per_step ? nlohmann::json(*s.force_evals_per_step)
                                                                  : nlohmann::json(nullptr)},
                  {"k_critical", num(s.k_critical)},
                  {"k_critical_damped", num(s.k_critical_damped)},
                  {"dt_critical_predicted", num(s.dt_critical_predicted)},
                  {"dt_critical_measured", num(s.dt_critical_measured)},
                  {"orders", orders}});
  }
  nlohmann::json jr = nlohmann::json::array();
  for (const auto& r : runs) {
    nlohmann::json errors = nlohmann::json::object();
    for (const auto& [k, e] : r.errors) errors[k] = num(e);
    jr.push_back({{"scheme", r.scheme},
                  {"case", r.case_name},
                  {"dt", num(r.dt)},
                  {"rtol", num(r.rtol)},
                  {"wall_seconds", r.wall_seconds},
                  {"force_evals", r.force_evals},
                  {"errors", errors}});
  }
  return {{"schemes", js}, {"runs", jr}};
}

}  // namespace impactdem
