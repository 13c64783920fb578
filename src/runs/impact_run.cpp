// Beds for sweeps and the impact phase (issue 4 §1).
//
// Impact set-up (docs/impact.md): the projectile (diameter D, density ρ_p,
// m = ρ_p π D³/6, I = (2/5) m R²) is centred laterally (or at [projectile]
// lateral_position) with velocity (0, 0, −u₀). Its lowest point starts at
// the measured free surface h_s — raised, if needed, to the lowest height
// where it overlaps no grain, so it never starts inside a grain (a
// starting overlap of up to a grain diameter would fire grains off at
// k_n ξ/m ≈ 10⁶ m/s²). Depth is always measured from h_s:
//   z(t) = h_s − (z_p(t) − R_p)        (lowest point; centre depth h_s − z_p)
// Rest: |v_p| < 5 mm/s and the projectile's kinetic energy below 1e-6 of
// ½ m (u₀² + 2 g R_p), both held for 20 ms; time_to_rest is the start of
// that window, final_depth the depth there. The run stops at rest unless
// [impact] stop_at_rest = false; without rest, D is the depth at the end of
// the phase and summary.json says so.
#include "runs/impact_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>

#include <nlohmann/json.hpp>

#include "engine/bed_engine.hpp"
#include "bed/bed_observables.hpp"
#include "bed/bed_protocol.hpp"
#include "runs/bed_run.hpp"
#include "output/checkpoint.hpp"
#include "output/progress.hpp"
#include "output/vtk_writer.hpp"
#include "output/output_dir.hpp"
#include "scene/scene_error.hpp"

namespace impactdem {
namespace fs = std::filesystem;
namespace {

constexpr double kRestSpeed = 5e-3;     // m/s
constexpr double kRestWindow = 0.02;    // s
constexpr double kRestEnergyRatio = 1e-6;

nlohmann::json read_json_file(const fs::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error(p.string() + ": cannot read");
  return nlohmann::json::parse(in);
}

std::string row(const std::vector<double>& v) {
  std::string s;
  char b[40];
  for (std::size_t k = 0; k < v.size(); ++k) {
    std::snprintf(b, sizeof b, "%.10g", v[k]);
    s += (k ? "," : "") + std::string(b);
  }
  return s + "\n";
}

}  // namespace

bool bed_ready(const fs::path& bed_dir) {
  if (!fs::exists(bed_dir / "checkpoint.bin") || !fs::exists(bed_dir / "summary.json")) return false;
  try {
    const auto s = read_json_file(bed_dir / "summary.json");
    return s.value("kind", "") == "bed" && s["failure"].is_null() &&
           s.value("steps", -1) == s.value("growth_steps", -2) + s.value("settle_steps", -2);
  } catch (const std::exception&) {
    return false;
  }
}

int prepare_bed(const Scene& scene, const RunOptions& options) {
  Scene bed_scene = scene;
  bed_scene.projectile.reset();
  bed_scene.impact.steps = 0;
  return bed::run_bed(bed_scene, options, {});
}

int run_bed_and_impact(const Scene& scene, const RunOptions& options) {
  RunOptions bed_options = options;
  bed_options.out_dir = options.out_dir / "bed";
  if (!bed_ready(bed_options.out_dir)) {
    bed_options.resume = fs::exists(bed_options.out_dir / "checkpoint.bin");
    const int rc = prepare_bed(scene, bed_options);
    if (rc != 0) return rc;
  }
  return run_impact_from_bed(scene, bed_options.out_dir, options);
}

int run_impact_from_bed(const Scene& scene, const fs::path& bed_dir, const RunOptions& opt) {
  using namespace bed;
  const std::string f = scene.path;
  if (!scene.bed || !scene.projectile || scene.impact.steps <= 0)
    throw SceneError(f + ": an impact needs [bed], [projectile] and [impact] steps > 0");
  if (!bed_ready(bed_dir))
    throw std::runtime_error(bed_dir.string() + ": no settled bed here (run the bed first: its summary.json must "
                             "report a finished settling and checkpoint.bin must exist)");
  // The bed must be this scene's bed: same grains and contact law (Δt may differ: the Δt study).
  const auto bed_summary = read_json_file(bed_dir / "summary.json");
  const auto bed_prov = read_json_file(bed_dir / "provenance.json");
  const Scene bed_scene = load_scene_from_string(bed_prov.value("scene_resolved", ""), (bed_dir / "provenance.json").string());
  // Every key that fixes the grains and the contact law must agree (Δt may differ: the Δt study).
  const BedSettings &b = *scene.bed, &bb = *bed_scene.bed;
  const std::pair<const char*, std::pair<double, double>> keys[] = {
      {"bed.count", {double(b.count), double(bb.count)}},
      {"bed.radius", {b.radius, bb.radius}},
      {"bed.density", {b.density, bb.density}},
      {"bed.seed", {double(b.seed), double(bb.seed)}},
      {"bed.size[0]", {b.size.x(), bb.size.x()}},
      {"bed.size[1]", {b.size.y(), bb.size.y()}},
      {"contact.kn", {scene.contact.kn, bed_scene.contact.kn}},
      {"contact.ks", {scene.contact.ks, bed_scene.contact.ks}},
      {"contact.gamma_n", {scene.contact.gamma_n, bed_scene.contact.gamma_n}},
      {"contact.mu", {scene.contact.mu, bed_scene.contact.mu}},
  };
  for (const auto& [key, v] : keys)
    if (std::abs(v.first - v.second) > 1e-12 * std::max(std::abs(v.first), std::abs(v.second))) {
      std::ostringstream m;
      m.precision(17);
      m << f << ": the bed in " << bed_dir.string() << " was prepared with " << key << " = " << v.second
        << ", this scene has " << v.first << "; prepare a bed for this scene (or point --bed at one)";
      throw SceneError(m.str());
    }
  const std::string note = check_bed_time_step(b, scene.contact, scene.integrator.dt, scene.integrator.allow_unstable_dt);
  Checkpoint ck = read_checkpoint(bed_dir / "checkpoint.bin");
  if (!bed_summary.value("at_rest", false) && opt.progress)
    std::cerr << "impactdem: warning: the bed in " << bed_dir.string()
              << " did not reach rest in settling (see its bed_report.md); the impact runs on it anyway\n";

  const int threads = resolve_threads(opt.threads);
  const auto wall_start = std::chrono::steady_clock::now();
  RunClock clock;
  OutputDir out(opt.out_dir);
  fs::create_directories(out.file("vtk"));
  if (!note.empty() && opt.progress) std::cerr << "impactdem: " << note << "\n";

  EngineConfig config = engine_config(scene, threads);
  config.pair_kernel = opt.pair_kernel;
  BedEngine engine(std::move(ck.state), config);
  engine.resume(ck.history, ck.counters);
  BedPhase phase{"impact", ck.counters.step, ck.counters.step + scene.impact.steps, true, false, false};
  enter_phase(engine, phase, b);

  // The projectile.
  const ProjectileSettings& ps = *scene.projectile;
  const double h_s = bed_summary.value("surface_height", 0.0);
  Projectile p;
  p.radius = 0.5 * ps.diameter;
  p.mass = ps.density * std::numbers::pi / 6.0 * ps.diameter * ps.diameter * ps.diameter;
  p.inertia = 0.4 * p.mass * p.radius * p.radius;
  const double px = ps.lateral_x >= 0.0 ? ps.lateral_x : 0.5 * b.size.x();
  const double py = ps.lateral_y >= 0.0 ? ps.lateral_y : 0.5 * b.size.y();
  // Lowest point at h_s, or the lowest centre height above that at which the
  // projectile overlaps no grain. Grain i forbids the centre heights
  // (z_i − s_i, z_i + s_i), s_i = √((R_p + R_i)² − ρ_i²) (ρ_i: lateral
  // distance); going up through those intervals in order of their lower ends
  // finds the lowest free height. A grain flying well above the surface (an
  // unsettled bed) does not lift the start: only grains the projectile would
  // overlap do.
  double bottom = h_s;
  {
    const BedState& s = engine.state();
    const PeriodicBox& box = engine.field().box;
    std::vector<std::pair<double, double>> forbidden;
    for (Index i = 0; i < s.size(); ++i) {
      const Vec3 d = box.separation(s.x[i], Vec3(px, py, 0.0));
      const double lateral = std::hypot(d.x(), d.y());
      const double reach = p.radius + s.radius[i];
      if (lateral >= reach) continue;
      const double half = std::sqrt(reach * reach - lateral * lateral);
      forbidden.push_back({s.x[i].z() - half, s.x[i].z() + half});
    }
    std::sort(forbidden.begin(), forbidden.end());
    double centre = h_s + p.radius;
    for (const auto& [lo, hi] : forbidden) {
      if (lo >= centre) break;
      if (hi > centre) centre = hi + 1e-7;
    }
    bottom = centre - p.radius;
  }
  p.x = Vec3(px, py, bottom + p.radius);
  p.v = Vec3(0.0, 0.0, -ps.speed);
  engine.set_projectile(&p);
  engine.start_phase();

  const double dt = config.dt;
  const std::int64_t total = scene.impact.steps;
  const std::int64_t sample_every =
      scene.output.interval > 0.0 ? std::max<std::int64_t>(1, std::llround(scene.output.interval / dt)) : 1;
  const std::int64_t vtk_every = scene.output.vtk_every;
  const std::int64_t splash_step = std::llround(scene.impact.splash_time / dt);
  const double g = scene.gravity.norm();
  const double rest_energy = kRestEnergyRatio * 0.5 * p.mass * (ps.speed * ps.speed + 2.0 * g * p.radius);
  const std::int64_t window_steps = std::max<std::int64_t>(1, std::llround(kRestWindow / dt));

  std::string series = "t,projectile_x,projectile_y,projectile_z,depth,center_depth,projectile_vx,projectile_vy,"
                       "projectile_vz,projectile_speed,projectile_ke,grain_ke,projectile_contacts,grain_contacts\n";
  std::vector<VtkEntry> snapshots, p_snapshots;
  double max_depth = -1e300;
  std::int64_t quiet_since = -1, rest_step = -1;
  std::string failure;
  Progress progress(total, b.count + 1, opt.progress);
  auto depth_of = [&] { return h_s - (p.x.z() - p.radius); };

  auto sample = [&](std::int64_t k) {
    const BedObservables o = observe(engine.state(), engine.list(), engine.field(), scene.gravity, threads);
    const double ke_p = 0.5 * p.mass * p.v.squaredNorm() + 0.5 * p.inertia * p.w.squaredNorm();
    series += row({static_cast<double>(k) * dt, p.x.x(), p.x.y(), p.x.z(), depth_of(), h_s - p.x.z(), p.v.x(), p.v.y(),
                   p.v.z(), p.v.norm(), ke_p, o.kinetic(), static_cast<double>(p.contact_count()),
                   static_cast<double>(o.contacts)});
    if (o.max_overlap > 0.5 * b.radius) failure = "a grain–grain overlap exceeds half a radius";
  };
  auto snapshot = [&](std::int64_t k) {
    char name[64];
    std::snprintf(name, sizeof name, "vtk/impact_%07lld.vtp", static_cast<long long>(k));
    write_vtp(out.file(name), engine.state(), contact_counts(engine.state(), engine.list()), k * dt);
    snapshots.push_back({k, k * dt, name});
    out.write("impact.pvd", pvd_document(snapshots));
    BedState one;
    one.resize(1);
    one.id[0] = 0;
    one.x[0] = p.x;
    one.v[0] = p.v;
    one.w[0] = p.w;
    one.radius[0] = p.radius;
    std::snprintf(name, sizeof name, "vtk/projectile_%07lld.vtp", static_cast<long long>(k));
    out.write(name, vtp_document(one, {p.contact_count()}, k * dt));
    p_snapshots.push_back({k, k * dt, name});
    out.write("projectile.pvd", pvd_document(p_snapshots));
  };
  auto splash = [&] {
    // Side view: grains with y ≥ y_p (the y < y_p half cut away), coloured by speed.
    std::string csv = "x,y,z,radius,speed,kind\n";
    const BedState& s = engine.state();
    for (Index i = 0; i < s.size(); ++i) {
      const double dy = PeriodicBox::min_image(s.x[i].y() - p.x.y(), b.size.y());
      if (dy < 0.0) continue;
      csv += row({s.x[i].x(), s.x[i].y(), s.x[i].z(), s.radius[i], s.v[i].norm(), 0.0});
    }
    csv += row({p.x.x(), p.x.y(), p.x.z(), p.radius, p.v.norm(), 1.0});
    out.write("splash.csv", csv);
  };

  std::int64_t k = 0;
  sample(0);
  if (vtk_every > 0) snapshot(0);
  try {
    while (k < total) {
      std::int64_t next = std::min(total, (k / sample_every + 1) * sample_every);
      if (splash_step > k) next = std::min(next, splash_step);
      engine.advance(next - k);
      k = next;
      if (k == splash_step) splash();
      if (k % sample_every == 0 || k == total) {
        sample(k);
        max_depth = std::max(max_depth, depth_of());
        const double ke = 0.5 * p.mass * p.v.squaredNorm();
        if (p.v.norm() < kRestSpeed && ke < rest_energy) {
          if (quiet_since < 0) quiet_since = k;
          if (k - quiet_since >= window_steps && rest_step < 0) rest_step = quiet_since;
        } else {
          quiet_since = -1;
        }
      }
      if (vtk_every > 0 && k % vtk_every == 0) snapshot(k);
      if (!failure.empty()) break;
      if (k % (200 * sample_every) == 0) out.write("series.csv", series);  // a killed run keeps its series
      char status[96];
      std::snprintf(status, sizeof status, "impact  depth %.2f cm  |v| %.3f m/s", 100.0 * depth_of(), p.v.norm());
      progress.update(k, k * dt, status);
      if (rest_step >= 0 && scene.impact.stop_at_rest) break;
    }
  } catch (const EngineError& e) {
    failure = e.what();
  }
  if (splash_step > k) splash();  // the run ended before the splash time: the last state
  out.write("series.csv", series);

  // Final depth: at the start of the rest window, read back from the series.
  double final_depth = depth_of();
  if (rest_step >= 0) {
    // the depth changes by < kRestSpeed · window over the window; take the rest-start row
    std::istringstream in(series);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      const double t = std::strtod(line.c_str(), nullptr);
      if (std::llround(t / dt) == rest_step) {
        std::size_t pos = 0;
        for (int c = 0; c < 4; ++c) pos = line.find(',', pos) + 1;
        final_depth = std::strtod(line.c_str() + pos, nullptr);
        break;
      }
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  nlohmann::json s;
  s["kind"] = "impact";
  s["status"] = failure.empty() ? "completed" : "stopped";
  if (!failure.empty()) s["error"] = failure;
  s["bed_dir"] = fs::absolute(bed_dir).string();
  s["grain_density"] = b.density;
  s["grains"] = b.count;
  s["dt"] = dt;
  s["projectile"] = {{"diameter", ps.diameter}, {"density", ps.density}, {"mass", p.mass}, {"speed", ps.speed},
                     {"start_position", {px, py, bottom + p.radius}},
                     {"start_gap_above_surface", bottom - h_s}};
  s["surface_height"] = h_s;
  s["bed_at_rest"] = bed_summary.value("at_rest", false);
  s["surface_height_method"] = bed_summary.value("surface_height_method", "");
  s["depth_definition"] = "z = h_s − (z_projectile − R): free surface to the projectile's lowest point";
  s["final_depth"] = final_depth;
  s["max_depth"] = max_depth;
  s["at_rest"] = rest_step >= 0;
  s["time_to_rest"] = rest_step >= 0 ? nlohmann::json(rest_step * dt) : nlohmann::json(nullptr);
  s["final_depth_at"] = rest_step >= 0 ? "rest (start of the rest window)" : "end of the impact phase: NOT at rest";
  s["rest_criterion"] = "|v_p| < 5 mm/s and ½ m v_p² < 1e-6 · ½ m (u0² + 2 g R), both for 20 ms";
  s["steps"] = k;
  s["simulated_time"] = k * dt;
  s["wall_seconds"] = wall;
  s["particle_steps_per_second"] = wall > 0 ? static_cast<double>(k) * (b.count + 1) / wall : 0.0;
  out.write_json("summary.json", s);
  nlohmann::json prov = make_provenance(scene, threads, clock, opt.command_line);
  prov["bed_dir"] = fs::absolute(bed_dir).string();
  prov["pair_kernel"] = engine.pair_kernel().name;
  out.write_json("provenance.json", prov);
  if (opt.progress)
    std::fprintf(stderr, "impactdem: impact %s: D = %.2f cm (%s), %.1f s\n", opt.out_dir.c_str(), final_depth * 100,
                 rest_step >= 0 ? "at rest" : "NOT at rest", wall);
  if (!failure.empty()) {
    std::cerr << "impactdem: impact stopped: " << failure << "\n";
    return 3;
  }
  return 0;
}

}  // namespace impactdem
