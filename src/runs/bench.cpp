#include "runs/bench.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "engine/bed_engine.hpp"
#include "bed/bed_observables.hpp"
#include "bed/bed_protocol.hpp"
#include "bed/bed_report.hpp"
#include "runs/bed_run.hpp"
#include "output/checkpoint.hpp"
#include "output/lammps_export.hpp"
#include "output/progress.hpp"
#include "output/output_dir.hpp"

namespace impactdem::bed {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

BedSettings bench_bed(const BenchOptions& o) {
  BedSettings b;
  b.count = o.grains;
  b.radius = 1e-3;
  b.density = 200.0;
  // lid height H = N (4/3)πR³ / (φ_fill Lx Ly)
  const double volume = static_cast<double>(o.grains) * 4.0 / 3.0 * std::numbers::pi * std::pow(b.radius, 3);
  b.size = Vec3(0.075, 0.075, volume / (o.fill * 0.075 * 0.075));
  b.seed = o.seed;
  b.skin = o.skin;
  b.sort_every = o.sort_every;
  return b;
}

std::string bed_key(const BedSettings& b, const BenchOptions& o) {
  char buf[384];
  std::snprintf(buf, sizeof buf, "bench bed: N=%lld R=%.17g rho=%.17g size=%.17g,%.17g,%.17g seed=%llu growth=%lld settle=%lld skin=%.17g",
                static_cast<long long>(b.count), b.radius, b.density, b.size.x(), b.size.y(), b.size.z(),
                static_cast<unsigned long long>(b.seed), static_cast<long long>(o.prep_growth),
                static_cast<long long>(o.prep_settle), o.skin);
  return buf;
}

// The SPEC protocol (growth, settling) on the bench bed.
Checkpoint prepare_bed(const BedSettings& b, const BenchOptions& o, int threads) {
  const Vec3 g(0.0, 0.0, -9.8);
  BedEngine e(random_bed(b), engine_config(b, ContactParams{}, g, 5e-6, threads));
  const auto phases = bed_phases(b, o.prep_growth, o.prep_settle);
  Progress progress(phases.back().end, b.count, o.progress);
  for (const BedPhase& ph : phases) {
    if (ph.end == ph.begin) continue;
    enter_phase(e, ph, b);
    e.start_phase();
    const std::int64_t chunk = std::max<std::int64_t>(1, 20000000 / b.count);
    for (std::int64_t s = ph.begin; s < ph.end;) {
      const std::int64_t n = std::min(chunk, ph.end - s);
      e.advance(n);
      s += n;
      progress.update(s, s * 5e-6, "prepare " + ph.name);
    }
  }
  Checkpoint c;
  c.build = build_identity();
  c.scene_hash = scene_hash(bed_key(b, o));
  c.scene_path = bed_key(b, o);
  c.box = e.field().box;
  c.scheduled_steps = phases.back().end;
  c.counters = e.counters();
  c.state = e.state();
  c.history = e.history();
  return c;
}

}  // namespace

int run_bench(const BenchOptions& o, const std::string& command_line) {
  const int threads = resolve_threads(o.threads);
  if (o.bed_file.empty()) {
    const double h = bench_bed(o).size.z();
    if (h < 4e-3)
      throw std::runtime_error("bench: " + std::to_string(o.grains) + " grains fill the 7.5 x 7.5 cm box only " +
                               std::to_string(h * 1e3) + " mm high at fill " + std::to_string(o.fill) +
                               "; use at least ~3000 grains (a lid box of >= 4 grain radii)");
  }
  OutputDir out(o.out_dir);
  BedSettings b = bench_bed(o);
  Checkpoint bed;
  bool prepared = false;
  double prep_seconds = 0.0;
  std::string source;
  if (!o.bed_file.empty()) {
    bed = read_checkpoint(o.bed_file);
    source = o.bed_file.string();
    b.count = bed.state.size();
    b.size = Vec3(bed.box.lx, bed.box.ly, bed.box.height);
  } else {
    const auto cached = out.file("bed-" + std::to_string(o.grains) + "-seed" + std::to_string(o.seed) + ".ckpt");
    source = cached.string();
    bool reuse = false;
    if (std::filesystem::exists(cached)) {
      try {
        bed = read_checkpoint(cached);
        reuse = bed.scene_hash == scene_hash(bed_key(b, o));
      } catch (const CheckpointError&) {
        reuse = false;
      }
    }
    if (!reuse) {
      if (o.progress) std::cerr << "impactdem bench: preparing a settled bed of " << o.grains << " grains ("
                                << o.prep_growth << " growth + " << o.prep_settle << " settling steps)\n";
      const auto t0 = Clock::now();
      bed = prepare_bed(b, o, threads);
      prep_seconds = seconds_since(t0);
      write_checkpoint(cached, bed);
      prepared = true;
    } else if (o.progress) {
      std::cerr << "impactdem bench: reusing the settled bed " << cached.string() << "\n";
    }
  }
  out.write("bed.lammps.data", lammps_data(bed.state, bed.box, b.density,
                                           "impactdem bench bed, " + std::to_string(bed.state.size()) + " grains"));

  // The timed run starts where LAMMPS starts: the bed's positions at rest,
  // no contact history, gravity and floor on.
  BedState s = std::move(bed.state);  // one copy of the bed in memory while timing
  bed.history = ContactHistory{};
  std::fill(s.v.begin(), s.v.end(), Vec3::Zero());
  std::fill(s.w.begin(), s.w.end(), Vec3::Zero());
  std::fill(s.f.begin(), s.f.end(), Vec3::Zero());
  std::fill(s.t.begin(), s.t.end(), Vec3::Zero());
  std::fill(s.floor_spring.begin(), s.floor_spring.end(), Vec3::Zero());
  std::fill(s.lid_spring.begin(), s.lid_spring.end(), Vec3::Zero());
  std::fill(s.floor_touch.begin(), s.floor_touch.end(), 0);
  std::fill(s.lid_touch.begin(), s.lid_touch.end(), 0);
  s.x_ref = s.x;
  EngineConfig cfg = engine_config(b, ContactParams{}, Vec3(0.0, 0.0, -9.8), 5e-6, threads);
  cfg.field.box = bed.box;
  cfg.field.gravity_on = true;
  BedEngine e(std::move(s), cfg);
  e.start_phase();
  e.advance(o.warmup);
  const std::int64_t builds0 = e.counters().builds;
  std::vector<double> times;
  for (int r = 0; r < std::max(1, o.repeats); ++r) {
    const auto t0 = Clock::now();
    e.advance(o.steps);
    times.push_back(seconds_since(t0));
    if (o.progress)
      std::fprintf(stderr, "impactdem bench: repeat %d: %lld steps in %.3f s = %.3e particle-steps/s\n", r + 1,
                   static_cast<long long>(o.steps), times.back(),
                   static_cast<double>(e.state().size()) * o.steps / times.back());
  }
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double n = static_cast<double>(e.state().size());
  const BedObservables obs = observe(e.state(), e.list(), e.field(), Vec3(0.0, 0.0, -9.8), threads);
  const BedAssessment a = assess_bed(e, Vec3(0.0, 0.0, -9.8), b.radius, threads);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);

  nlohmann::json j;
  j["grains"] = e.state().size();
  j["steps"] = o.steps;
  j["repeats"] = times.size();
  j["threads"] = threads;
  j["warmup_steps"] = o.warmup;
  j["time_step"] = cfg.dt;
  j["skin"] = cfg.skin;
  j["fill"] = o.fill;
  j["prep_growth_steps"] = o.prep_growth;
  j["prep_settle_steps"] = o.prep_settle;
  j["box"] = {bed.box.lx, bed.box.ly};
  j["wall_seconds_each"] = times;
  j["wall_seconds"] = median;
  j["particle_steps_per_second"] = n * static_cast<double>(o.steps) / median;
  j["particle_steps_per_second_best"] = n * static_cast<double>(o.steps) / sorted.front();
  j["bytes_per_particle"] = static_cast<double>(e.bytes()) / n;
  j["peak_rss_bytes"] = static_cast<double>(ru.ru_maxrss) * 1024.0;
  j["peak_rss_bytes_per_particle"] = static_cast<double>(ru.ru_maxrss) * 1024.0 / n;
  j["neighbors_per_particle"] = 2.0 * static_cast<double>(e.list().pairs()) / n;
  j["contacts_per_particle"] = 2.0 * static_cast<double>(obs.contacts) / n;
  j["wall_contacts"] = obs.wall_contacts;
  j["neighbor_builds_timed"] = e.counters().builds - builds0;
  j["surface_height"] = a.surface.height;
  j["packing_fraction"] = a.surface.bulk_fraction;
  j["deterministic"] = true;
  j["bed_source"] = source;
  j["bed_prepared_now"] = prepared;
  j["bed_prepare_seconds"] = prep_seconds;
  j["lammps_data"] = "bed.lammps.data";
  j["peer_command"] = "/work/shared/bench/peer-bench.sh " + out.file("bed.lammps.data").string() + " " +
                      std::to_string(o.steps) + " 2";
  j["build"] = build_identity();
  j["command_line"] = command_line;
  out.write_json("bench.json", j);
  std::printf("%.6e particle-steps/s (median of %zu; %lld grains, %lld steps, %d threads; %.0f B/particle, "
              "%.2f neighbours and %.2f contacts per particle)\n",
              n * o.steps / median, times.size(), static_cast<long long>(e.state().size()),
              static_cast<long long>(o.steps), threads, static_cast<double>(e.bytes()) / n,
              2.0 * e.list().pairs() / n, 2.0 * obs.contacts / n);
  return 0;
}

}  // namespace impactdem::bed
