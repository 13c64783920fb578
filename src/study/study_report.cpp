// report.md + plots of the impact study. Figures are numbered like the
// paper's (He, Zhang & Zhou 2013) so the two can be read side by side.
#include "study/study_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "io/csv_schema.hpp"
#include "io/gnuplot.hpp"
#include "io/number_format.hpp"
#include "io/output_dir.hpp"
#include "study/law_study.hpp"
#include "study/update_study.hpp"
#include "study/report_sections.hpp"

namespace impactdem {
namespace fs = std::filesystem;
namespace {

std::string series_dat(const ImpactRecord& r) {
  std::string s = "# t[s] depth[m] vz[m/s]\n";
  for (std::size_t i = 0; i < r.t.size(); ++i)
    s += format_finite(r.t[i], "%.6e") + " " + format_finite(r.depth[i], "%.6e") + " " +
         (i < r.vz.size() ? format_finite(r.vz[i], "%.6e") : "0") + "\n";
  return s;
}

std::string label(const ImpactRecord& r) {
  return format_finite(r.projectile_mass * 1e3, "%.2f") + " g, " + format_finite(r.speed, "%.2f") +
         " m/s, ρ = " + format_finite(r.grain_density / 1000.0, "%.3g") + " g/cm³";
}

// "3, 3, 3": realisations per fit point.
std::string n_list(const std::vector<int>& n) {
  std::string s;
  for (int k : n) s += (s.empty() ? "" : ", ") + std::to_string(k);
  return s;
}

// A standard error in cm for a gnuplot error bar (0 where unknown: N = 1).
std::string se_cm(double se_m) { return format_finite(std::isfinite(se_m) ? se_m * 100 : 0.0, "%.6g"); }

// The reference impact of Figs. 3/4: heaviest, fastest, at the density
// closest to the paper's 0.2 g/cm³.
const ImpactRecord* reference_run(const std::vector<ImpactRecord>& runs) {
  const ImpactRecord* best = nullptr;
  for (const auto& r : runs) {
    if (!best) { best = &r; continue; }
    auto score = [](const ImpactRecord& x) {
      return std::make_tuple(-std::abs(x.grain_density - 200.0), x.projectile_mass, x.speed);
    };
    if (score(r) > score(*best)) best = &r;
  }
  return best;
}

// |v| never grows by more than this fraction of u₀ between samples.
bool speed_decays_monotonically(const ImpactRecord& r, double tolerance) {
  for (std::size_t i = 1; i < r.vz.size(); ++i)
    if (std::abs(r.vz[i]) > std::abs(r.vz[i - 1]) + tolerance * std::max(r.speed, 0.1)) return false;
  return true;
}

// report.md being written: its text, its directory, and whether plots can
// be rendered (gnuplot on PATH).
struct ReportWriter {
  const OutputDir& dir;
  std::ostringstream md;
  bool plots = false;

  // A PNG from a gnuplot script, linked into report.md when it renders.
  void image(const std::string& name, const std::string& caption, const std::string& body, int w = 900,
             int h = 560) {
    if (plots && render_png(dir.path(), name, body, w, h)) md << "![" << caption << "](" << name << ".png)\n\n";
  }
  // The same page for the ensemble sections of report_sections.hpp.
  ReportPage page() { return ReportPage{dir, md, plots}; }
};

void write_intro(ReportWriter& out, const ReportInputs& in) {
  std::ostringstream& md = out.md;
  md << "# Impact study report\n\n";
  if (!in.scale.empty()) md << "Scale: **" << in.scale << "**. ";
  md << in.runs.size() << " impact runs. Units in the tables: depth in cm, mass in g, ρ in g/cm³ (the paper's); "
     << "all files are SI. Depth z(t) is the free-surface height minus the lowest point of the projectile; "
     << "the final depth D is z when the projectile has come to rest (or at the end of the impact phase, "
     << "flagged). Fits are GSL least squares (fits.json).\n\n";
}

// Figs. 3/4: depth and velocity of the reference impact.
void write_reference_figures(ReportWriter& out, const ImpactRecord* ref) {
  const OutputDir& dir = out.dir;
  std::ostringstream& md = out.md;
  dir.write("fig3_reference.dat", series_dat(*ref));
  md << "## Figs. 3 and 4 — depth and velocity of the reference impact (" << label(*ref) << ")\n\n"
     << "Final depth " << format_finite(ref->final_depth * 100, "%.2f") << " cm, maximum "
     << format_finite(ref->max_depth * 100, "%.2f") << " cm (bed seed " << ref->bed_seed << "), "
     << (ref->at_rest
             ? "at rest after " + format_finite(ref->time_to_rest, "%.3f") + " s (rule: " + ref->rest_rule + ")"
             : "not at rest by the end")
     << ". The speed "
     << (speed_decays_monotonically(*ref, 0.05) ? "decays monotonically" : "does not decay monotonically")
     << " (within 5% of u₀ between samples), as in the paper.\n\n";
  out.image("fig3_4_reference", "z(t) and v(t)",
        "set multiplot layout 1,2 title '" + gnuplot_text(label(*ref)) + "'\nset grid\nset xlabel 't [s]'\n"
        "set ylabel 'depth z [cm]'\nplot 'fig3_reference.dat' using 1:($2*100) with lines lw 2 notitle\n"
        "set ylabel 'v_z [m/s] (negative: downward)'\nplot 'fig3_reference.dat' using 1:3 with lines lw 2 notitle\n"
        "unset multiplot",
        1100, 450);
}

// Figs. 5/7: the reference mass at every speed, D with error bars (report_sections.hpp).
void write_speed_figures(ReportWriter& out, const StudyFits& fits, const ImpactRecord* ref) {
  ReportPage page = out.page();
  write_fig5_speeds(page, fits, *ref);
}

// Fig. 9: D against mass, one weighted and one unweighted line fit per speed and density.
void write_mass_figure(ReportWriter& out, const StudyFits& fits) {
  const OutputDir& dir = out.dir;
  std::ostringstream& md = out.md;
  md << "## Fig. 9 — final depth against projectile mass\n\n"
     << "Points: the ensemble mean of D at each mass (error bars: its standard error). Weighted: least squares "
     << "with weights 1/se² (GSL gsl_fit_wlinear), errors from the se; unweighted: the same means, errors from "
     << "the scatter. N: realisations per point.\n\n"
     << "| ρ [g/cm³] | u₀ [m/s] | weighted slope [cm/g] | intercept [cm] | χ²_red | unweighted slope [cm/g] | "
        "intercept [cm] | R² | N per point |\n|---|---|---|---|---|---|---|---|---|\n";
  std::string plot;
  int k = 0;
  for (const auto& m : fits.depth_vs_mass) {
    // slope [m/kg] → cm/g: ×100/1000
    md << "| " << format_finite(m.grain_density / 1000, "%.3g") << " | " << format_finite(m.speed, "%.2f") << " | "
       << (m.weighted ? plus_minus(m.weighted->slope * 0.1, m.weighted->slope_stderr * 0.1, "%.3g") + " | " +
                            plus_minus(m.weighted->intercept * 100, m.weighted->intercept_stderr * 100, "%.3g") +
                            " | " + format_finite(m.weighted->chi2_reduced, "%.2f")
                      : std::string("— | — | —"))
       << " | " << plus_minus(m.fit.slope * 0.1, m.fit.slope_stderr * 0.1, "%.3g") << " | "
       << plus_minus(m.fit.intercept * 100, m.fit.intercept_stderr * 100, "%.3g") << " | "
       << format_finite(m.fit.r2, "%.4f") << " | " << n_list(m.points.n) << " |\n";
    const std::string f =
        "fig9_u" + format_finite(m.speed, "%.2f") + "_rho" + format_finite(m.grain_density, "%.0f") + ".dat";
    std::string d = "# mass[g] depth[cm] se[cm]\n";
    for (std::size_t i = 0; i < m.mass.size(); ++i)
      d += format_finite(m.mass[i] * 1e3, "%.6g") + " " + format_finite(m.depth[i] * 100, "%.6g") + " " +
           se_cm(m.points.se[i]) + "\n";
    dir.write(f, d);
    const std::string lc = "lc " + std::to_string(k + 1);
    const double a = m.weighted ? m.weighted->intercept : m.fit.intercept;
    const double b = m.weighted ? m.weighted->slope : m.fit.slope;
    plot += (k ? ", " : "plot ") +
            ("'" + f + "' using 1:2:3 with yerrorbars pt 7 ps 1.3 " + lc +
             " title 'u_0 = " + format_finite(m.speed, "%.2f") + " m/s', " + format_finite(a * 100, "%.10g") + " + " +
             format_finite(b * 100 / 1000, "%.10g") + "*x with lines " + lc + " notitle");
    ++k;
  }
  md << "\n";
  out.image("fig9_depth_vs_mass", "D vs mass",
            "set grid\nset xlabel 'projectile mass [g]'\nset ylabel 'final depth D [cm]'\nset key top left\n" + plot);
}

// Fig. 10: D against grain density, D = A + B/ρ, weighted and unweighted.
void write_density_figure(ReportWriter& out, const StudyFits& fits) {
  const OutputDir& dir = out.dir;
  std::ostringstream& md = out.md;
  md << "## Fig. 10 — final depth against grain density, D = A + B/ρ\n\n"
     << "Points: ensemble means ± se; weighted and unweighted fits as for Fig. 9.\n\n"
     << "| mass [g] | u₀ [m/s] | weighted A [cm] | B [cm·g/cm³] | χ²_red | unweighted A [cm] | B [cm·g/cm³] | R² | "
        "N per point |\n|---|---|---|---|---|---|---|---|---|\n";
  std::string plot;
  int k = 0;
  for (const auto& d : fits.depth_vs_inverse_density) {
    // B [m·kg/m³] → cm·g/cm³: ×100 (m→cm) ×1e-3 (kg/m³ → g/cm³)
    md << "| " << format_finite(d.mass * 1e3, "%.2f") << " | " << format_finite(d.speed, "%.2f") << " | "
       << (d.weighted ? plus_minus(d.weighted->intercept * 100, d.weighted->intercept_stderr * 100, "%.3g") + " | " +
                            plus_minus(d.weighted->slope * 0.1, d.weighted->slope_stderr * 0.1, "%.3g") + " | " +
                            format_finite(d.weighted->chi2_reduced, "%.2f")
                      : std::string("— | — | —"))
       << " | " << plus_minus(d.fit.A * 100, d.fit.A_stderr * 100, "%.3g") << " | "
       << plus_minus(d.fit.B * 0.1, d.fit.B_stderr * 0.1, "%.3g") << " | " << format_finite(d.fit.r2, "%.4f") << " | "
       << n_list(d.points.n) << " |\n";
    const std::string f =
        "fig10_m" + format_finite(d.mass * 1e3, "%.2f") + "_u" + format_finite(d.speed, "%.2f") + ".dat";
    std::string data = "# rho[g/cm3] depth[cm] se[cm]\n";
    for (std::size_t i = 0; i < d.density.size(); ++i)
      data += format_finite(d.density[i] / 1000, "%.6g") + " " + format_finite(d.depth[i] * 100, "%.6g") + " " +
              se_cm(d.points.se[i]) + "\n";
    dir.write(f, data);
    const std::string lc = "lc " + std::to_string(k + 1);
    const double a = d.weighted ? d.weighted->intercept : d.fit.A;
    const double b = d.weighted ? d.weighted->slope : d.fit.B;
    plot += (k ? ", " : "plot ") + ("'" + f + "' using 1:2:3 with yerrorbars pt 7 ps 1.3 " + lc + " title '" +
                                    format_finite(d.mass * 1e3, "%.2f") + " g, " + format_finite(d.speed, "%.2f") +
                                    " m/s', " + format_finite(a * 100, "%.10g") + " + " +
                                    format_finite(b * 0.1, "%.10g") + "/x with lines " + lc + " notitle");
    ++k;
  }
  md << "\n";
  out.image("fig10_depth_vs_density", "D vs rho",
            "set grid\nset xlabel 'grain density ρ [g/cm³]'\nset ylabel 'final depth D [cm]'\nset key top right\n"
            "set xrange [0.1:*]\nset samples 200\n" + plot);
}

// Fig. 2: the splash side view.
void write_splash_figure(ReportWriter& out, const ReportInputs& in) {
  const OutputDir& dir = out.dir;
  std::ostringstream& md = out.md;
  const std::filesystem::path splash = in.splash_run / "splash.csv";
  std::string header;  // the first line, for the copy's metadata
  write_file_atomic(dir.file("splash.csv"), [&](std::ostream& o) {
    std::ifstream from(splash, std::ios::binary);
    if (!from || !std::getline(from, header)) throw std::runtime_error("cannot read " + splash.string());
    o << header << '\n' << from.rdbuf();
  });
  dir.write_json(csv_metadata_name("splash.csv"), csv_metadata("splash.csv", header));
  md << "## Fig. 2 — splash (side view, the y < y_projectile half cut away, coloured by speed)\n\n"
     << "Snapshot from " << in.splash_run.filename().string() << " (splash.csv: x, y, z, radius, speed, kind).\n\n";
  out.image("fig2_splash", "splash",
        "set datafile separator ','\nset size ratio -1\nset xlabel 'x [cm]'\nset ylabel 'z [cm]'\n"
        "set cblabel 'speed [m/s]'\nset palette rgbformulae 33,13,10\nset style fill solid noborder\n"
        "plot 'splash.csv' every ::1 using ($1*100):($3*100):($4*100):5 with circles lc palette notitle",
        800, 900);
}

// Beyond the paper: the Katsuragi–Durian fits and their scaling plots.
void write_katsuragi_durian(ReportWriter& out, const StudyFits& fits) {
  const OutputDir& dir = out.dir;
  std::ostringstream& md = out.md;
  md << "## Beyond the paper — Katsuragi–Durian force law m z̈ = m g − k z − m ż²/d₁\n\n"
     << "Fitted to each run's z(t) up to rest (GSL nonlinear least squares, trust region).\n\n"
     << "| run | mass [g] | u₀ [m/s] | ρ [g/cm³] | k [N/m] | ± | d₁ [cm] | ± | RMS [mm] |\n|---|---|---|---|---|---|---|---|---|\n";
  std::string data = "# mass[g] speed rho[g/cm3] k[N/m] d1[cm]\n";
  for (const auto& k : fits.katsuragi_durian) {
    md << "| " << k.run->id << " | " << format_finite(k.run->projectile_mass * 1e3, "%.2f") << " | "
       << format_finite(k.run->speed, "%.2f") << " | " << format_finite(k.run->grain_density / 1000, "%.3g") << " | "
       << format_finite(k.fit.k, "%.4g") << " | " << format_finite(k.fit.k_stderr, "%.4g") << " | "
       << format_finite(k.fit.d1 * 100, "%.4g") << " | " << format_finite(k.fit.d1_stderr * 100, "%.4g") << " | "
       << format_finite(k.fit.rms * 1000, "%.2f") << (k.fit.converged ? "" : " (" + k.fit.message + ")") << " |\n";
    if (k.fit.converged)
      data += format_finite(k.run->projectile_mass * 1e3, "%.6g") + " " + format_finite(k.run->speed, "%.4g") + " " +
              format_finite(k.run->grain_density / 1000, "%.4g") + " " + format_finite(k.fit.k, "%.6g") + " " +
              format_finite(k.fit.d1 * 100, "%.6g") + "\n";
  }
  dir.write("kd_fits.dat", data);
  md << "\n";
  out.image("kd_scaling", "k and d1 against mass and density",
        "set multiplot layout 2,2\nset grid\nset xlabel 'mass [g]'\nset ylabel 'k [N/m]'\n"
        "plot 'kd_fits.dat' using 1:4 with points pt 7 notitle\nset ylabel 'd_1 [cm]'\n"
        "plot 'kd_fits.dat' using 1:5 with points pt 7 notitle\nset xlabel 'ρ [g/cm³]'\nset ylabel 'k [N/m]'\n"
        "plot 'kd_fits.dat' using 3:4 with points pt 7 notitle\nset ylabel 'd_1 [cm]'\n"
        "plot 'kd_fits.dat' using 3:5 with points pt 7 notitle\nunset multiplot",
        1000, 750);
  ReportPage page = out.page();
  write_kd_ensemble(page, fits);
}

// The Δt study with uncertainties, then the spread of every case (report_sections.hpp).
void write_time_step_and_spread(ReportWriter& out, const ReportInputs& in, const StudyFits& fits) {
  ReportPage page = out.page();
  write_dt_study(page, in.dt_study);
  write_ensemble_table(page, fits);
}

// The comparison with the paper's statements.
void write_against_paper(ReportWriter& out, const ReportInputs& in, const StudyFits& fits, const ImpactRecord* ref) {
  std::ostringstream& md = out.md;
  md << "## Against the paper\n\n| paper reports | here |\n|---|---|\n";
  if (ref)
    md << "| D ≈ 20 cm at 11.3 g, 1.73 m/s, ρ = 0.2 g/cm³ (full bed) | "
       << format_finite(ref->final_depth * 100, "%.2f") << " cm at " << label(*ref)
       << (in.scale == "quick" ? " — quick scale: smaller bed and box, not comparable in absolute terms" : "")
       << " |\n";
  double min_r2 = 1.0;
  for (const auto& m : fits.depth_vs_mass) min_r2 = std::min(min_r2, m.fit.r2);
  if (!fits.depth_vs_mass.empty())
    md << "| D linear in mass at every u₀ | lowest R² over speeds " << format_finite(min_r2, "%.4f")
       << " (unweighted, on the means) |\n";
  for (const auto& m : fits.depth_vs_mass)
    if (m.weighted)
      md << "| D grows with mass (u₀ = " << format_finite(m.speed, "%.2f") << " m/s) | weighted slope "
         << plus_minus(m.weighted->slope * 0.1, m.weighted->slope_stderr * 0.1, "%.3g") << " cm/g, χ²_red "
         << format_finite(m.weighted->chi2_reduced, "%.2f") << " |\n";
  for (const auto& d : fits.depth_vs_inverse_density)
    md << "| D = A + B/ρ with B > 0 (" << format_finite(d.mass * 1e3, "%.2f") << " g, "
       << format_finite(d.speed, "%.2f") << " m/s) | B = "
       << (d.weighted
               ? plus_minus(d.weighted->slope * 0.1, d.weighted->slope_stderr * 0.1, "%.3g") + " cm·g/cm³ weighted, "
               : std::string())
       << format_finite(d.fit.B * 0.1, "%.4g") << " ± " << format_finite(d.fit.B_stderr * 0.1, "%.4g")
       << " cm·g/cm³ unweighted, R² " << format_finite(d.fit.r2, "%.4f") << " |\n";
}

// The table of every run, with its bed seed and the rest rule that ended it.
void write_runs_table(ReportWriter& out, const ReportInputs& in) {
  std::ostringstream& md = out.md;
  md << "\n## Runs\n\n| run | seed | mass [g] | u₀ [m/s] | ρ [g/cm³] | Δt [µs] | h_s [cm] | D [cm] | max [cm] | rest | "
        "rule |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : in.runs)
    md << "| " << r.id << " | " << r.bed_seed << " | " << format_finite(r.projectile_mass * 1e3, "%.2f") << " | "
       << format_finite(r.speed, "%.2f") << " | " << format_finite(r.grain_density / 1000, "%.3g") << " | "
       << format_finite(r.dt * 1e6, "%.3g") << " | " << format_finite(r.surface_height * 100, "%.2f") << " | "
       << format_finite(r.final_depth * 100, "%.2f") << " | " << format_finite(r.max_depth * 100, "%.2f") << " | "
       << (r.at_rest ? format_finite(r.time_to_rest, "%.3f") + " s" : "no (end of phase)") << " | "
       << (r.rest_rule.empty() ? "—" : r.rest_rule) << " |\n";
}

// The study's own law: the paper's where any run has it, else the one most
// runs have. The fits, the Δt study and the runs table are of its runs only.
std::string main_law(const std::vector<ImpactRecord>& records) {
  std::map<std::string, int> n;
  for (const auto& r : records) ++n[r.contact_model];
  if (n.empty() || n.count("paper")) return "paper";
  return std::max_element(n.begin(), n.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
}

// The study across laws: the case (grain density, mass, speed, Δt) with the
// most runs of other laws, and every run of it, of any law.
std::vector<ImpactRecord> law_study_runs(const std::vector<ImpactRecord>& records, const std::string& law) {
  using Key = std::tuple<double, double, double, double>;
  auto key = [](const ImpactRecord& r) -> Key {
    return {record_key(r.grain_density), record_key(r.projectile_mass), record_key(r.speed), record_key(r.dt * 1e6)};
  };
  std::map<Key, int> others;
  for (const auto& r : records)
    if (r.contact_model != law) ++others[key(r)];
  if (others.empty()) return {};
  const Key best =
      std::max_element(others.begin(), others.end(), [](const auto& a, const auto& b) { return a.second < b.second; })
          ->first;
  std::vector<ImpactRecord> out;
  for (const auto& r : records)
    if (key(r) == best) out.push_back(r);
  return out;
}

}  // namespace

ReportInputs report_inputs(const fs::path& dir) {
  ReportInputs in;
  in.out_dir = dir;
  const std::vector<ImpactRecord> records = find_impact_records(dir);
  const std::string law = main_law(records);
  in.law_study = law_study_runs(records, law);
  // the study's update: the default (half_step) where any run has it
  bool any_half = false;
  for (const auto& r : records) any_half = any_half || (r.contact_model == law && r.tangential_update == "half_step");
  const std::string update = any_half ? "half_step" : "synchronized";
  std::vector<ImpactRecord> all;
  for (const auto& r : records) {
    if (r.contact_model != law) continue;
    in.update_study.push_back(r);
    if (r.tangential_update == update) all.push_back(r);
  }
  std::map<double, int> by_dt;
  for (const auto& r : all) ++by_dt[record_key(r.dt * 1e6)];
  double main_dt = 0.0;
  int most = 0;
  for (const auto& [dt, n] : by_dt)
    if (n > most) most = n, main_dt = dt;
  std::map<std::tuple<double, double, double>, std::vector<const ImpactRecord*>> cases;
  for (const auto& r : all) {
    if (record_key(r.dt * 1e6) == main_dt) in.runs.push_back(r);
    cases[{record_key(r.grain_density), record_key(r.projectile_mass), record_key(r.speed)}].push_back(&r);
  }
  // the Δt study: the case run at the most distinct Δt (≥ 2), over all its seeds
  const std::vector<const ImpactRecord*>* widest = nullptr;
  std::size_t widest_dts = 1;
  for (const auto& [k, group] : cases) {
    std::set<double> dts;
    for (const auto* r : group) dts.insert(record_key(r->dt * 1e6));
    if (dts.size() > widest_dts) widest = &group, widest_dts = dts.size();
  }
  if (widest)
    for (const auto* r : *widest) in.dt_study.push_back(*r);
  // The splash picture (Fig. 2) of the reference impact, else of any run that has one.
  if (const ImpactRecord* ref = reference_run(in.runs); ref && fs::exists(ref->dir / "splash.csv"))
    in.splash_run = ref->dir;
  if (in.splash_run.empty())
    for (const auto& r : in.runs)
      if (fs::exists(r.dir / "splash.csv")) in.splash_run = r.dir;
  return in;
}

StudyFits write_study_report(const ReportInputs& in) {
  const OutputDir dir(in.out_dir);
  const StudyFits fits = fit_study(in.runs);
  // report.md is written last, from these fits: an older report goes first
  // (durably), so no kill or full disk leaves a report beside other fits.
  remove_file_durably(dir.file("report.md"));
  nlohmann::json j = fits_to_json(fits);
  for (const LawPoint& p : law_study_points(in.law_study))
    j["law_study"].push_back({{"model", p.model},
                              {"contact", p.contact_keys},
                              {"depth", ensemble_to_json(p.depth)},
                              {"diff", std::isfinite(p.diff) ? nlohmann::json(p.diff) : nlohmann::json(nullptr)},
                              {"diff_se", std::isfinite(p.diff_se) ? nlohmann::json(p.diff_se) : nlohmann::json(nullptr)},
                              {"distinguishable", p.distinguishable}});
  if (const UpdateStudy u = update_study(in.update_study); !u.empty()) j["update_study"] = update_study_to_json(u);
  dir.write_json("fits.json", j);
  ReportWriter out{dir, {}, gnuplot_available()};
  write_intro(out, in);
  const ImpactRecord* ref = reference_run(in.runs);
  if (ref) {
    write_reference_figures(out, ref);
    write_speed_figures(out, fits, ref);
  }
  if (!fits.depth_vs_mass.empty()) write_mass_figure(out, fits);
  if (!fits.depth_vs_inverse_density.empty()) write_density_figure(out, fits);
  if (!in.splash_run.empty() && std::filesystem::exists(in.splash_run / "splash.csv")) write_splash_figure(out, in);
  if (!fits.katsuragi_durian.empty()) write_katsuragi_durian(out, fits);
  write_time_step_and_spread(out, in, fits);
  if (!in.law_study.empty()) {
    ReportPage page = out.page();
    write_law_study(page, in.law_study);
  }
  if (const UpdateStudy u = update_study(in.update_study); !u.empty()) {
    ReportPage page = out.page();
    write_update_study(page, u);
  }
  write_against_paper(out, in, fits, ref);
  write_runs_table(out, in);
  dir.write("report.md", out.md.str());
  return fits;
}

}  // namespace impactdem
