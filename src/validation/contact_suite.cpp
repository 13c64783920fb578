// impactdem contact: closed form vs ARKODE vs Verlet for every case of
// contact_cases(), reported as error against wall time.
#include "validation/contact_suite.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "fewbody/integrate.hpp"
#include "io/exit_codes.hpp"
#include "io/gnuplot.hpp"
#include "io/number_format.hpp"
#include "io/output_dir.hpp"
#include "physics/closed_forms.hpp"
#include "physics/stability.hpp"
#include "validation/contact_cases.hpp"
#include "validation/verlet_band.hpp"

namespace impactdem {
namespace {

// Errors below this are rounding, not method error: shown at the floor so
// log axes stay readable.
constexpr double error_floor = 1e-16;

struct RunPoint {
  double parameter;  // rtol (ARKODE) or Δt (Verlet)
  std::int64_t steps = 0;
  double wall_seconds = 0.0;
  double error = 0.0;
  std::vector<double> values;
  std::vector<double> errors;  // per observable
  std::optional<RunFailure> failure;  // the run stopped early
  double energy_initial = 0.0, energy_final = 0.0;
};

std::vector<double> log_space(double lo, double hi, int n) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) v.push_back(lo * std::pow(hi / lo, n == 1 ? 0.0 : double(k) / (n - 1)));
  return v;
}

// Median wall time: tiny runs are repeated (up to 5 times, until 50 ms).
RunPoint run_point(const ContactCase& c, const IntegratorSettings& settings, double parameter) {
  IntegrateOptions io;
  io.duration = c.duration;
  io.output_interval = c.output_interval;
  io.record_samples = c.output_interval > 0.0;
  RunPoint p;
  p.parameter = parameter;
  std::vector<double> times;
  FewBodyResult r;
  double total = 0.0;
  do {
    r = integrate(c.system, c.initial, settings, io);
    times.push_back(r.wall_seconds);
    total += r.wall_seconds;
  } while (total < 0.05 && times.size() < 5 && !r.failure);
  std::sort(times.begin(), times.end());
  p.wall_seconds = times[times.size() / 2];
  p.steps = r.steps;
  p.energy_initial = r.energy_initial;
  p.energy_final = r.energy_final;
  p.failure = r.failure;
  for (const auto& o : c.observables) p.values.push_back(o.measure(r));
  return p;
}

// Sets p.errors (per observable) and returns the largest.
double point_error(const ContactCase& c, RunPoint& p, const std::vector<double>& ref) {
  double err = 0.0;
  p.errors.clear();
  for (std::size_t k = 0; k < c.observables.size(); ++k) {
    const double denom = std::max(std::abs(ref[k]), c.observables[k].scale);
    const double e = std::abs(p.values[k] - ref[k]) / denom;
    p.errors.push_back(std::isfinite(e) ? std::max(e, error_floor) : std::numeric_limits<double>::infinity());
    err = std::max(err, p.errors.back());
  }
  return std::max(err, error_floor);
}

// Least-squares slope of log(error) against log(Δt) (GSL), over the points
// with Δt ≤ Δt_crit/4 whose error is above rounding.
struct OrderFit {
  double order = std::nan(""), stderr_ = std::nan("");
  int n = 0;
};
// `observable` < 0: the run's largest error; else that observable's.
OrderFit fit_order(const std::vector<RunPoint>& pts, double dt_crit, int observable = -1) {
  std::vector<double> lx, ly;
  for (const auto& p : pts) {
    const double err = observable < 0 ? p.error : p.errors[observable];
    if (!p.failure && p.parameter <= 0.25 * dt_crit && err > 1e3 * error_floor && std::isfinite(err)) {
      lx.push_back(std::log(p.parameter));
      ly.push_back(std::log(err));
    }
  }
  OrderFit f;
  f.n = static_cast<int>(lx.size());
  if (f.n < 3) return f;
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(lx.data(), 1, ly.data(), 1, lx.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  f.order = c1;
  f.stderr_ = std::sqrt(cov11);
  return f;
}

std::string dat_file(const std::vector<RunPoint>& pts) {
  std::string s = "# parameter wall_seconds error steps\n";
  for (const auto& p : pts)
    if (!p.failure && std::isfinite(p.error))
      s += format_number(p.parameter, "%.6e") + " " + format_number(p.wall_seconds, "%.6e") + " " +
           format_number(p.error, "%.6e") + " " + std::to_string(p.steps) + "\n";
  return s;
}

// Where the Verlet and ARKODE sweeps of every case run: rtols, Δt count and the paper's Δt.
struct SuitePlan {
  int n_points = 10;
  std::vector<double> rtols;
  double paper_dt = 5e-6;
};

// One case run through both sweeps, judged against its references.
struct CaseRuns {
  double m_eff = 0.0;                 // lightest effective mass over the contacts at once [kg]
  StabilityLimit lim;
  std::vector<RunPoint> ark, ver;     // ARKODE over rtol, Verlet over Δt
  std::vector<RunPoint> sync;         // Verlet with the synchronized update (both_tangential_updates)
  std::vector<double> ref;            // per observable: closed form, else the tightest ARKODE run
  OrderFit order;                     // Verlet order, largest error
  std::vector<OrderFit> orders;       // Verlet order per observable
  int ver5_index = -1;                // Verlet at the paper's Δt, in ver (−1: none)
  const RunPoint* ver5() const { return ver5_index < 0 ? nullptr : &ver[ver5_index]; }
};

CaseRuns run_case(const ContactCase& c, const SuitePlan& plan) {
  CaseRuns r;
  r.m_eff = c.ladder_mass();
  r.lim = c.system.law.model == ContactModel::paper
              ? stability_limit(c.system.contact, r.m_eff)
              : law_stability_limit(c.system.contact, c.system.law, c.system.stiffest_contact());
  std::vector<double> dts = log_space(5e-8, 0.9 * r.lim.dt_critical, plan.n_points);
  if (plan.paper_dt < r.lim.dt_critical) dts.push_back(plan.paper_dt);
  std::sort(dts.begin(), dts.end());
  for (double rtol : plan.rtols) {
    IntegratorSettings s;
    s.method = IntegratorMethod::arkode;
    s.rtol = rtol;
    s.atol = rtol;  // scaled per component by the integrator (see fewbody/arkode_*)
    r.ark.push_back(run_point(c, s, rtol));
  }
  for (double dt : dts) {
    IntegratorSettings s;
    s.method = IntegratorMethod::verlet;
    s.dt = dt;
    r.ver.push_back(run_point(c, s, dt));
    if (!c.both_tangential_updates) continue;
    s.tangential_update = TangentialUpdate::synchronized;
    r.sync.push_back(run_point(c, s, dt));
  }
  // the tightest ARKODE run that finished (one that stopped is no reference)
  const RunPoint* tightest = &r.ark.back();
  for (auto it = r.ark.rbegin(); it != r.ark.rend(); ++it)
    if (!it->failure) {
      tightest = &*it;
      break;
    }
  for (std::size_t k = 0; k < c.observables.size(); ++k)
    r.ref.push_back(c.observables[k].closed_form ? *c.observables[k].closed_form : tightest->values[k]);
  for (auto& p : r.ark) p.error = point_error(c, p, r.ref);
  for (auto& p : r.ver) p.error = point_error(c, p, r.ref);
  for (auto& p : r.sync) p.error = point_error(c, p, r.ref);
  r.order = fit_order(r.ver, r.lim.dt_critical);
  for (std::size_t k = 0; k < c.observables.size(); ++k)
    r.orders.push_back(fit_order(r.ver, r.lim.dt_critical, static_cast<int>(k)));
  for (std::size_t k = 0; k < r.ver.size(); ++k)
    if (r.ver[k].parameter == plan.paper_dt) r.ver5_index = static_cast<int>(k);
  return r;
}

// Acceptance checks (validation/README.md): ARKODE at rtol 1e-10 within the
// case's arkode_tolerance; Verlet at 5 µs within its derived restitution
// band; energy never increases in a dissipative contact. Each check is
// {check, ok, detail}; `all_ok` turns false on a failed one.
nlohmann::json case_checks(const ContactCase& c, const CaseRuns& r, const SuitePlan& plan, bool& all_ok) {
  nlohmann::json checks = nlohmann::json::array();
  auto check = [&](const std::string& what, bool ok, const std::string& detail) {
    checks.push_back({{"check", what}, {"ok", ok}, {"detail", detail}});
    all_ok = all_ok && ok;
  };
  const RunPoint* ark10 = nullptr;
  for (const auto& p : r.ark)
    if (std::abs(std::log10(p.parameter) + 10.0) < 0.05) ark10 = &p;
  if (ark10) {
    const double tol = c.arkode_tolerance;
    check("ARKODE rtol 1e-10 error ≤ " + format_number(tol, "%.3g"), ark10->error <= tol,
          "error " + format_number(ark10->error, "%.3g"));
  }
  const RunPoint* ver5 = r.ver5();
  if (ver5 && plan.paper_dt < r.lim.dt_critical) {
    for (std::size_t k = 0; k < c.observables.size(); ++k) {
      // the band is derived for an unloaded contact of the paper law
      if (c.observables[k].name != "restitution" || c.system.law.model != ContactModel::paper) continue;
      const VerletBand band = verlet_restitution_band(c.system.contact, r.m_eff, plan.paper_dt);
      const double e = ver5->values[k];
      check(
          "Verlet 5 µs restitution in [" + format_number(band.lo, "%.4f") + ", " + format_number(band.hi, "%.4f") + "]",
          e >= band.lo && e <= band.hi, "e = " + format_number(e, "%.5f"));
    }
    const bool damped = c.system.law.model == ContactModel::paper
                            ? c.system.contact.gamma_n > 0.0
                            : law_is_dissipative(c.system.contact, c.system.law);
    if (damped)
      check("Verlet 5 µs: energy does not increase", ver5->energy_final <= ver5->energy_initial,
            "E0 = " + format_number(ver5->energy_initial, "%.6e") +
                " J, E1 = " + format_number(ver5->energy_final, "%.6e") + " J");
  }
  return checks;
}

std::string error_cell(const RunPoint& p) {
  return !p.failure ? format_number(p.error, "%.3g") : "stopped: " + p.failure->message;
}

// The case's section of report.md: observables, orders, every run, the checks.
void write_case_section(std::ostringstream& md, const ContactCase& c, const CaseRuns& r, const SuitePlan& plan,
                        const nlohmann::json& checks) {
  md << "## " << c.title << " (`" << c.name << "`)\n\n" << c.description << "\n\n";
  md << "| observable | unit | reference | ARKODE rtol " << format_number(plan.rtols.back(), "%.3g")
     << " | Verlet 5 µs |\n|---|---|---|---|---|\n";
  for (std::size_t k = 0; k < c.observables.size(); ++k) {
    md << "| " << c.observables[k].name << " | " << c.observables[k].unit << " | " << format_number(r.ref[k], "%.10g")
       << (c.observables[k].closed_form ? " (closed form)" : " (tightest ARKODE)") << " | "
       << format_number(r.ark.back().values[k], "%.10g") << " | "
       << (r.ver5() ? format_number(r.ver5()->values[k], "%.6g") : "—") << " |\n";
  }
  md << "\nStability limit Δt_crit = " << format_number(r.lim.dt_critical, "%.3g") << " s (" << r.lim.mode
     << "). Fitted Verlet order (log error vs log Δt, Δt ≤ Δt_crit/4, " << r.order.n << " points): ";
  if (std::isfinite(r.order.order))
    md << format_number(r.order.order, "%.2f") << " ± " << format_number(r.order.stderr_, "%.2f")
       << "; per observable: ";
  else md << "not fitted (errors at rounding level); per observable: ";
  for (std::size_t k = 0; k < c.observables.size(); ++k)
    md << (k ? ", " : "") << c.observables[k].name << " "
       << (std::isfinite(r.orders[k].order)
               ? format_number(r.orders[k].order, "%.2f") + " ± " + format_number(r.orders[k].stderr_, "%.2f")
               : std::string("(at rounding)"));
  md << ".\n\n";
  md << "| method | parameter | steps | wall time [s] | error |\n|---|---|---|---|---|\n";
  for (const auto& p : r.ark)
    md << "| ARKODE | rtol " << format_number(p.parameter, "%.3g") << " | " << p.steps << " | "
       << format_number(p.wall_seconds, "%.3g") << " | " << error_cell(p) << " |\n";
  for (const auto& p : r.ver)
    md << "| Verlet | Δt " << format_number(p.parameter, "%.3g") << " s | " << p.steps << " | "
       << format_number(p.wall_seconds, "%.3g") << " | " << error_cell(p) << " |\n";
  for (const auto& p : r.sync)
    md << "| Verlet, synchronized | Δt " << format_number(p.parameter, "%.3g") << " s | " << p.steps << " | "
       << format_number(p.wall_seconds, "%.3g") << " | " << error_cell(p) << " |\n";
  md << "\n";
  for (const auto& ch : checks) {
    md << "- " << (ch["ok"].get<bool>() ? "✅" : "❌") << " " << ch["check"].get<std::string>() << " — "
       << ch["detail"].get<std::string>() << "\n";
  }
}

// The case's error-against-wall-time plot (its .dat files are written anyway).
void write_case_plot(const OutputDir& dir, std::ostringstream& md, const ContactCase& c, const CaseRuns& r,
                     const SuitePlan& plan, bool plots) {
  dir.write(c.name + "_arkode.dat", dat_file(r.ark));
  dir.write(c.name + "_verlet.dat", dat_file(r.ver));
  if (!r.sync.empty()) dir.write(c.name + "_verlet_synchronized.dat", dat_file(r.sync));
  if (plots) {
    const std::string body =
        "set title '" + c.title + ": error against wall time'\nset logscale xy\nset format x '10^{%L}'\n"
        "set format y '10^{%L}'\nset xlabel 'wall time per run [s]'\nset ylabel 'max relative error'\n"
        "set grid\nset key below\n"
        "plot '" + c.name + "_arkode.dat' using 2:3 with linespoints pt 7 title 'ARKODE (rtol " +
        format_number(plan.rtols.front(), "%.3g") + " … " + format_number(plan.rtols.back(), "%.3g") + ")', '" +
        c.name + "_verlet.dat' using 2:3 with linespoints pt 5 title 'Verlet (Δt 0.05 µs … 0.9 Δt_{crit})'" +
        (r.sync.empty() ? std::string()
                        : ", '" + c.name + "_verlet_synchronized.dat' using 2:3 with linespoints pt 9 title "
                          "'Verlet, synchronized update'");
    if (render_png(dir.path(), c.name, body)) md << "\n![" << c.title << "](" << c.name << ".png)\n";
  }
  md << "\n";
}

// The case's entry of contact_suite.json.
nlohmann::json case_json(const ContactCase& c, const CaseRuns& r, const nlohmann::json& checks) {
  nlohmann::json jc;
  jc["name"] = c.name;
  jc["dt_critical"] = r.lim.dt_critical;
  for (const auto& o : c.observables) jc["observable_units"].push_back(o.unit);
  jc["verlet_order"] = std::isfinite(r.order.order) ? nlohmann::json(r.order.order) : nlohmann::json(nullptr);
  nlohmann::json per = nlohmann::json::object();
  for (std::size_t k = 0; k < c.observables.size(); ++k)
    per[c.observables[k].name] = std::isfinite(r.orders[k].order) ? nlohmann::json(r.orders[k].order) : nlohmann::json(nullptr);
  jc["verlet_order_per_observable"] = per;
  jc["checks"] = checks;
  auto points = [&](const std::vector<RunPoint>& pts, const char* key) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& p : pts)
      a.push_back({{key, p.parameter}, {"steps", p.steps}, {"wall_seconds", p.wall_seconds},
                   {"error", std::isfinite(p.error) ? nlohmann::json(p.error) : nlohmann::json(nullptr)},
                   {"values", p.values}, {"stopped", p.failure ? p.failure->message : std::string()}});
    return a;
  };
  jc["arkode"] = points(r.ark, "rtol");
  jc["verlet"] = points(r.ver, "dt");
  if (!r.sync.empty()) jc["verlet_synchronized"] = points(r.sync, "dt");
  jc["reference"] = r.ref;
  return jc;
}

}  // namespace


namespace {

// The suite of one law's cases into `out_dir`; returns whether every check holds.
bool run_law_suite(const std::filesystem::path& out_dir, ContactModel law, const ContactSuiteOptions& options) {
  const OutputDir dir(out_dir);
  SuitePlan plan;
  plan.n_points = options.fast ? 4 : 10;
  plan.rtols = options.fast ? std::vector<double>{1e-4, 1e-7, 1e-10, 1e-12} : log_space(1e-3, 1e-12, plan.n_points);
  bool all_ok = true;
  nlohmann::json suite = nlohmann::json::array();
  std::ostringstream md;
  md << "# Contact validation report" << (law == ContactModel::paper ? "" : std::string(": ") + to_string(law))
     << "\n\n"
     << "Generated by `impactdem contact" << (options.fast ? " --fast" : "") << "`. Every case is run with the "
     << "ARKODE reference path over rtol " << format_number(plan.rtols.front(), "%.3g") << " … "
     << format_number(plan.rtols.back(), "%.3g")
     << " and with velocity Verlet over Δt from 0.05 µs to 0.9 of the stability limit (plus the paper's 5 µs). "
     << "The error of a run is the largest relative error of the case's observables against their closed "
     << "form (or, where none exists, against the tightest ARKODE run); errors below " << error_floor
     << " are shown at that floor. Wall times are medians of repeated runs on this machine.\n\n";
  const bool plots = gnuplot_available();
  if (!plots) std::cerr << "impactdem: warning: gnuplot not found, the report will have no plots\n";
  std::string convergence_plot;

  for (const ContactCase& c : law_contact_cases(law)) {
    std::cerr << "contact: " << c.name << "\n";
    const CaseRuns r = run_case(c, plan);
    const nlohmann::json checks = case_checks(c, r, plan, all_ok);
    write_case_section(md, c, r, plan, checks);
    write_case_plot(dir, md, c, r, plan, plots);
    convergence_plot += (convergence_plot.empty() ? "plot " : ", ") +
                        ("'" + c.name + "_verlet.dat' using 1:3 with linespoints title '" + gnuplot_text(c.name) + "'");
    suite.push_back(case_json(c, r, checks));
  }
  if (plots) {
    const std::string body =
        "set title 'Velocity Verlet: error against Δt'\nset logscale xy\nset format x '10^{%L}'\n"
        "set format y '10^{%L}'\nset xlabel 'Δt [s]'\nset ylabel 'max relative error'\nset grid\n"
        "set key outside right\nf(x) = 1e8*x**2\n" + convergence_plot + ", f(x) dt 2 lc 'black' title 'slope 2'";
    if (render_png(dir.path(), "verlet_convergence", body, 1000, 650))
      md << "## Verlet convergence, all cases\n\n![Verlet convergence](verlet_convergence.png)\n";
  }
  md << "\n**Overall: " << (all_ok ? "all checks pass" : "SOME CHECKS FAIL") << ".**\n";
  dir.write("report.md", md.str());
  dir.write_json("contact_suite.json", {{"all_ok", all_ok}, {"cases", suite}});
  std::cerr << "contact: report in " << (dir.path() / "report.md").string() << " — "
            << (all_ok ? "all checks pass" : "SOME CHECKS FAIL") << "\n";
  return all_ok;
}

}  // namespace

int run_contact_suite(const ContactSuiteOptions& options) {
  bool all_ok = true;
  for (const ContactModel law : options.laws) {
    const std::filesystem::path dir =
        law == ContactModel::paper ? options.out_dir : options.out_dir / to_string(law);
    all_ok = run_law_suite(dir, law, options) && all_ok;
  }
  return all_ok ? kExitOk : kExitError;
}

}  // namespace impactdem
