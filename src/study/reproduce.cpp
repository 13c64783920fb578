#include "study/reproduce.hpp"

#include <chrono>
#include <cmath>
#include <tuple>
#include <cstdio>
#include <stdexcept>

#include "bed/impact_run.hpp"
#include "study/study_report.hpp"
#include "study/sweep_runner.hpp"

namespace impactdem {
namespace fs = std::filesystem;

int reproduce(const ReproduceOptions& o) {
  if (o.scale != "quick" && o.scale != "paper")
    throw std::invalid_argument("--scale must be quick or paper (got '" + o.scale + "')");
  const auto start = std::chrono::steady_clock::now();
  const fs::path inputs = o.inputs.empty() ? fs::path(IMPACTDEM_SOURCE_DIR) / "sweeps" : o.inputs;
  const fs::path mass_speed_file = inputs / (o.scale + "-mass-speed.toml");
  const fs::path density_file = inputs / (o.scale + "-density.toml");
  for (const auto& f : {mass_speed_file, density_file})
    if (!fs::exists(f)) throw std::runtime_error(f.string() + ": sweep file not found (set --inputs)");
  // Load both before running anything: a bad file fails now.
  const SweepSpec mass_speed = load_sweep(mass_speed_file);
  const SweepSpec density = load_sweep(density_file);

  auto sweep_options = [&](const std::string& sub) {
    SweepOptions s;
    s.out_dir = o.out_dir / sub;
    s.jobs = o.jobs;
    s.threads = o.threads;
    s.progress = o.progress;
    s.command_line = o.command_line;
    return s;
  };
  int rc = 0;
  std::fprintf(stderr, "reproduce (%s): 1/4 mass × speed sweep, %zu impacts\n", o.scale.c_str(), mass_speed.cases.size());
  // Both sweeps share DIR/study: one bed per density, a case common to both runs once.
  rc |= run_sweep(mass_speed, sweep_options("study"));
  std::fprintf(stderr, "reproduce (%s): 2/4 grain-density series, %zu impacts\n", o.scale.c_str(), density.cases.size());
  rc |= run_sweep(density, sweep_options("study"));

  // 3. Δt study on the reference case: heaviest, fastest, closest to 0.2 g/cm³.
  const SweepCase* ref = nullptr;
  for (const auto& c : mass_speed.cases)
    if (!ref || std::make_tuple(-std::abs(c.grain_density - 200.0), c.projectile_mass, c.speed) >
                    std::make_tuple(-std::abs(ref->grain_density - 200.0), ref->projectile_mass, ref->speed))
      ref = &c;
  std::fprintf(stderr, "reproduce (%s): 3/4 Δt study on %s\n", o.scale.c_str(), ref->id.c_str());
  const fs::path bed_dir = ensure_bed(mass_speed, ref->bed_id, sweep_options("study"));
  // (5 µs is the sweep's own run of the reference case)
  for (const char* dt : {"10e-6", "2.5e-6", "1.25e-6"}) {
    const fs::path dir = o.out_dir / "dt-study" / ("dt" + std::string(dt));
    if (case_finished(dir)) continue;
    auto overrides = ref->overrides;
    overrides.push_back(std::string("integrator.dt=") + dt);
    RunOptions ro;
    ro.out_dir = dir;
    ro.threads = o.threads;
    ro.resume = fs::exists(dir) && !fs::is_empty(dir);
    ro.progress = o.progress;
    ro.command_line = o.command_line;
    const int r = run_impact_from_bed(load_scene(mass_speed.scene.string(), overrides), bed_dir, ro);
    if (r != 0) std::fprintf(stderr, "reproduce: Δt = %s s failed (exit %d)\n", dt, r);
    rc |= r;
  }

  // 4. Fits and report over both sweeps.
  std::fprintf(stderr, "reproduce (%s): 4/4 fits and report\n", o.scale.c_str());
  ReportInputs in;
  in.out_dir = o.out_dir;
  in.scale = o.scale;
  in.runs = find_impact_records(o.out_dir / "study");
  in.dt_study = find_impact_records(o.out_dir / "dt-study");
  if (auto r = read_impact_record(o.out_dir / "study" / "runs" / ref->id)) in.dt_study.push_back(*r);
  in.splash_run = o.out_dir / "study" / "runs" / ref->id;
  write_study_report(in);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "reproduce (%s): done in %.0f s — %s\n", o.scale.c_str(), secs,
               (o.out_dir / "report.md").c_str());
  return rc ? 1 : 0;
}

}  // namespace impactdem
