#include "integrators/integrator_report.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include "io/gnuplot.hpp"
#include "io/number_format.hpp"
#include "io/output_dir.hpp"

namespace impactdem {
namespace {

// "<case>_<scheme>.dat": parameter, wall time, force evaluations, max error (runs with an error only).
std::string dat_file(const std::vector<StudyRun>& runs, const std::string& c, const std::string& s) {
  std::string out = "# dt_or_rtol wall_seconds force_evals max_error\n";
  for (const auto& r : runs)
    if (r.case_name == c && r.scheme == s && std::isfinite(r.max_error) && r.max_error > 0.0)
      out += format_finite(r.dt ? *r.dt : *r.rtol, "%.6e") + " " + format_finite(r.wall_seconds, "%.6e") + " " +
             std::to_string(r.force_evals) + " " + format_finite(r.max_error, "%.6e") + "\n";
  return out;
}

std::string plot_body(const StudyCase& c, const std::vector<SchemeSummary>& schemes, bool by_evals) {
  std::string b = "set title '" + gnuplot_text(c.title) + ": error against " +
                  (by_evals ? "force evaluations" : "wall time") +
                  "'\nset logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\nset xlabel '" +
                  (by_evals ? "force evaluations per run" : "wall time per run [s]") +
                  "'\nset ylabel 'largest error of the case'\nset grid\nset key outside right\nplot ";
  // one colour and point type per scheme (gnuplot's default cycle repeats after 8)
  static const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
                                  "#7f7f7f", "#bcbd22", "#17becf", "#000000", "#aec7e8", "#ffbb78", "#98df8a"};
  for (std::size_t k = 0; k < schemes.size(); ++k)
    b += (k ? ", " : "") + ("'" + c.name + "_" + schemes[k].name + ".dat' using " + (by_evals ? "3" : "2") +
                            ":4 with linespoints lc rgb '" + colours[k % 14] + "' pt " + std::to_string(k % 13 + 1) +
                            " title '" + gnuplot_text(schemes[k].name) + "'");
  return b + "\n";
}

double error_of(const StudyRun& r, const std::string& key) {
  if (key.empty()) return r.max_error;
  for (const auto& [k, e] : r.errors)
    if (k == key) return e;
  return std::nan("");
}

// The cheapest run (by wall time, or by force evaluations) whose error
// (the largest of the case, or that of `key`) is ≤ target.
std::string cheapest(const std::vector<StudyRun>& runs, const std::string& c, double target, bool by_evals,
                     const std::string& key = "") {
  const StudyRun* best = nullptr;
  for (const auto& r : runs) {
    const double err = error_of(r, key);
    if (r.case_name != c || !std::isfinite(err) || err > target) continue;
    const bool better = !best || (by_evals ? r.force_evals < best->force_evals : r.wall_seconds < best->wall_seconds);
    if (better) best = &r;
  }
  if (!best) return "none";
  return best->scheme + " (" +
         (best->dt ? "Δt " + format_finite(*best->dt, "%.3g") + " s" : "rtol " + format_finite(*best->rtol, "%.3g")) +
         ", " +
         (by_evals ? std::to_string(best->force_evals) + " evals" : format_finite(best->wall_seconds, "%.3g") + " s") +
         ")";
}

// A law other than the paper's: the limit measured on its binary contact.
void write_law_stability_table(std::ostringstream& md, const std::vector<SchemeSummary>& schemes) {
  md << "## Schemes and measured stability limits\n\n"
     << "Δt predicted = K/ω_max of the law's stiffest mode (docs/model.md \"Contact laws\", the scheme's "
        "run-time K); Δt measured = the largest Δt at which one binary impact at 0.5 m/s still ends without a "
        "guard stop and with at most 5 % more energy than it started with (up in factors of 1.25 from "
        "Δt predicted/8, then bisection to 1 %; docs/integrators.md \"Per contact law\").\n\n"
     << "| scheme | nominal order | force evals / step | Δt predicted [s] | Δt measured [s] | measured/predicted |\n"
        "|---|---|---|---|---|---|\n";
  for (const auto& s : schemes) {
    if (!s.dt_critical_predicted) continue;
    const double p = *s.dt_critical_predicted, m = s.dt_critical_measured.value_or(NAN);
    md << "| " << s.name << " | " << s.order_nominal << " | " << s.force_evals_per_step.value_or(0) << " | "
       << format_finite(p, "%.3g") << " | " << format_finite(m, "%.3g") << " | " << format_finite(m / p, "%.2f")
       << " |\n";
  }
  md << "\n";
}

void write_stability_table(std::ostringstream& md, const std::vector<SchemeSummary>& schemes) {
  if (std::any_of(schemes.begin(), schemes.end(), [](const auto& s) { return s.dt_critical_predicted.has_value(); }))
    return write_law_stability_table(md, schemes);
  md << "## Schemes and measured stability limits\n\n"
     << "K = ω Δt at the bounded-amplitude limit over 1000 periods (bisection to 1e-4): undamped x'' = −ω²x, "
        "and the hysteretic law with γ_n = 0.6 (K in units of the stiff branch ω+; docs/integrators.md §4). "
        "K = 0: the amplitude grows already at K = 0.05.\n\n"
     << "| scheme | nominal order | force evals / step | doubles / particle | K theory | K measured | "
        "K damped |\n|---|---|---|---|---|---|---|\n";
  for (const auto& s : schemes) {
    if (!s.force_evals_per_step) continue;
    md << "| " << s.name << " | " << s.order_nominal << " | " << *s.force_evals_per_step << " | "
       << s.doubles_per_particle << " | " << (s.k_theory ? format_finite(*s.k_theory, "%.4f") : "—") << " | "
       << format_finite(s.k_critical.value_or(NAN), "%.4f") << " | "
       << format_finite(s.k_critical_damped.value_or(NAN), "%.4f") << " |\n";
  }
  md << "\n";
}

void write_order_table(std::ostringstream& md, const std::vector<StudyCase>& cases,
                       const std::vector<SchemeSummary>& schemes) {
  md << "## Fitted convergence order\n\n"
     << "Least-squares slope of log(error) against log(Δt) over the rungs Δt ≤ T/20 whose error is above "
        "1e-13 and whose run did not stop; the error fitted is the case's `order_key` observable (named "
        "in the header). Each cell: order (points, Δt range as T/k).\n\n| scheme |";
  for (const auto& c : cases) md << " " << c.name << " (" << c.order_key << ") |";
  md << "\n|---|";
  for (std::size_t k = 0; k < cases.size(); ++k) md << "---|";
  md << "\n";
  for (const auto& s : schemes) {
    if (s.orders.empty()) continue;
    md << "| " << s.name << " |";
    for (const auto& o : s.orders)
      md << " " << format_finite(o.order, "%.2f") << " (" << o.points << ", T/" << format_finite(o.dt_lo, "%.0f")
         << "–T/" << format_finite(o.dt_hi, "%.0f") << ") |";
    md << "\n";
  }
  md << "\n";
}

}  // namespace

void write_integrator_report(const IntegratorStudyOptions& options, const std::vector<StudyCase>& cases,
                             const std::vector<SchemeSummary>& schemes, const std::vector<StudyRun>& runs) {
  const OutputDir dir(options.out_dir);
  dir.write_json("integrators.json", study_json(schemes, runs));
  std::ostringstream md;
  md << "# Integrator comparison\n\nGenerated by `impactdem integrators" << (options.fast ? " --fast" : "")
     << "`. Every fixed-step scheme runs each case at Δt = T/k, k ∈ {";
  for (double k : dt_fractions(options.fast))
    md << format_finite(k, "%.0f") << (k == dt_fractions(options.fast).back() ? "" : ", ");
  md << "} (T: closed-form duration of the case's stiffest contact), ARKODE (Dormand–Prince 5(4)) at rtol = atol ∈ {";
  for (double r : rtol_ladder(options.fast))
    md << format_finite(r, "%.3g") << (r == rtol_ladder(options.fast).back() ? "" : ", ");
  md << "}. Errors are against the closed forms where they exist, else against ARKODE at rtol = atol = 1e-12; "
        "scale-relative observables (velocities: the impact speed; rest overlaps and heights: the width of the "
        "rest band) are marked in docs/integrators.md. Wall times: medians of up to 3 repeats on this machine. "
        "Runs past a scheme's stability limit are made anyway (allow_unstable_dt); a run the guards stopped "
        "has no error.\n\n";
  write_stability_table(md, schemes);
  write_order_table(md, cases, schemes);

  md << "## Cheapest scheme for a target error\n\nThe cheapest run whose largest error is at or below the target "
        "(by wall time; by force evaluations in the second line of each cell).\n\n| case | 1e-2 | 1e-4 | 1e-6 |\n"
        "|---|---|---|---|\n";
  for (const auto& c : cases) {
    md << "| " << c.name << " |";
    for (double target : {1e-2, 1e-4, 1e-6})
      md << " " << cheapest(runs, c.name, target, false) << "<br>" << cheapest(runs, c.name, target, true) << " |";
    md << "\n";
  }
  md << "\nThe same on the observable the order is fitted on alone (velocities after the last contact, or the "
        "case's `order_key`): `duration` and `max_overlap` are read off the step sequence (linear interpolation "
        "of the crossings, largest ξ_n at a step), an O(Δt²) measurement by itself, which caps every fixed-step "
        "scheme in the table above (docs/integrators.md §5).\n\n| case | key | 1e-2 | 1e-4 | 1e-6 |\n"
        "|---|---|---|---|---|\n";
  for (const auto& c : cases) {
    md << "| " << c.name << " | " << c.order_key << " |";
    for (double target : {1e-2, 1e-4, 1e-6})
      md << " " << cheapest(runs, c.name, target, false, c.order_key) << "<br>"
         << cheapest(runs, c.name, target, true, c.order_key) << " |";
    md << "\n";
  }
  md << "\n";

  const bool plots = gnuplot_available();
  if (!plots) std::cerr << "impactdem: warning: gnuplot not found, the report will have no plots\n";
  for (const auto& c : cases) {
    md << "## " << c.title << " (`" << c.name << "`)\n\nT = " << format_finite(c.contact_time, "%.3g")
       << " s, duration " << format_finite(c.duration, "%.3g") << " s. Observables:";
    for (const auto& o : c.observables)
      md << " `" << o.key << "` (" << (o.closed_form ? "closed form" : "ARKODE reference")
         << (o.scale > 0.0 ? ", relative to a scale of " + format_finite(o.scale, "%.3g") : "") << ")";
    md << ".\n\n";
    for (const auto& s : schemes) dir.write(c.name + "_" + s.name + ".dat", dat_file(runs, c.name, s.name));
    if (plots) {
      if (render_png(dir.path(), c.name + "_wall", plot_body(c, schemes, false), 1000, 650))
        md << "![" << c.name << ": error against wall time](" << c.name << "_wall.png)\n\n";
      if (render_png(dir.path(), c.name + "_evals", plot_body(c, schemes, true), 1000, 650))
        md << "![" << c.name << ": error against force evaluations](" << c.name << "_evals.png)\n\n";
    }
    md << "| scheme | Δt [s] or rtol | force evals | wall [s] | largest error | stopped |\n|---|---|---|---|---|---|\n";
    for (const auto& r : runs)
      if (r.case_name == c.name)
        md << "| " << r.scheme << " | "
           << (r.dt ? "Δt " + format_finite(*r.dt, "%.3g") : "rtol " + format_finite(*r.rtol, "%.3g")) << " | "
           << r.force_evals << " | " << format_finite(r.wall_seconds, "%.3g") << " | "
           << format_finite(r.max_error, "%.3g") << " | " << (r.failure.empty() ? "" : r.failure.substr(0, 120))
           << " |\n";
    md << "\n";
  }
  dir.write("report.md", md.str());
  std::cerr << "integrators: report in " << (dir.path() / "report.md").string() << "\n";
}

}  // namespace impactdem
