#include "runs/bench.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <numbers>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "bed/bed_observables.hpp"
#include "bed/bed_protocol.hpp"
#include "bed/bed_report.hpp"
#include "engine/bed_engine.hpp"
#include "output/checkpoint.hpp"
#include "output/lammps_export.hpp"
#include "output/output_dir.hpp"
#include "output/progress.hpp"
#include "runs/bed_run.hpp"
#include "scene/scene.hpp"
#include "output/build_identity.hpp"

namespace impactdem::bed {

std::filesystem::path default_bench_scene() { return std::filesystem::path(IMPACTDEM_SOURCE_DIR) / "scenes" / "paper.toml"; }

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// A bed as the bench uses it, and where it came from.
struct BenchBed {
  Checkpoint bed;
  std::string source;
  bool prepared_now = false;
  double prepare_seconds = 0.0;  // of the preparation, now or when it was cached
  std::int64_t copies = 1;       // stacked copies of the tile (1: grown as it is)
};

// The bench's scene for a bed of n grains: the scene's grain, contact law,
// gravity, Δt and periods; the bench's count, seed, lid height
// H = n (4/3)πR³/(φ_fill Lx Ly) and protocol lengths; no VTK, no interim
// checkpoints.
Scene bench_scene(const BenchOptions& o, std::int64_t n) {
  const Scene base = load_scene(o.scene.string());
  if (!base.bed) throw std::runtime_error("bench: " + o.scene.string() + " has no [bed]");
  const BedSettings& b = *base.bed;
  const double volume = static_cast<double>(n) * 4.0 / 3.0 * std::numbers::pi * std::pow(b.radius, 3);
  const double h = volume / (o.fill * b.size.x() * b.size.y());
  if (h < 4.0 * b.radius)
    throw std::runtime_error("bench: " + std::to_string(n) + " grains fill the " + number(b.size.x()) + " x " +
                             number(b.size.y()) + " m box only " + number(h) + " m high at fill " + number(o.fill) +
                             "; use more grains (a lid box of >= 4 grain radii)");
  std::vector<std::string> sets = {
      "bed.count=" + std::to_string(n),
      "bed.size=[" + number(b.size.x()) + "," + number(b.size.y()) + "," + number(h) + "]",
      "bed.seed=" + std::to_string(o.seed),
      "bed.sort_every=" + std::to_string(o.sort_every),
      "growth.steps=" + std::to_string(o.prep_growth),
      "settle.steps=" + std::to_string(o.prep_settle),
      "output.vtk_every=0",
      "output.checkpoint_every=0"};
  if (o.skin > 0.0) sets.push_back("bed.skin=" + number(o.skin));
  return load_scene(o.scene.string(), sets);
}

double cached_seconds(const fs::path& sidecar) {
  std::ifstream in(sidecar);
  if (!in) return 0.0;
  try {
    return nlohmann::json::parse(in).value("prepare_seconds", 0.0);
  } catch (const nlohmann::json::exception&) {
    return 0.0;
  }
}

// A bed of n grains by the bed run's own protocol (runs/bed_run.hpp), in
// DIR/bed-N-seedS/; reused when its checkpoint belongs to this very scene.
BenchBed grown_bed(const BenchOptions& o, std::int64_t n, int threads) {
  const Scene scene = bench_scene(o, n);
  const fs::path dir = o.out_dir / ("bed-" + std::to_string(n) + "-seed" + std::to_string(o.seed));
  const fs::path ck = dir / "checkpoint.bin";
  BenchBed r;
  r.source = ck.string();
  if (fs::exists(ck)) {
    try {
      r.bed = read_checkpoint(ck);
      if (r.bed.scene_hash == scene_hash(scene.resolved_toml) && r.bed.counters.step == r.bed.scheduled_steps) {
        r.prepare_seconds = cached_seconds(dir / "bench-prepare.json");
        if (o.progress) std::cerr << "impactdem bench: reusing the settled bed " << ck.string() << "\n";
        return r;
      }
    } catch (const CheckpointError&) {
    }
  }
  if (o.progress)
    std::cerr << "impactdem bench: preparing a settled bed of " << n << " grains (" << o.prep_growth
              << " growth + " << o.prep_settle << " settling steps) in " << dir.string() << "\n";
  RunOptions ro;
  ro.out_dir = dir;
  ro.threads = threads;
  ro.progress = o.progress;
  ro.command_line = "impactdem bench (bed preparation)";
  ro.pair_kernel = o.pair_kernel;
  const auto t0 = Clock::now();
  if (run_bed(scene, ro, {}) != 0) throw std::runtime_error("bench: preparing the bed in " + dir.string() + " failed");
  r.prepare_seconds = seconds_since(t0);
  OutputDir(dir).write_json("bench-prepare.json", {{"prepare_seconds", r.prepare_seconds}});
  r.bed = read_checkpoint(ck);
  r.prepared_now = true;
  return r;
}

// A settled tile, ready to stack: its grains split into the bed and the
// loose grains on top (centre above the `quantile` of z: the crust that
// would keep the next copy high above most of the surface, and grains still
// bouncing when settling ended). The next copy lands on the bed below after
// a fall of (gap); the loose grains are put on top of the stack.
struct TileSplit {
  std::vector<Index> bed, fliers;
  double zmin = 0.0, bed_top = 0.0, flier_bottom = 0.0, flier_top = 0.0, rmax = 0.0;
};

TileSplit split_tile(const BedState& s, double quantile) {
  TileSplit t;
  std::vector<double> z(s.x.size());
  for (Index i = 0; i < s.size(); ++i) {
    z[i] = s.x[i].z();
    t.rmax = std::max(t.rmax, s.radius[i]);
  }
  std::vector<double> sorted = z;
  const std::size_t q = std::min(sorted.size() - 1, static_cast<std::size_t>(quantile * static_cast<double>(sorted.size())));
  std::nth_element(sorted.begin(), sorted.begin() + q, sorted.end());
  const double cut = sorted[q];
  t.zmin = *std::min_element(z.begin(), z.end());
  t.bed_top = t.zmin;
  t.flier_bottom = 1e300;
  t.flier_top = -1e300;
  for (Index i = 0; i < s.size(); ++i) {
    if (z[i] <= cut) {
      t.bed.push_back(i);
      t.bed_top = std::max(t.bed_top, z[i]);
    } else {
      t.fliers.push_back(i);
      t.flier_bottom = std::min(t.flier_bottom, z[i]);
      t.flier_top = std::max(t.flier_top, z[i]);
    }
  }
  return t;
}

// The lift Δz at which a copy of the tile's bed stacked on it overlaps it
// nowhere: for every pair (i low copy, j high copy) with lateral distance
// ρ < R_i + R_j, z_j + Δz − z_i ≥ √((R_i + R_j)² − ρ²). Only pairs with i in
// the top band and j in the bottom band (4 R_max each) are searched; every
// other pair needs at most z_top − z_min − 2 R_max, which is taken as a floor.
double stack_offset(const BedState& s, const TileSplit& t, const PeriodicBox& box) {
  std::vector<Index> top, bottom;
  for (const Index i : t.bed) {
    if (s.x[i].z() > t.bed_top - 4.0 * t.rmax) top.push_back(i);
    if (s.x[i].z() < t.zmin + 4.0 * t.rmax) bottom.push_back(i);
  }
  double dz = t.bed_top - t.zmin - 2.0 * t.rmax;
  for (const Index i : top)
    for (const Index j : bottom) {
      const Vec3 d = box.separation(s.x[i], s.x[j]);
      const double reach = s.radius[i] + s.radius[j];
      const double rho2 = d.x() * d.x() + d.y() * d.y();
      if (rho2 < reach * reach) dz = std::max(dz, d.z() + std::sqrt(reach * reach - rho2));
    }
  return dz + 1e-3 * t.rmax;  // a clearance of 10⁻³ R: no contact at the start
}

// `copies` copies of the tile's bed, copy c lifted by c Δz, ids c·n + id; the
// fliers of copy c keep their place above the top copy, their sets stacked
// (c + 1) L apart (L = the set's height + 2 R_max + clearance, so no two sets
// meet); the top copy keeps its own. At rest, no wall springs.
BedState stack_copies(const BedState& tile, const TileSplit& t, std::int64_t copies, double dz) {
  const Index n = tile.size();
  const double top = static_cast<double>(copies - 1) * dz;
  const double set_gap = t.fliers.empty() ? 0.0 : t.flier_top - t.flier_bottom + 2.001 * t.rmax;
  BedState s;
  s.resize(static_cast<Index>(copies * n));
  Index k = 0;
  auto put = [&](std::int64_t c, Index i, double lift) {
    s.id[k] = static_cast<Index>(c * n + tile.id[i]);
    s.x[k] = tile.x[i] + Vec3(0.0, 0.0, lift);
    s.radius[k] = tile.radius[i];
    s.mass[k] = tile.mass[i];
    s.inertia[k] = tile.inertia[i];
    ++k;
  };
  for (std::int64_t c = 0; c < copies; ++c) {
    for (const Index i : t.bed) put(c, i, static_cast<double>(c) * dz);
    const double lift = c == copies - 1 ? top : top + static_cast<double>(c + 1) * set_gap;
    for (const Index i : t.fliers) put(c, i, lift);
  }
  s.x_ref = s.x;
  s.update_index_of_id();
  return s;
}

// The settling phase of the protocol (gravity on, no lid) for `steps` steps.
BedEngine relaxed(BedState s, const Scene& scene, const PeriodicBox& box, const BenchOptions& o, int threads) {
  const BedSettings& b = *scene.bed;
  EngineConfig cfg = engine_config(b, scene.contact, scene.gravity, scene.integrator.dt, threads);
  cfg.field.box = box;
  cfg.pair_kernel = o.pair_kernel;
  BedEngine e(std::move(s), cfg);
  const BedPhase settle{"relax", 0, o.relax, true, false, false};
  enter_phase(e, settle, b);
  e.start_phase();
  Progress progress(o.relax, e.state().size(), o.progress);
  const std::int64_t chunk = std::max<std::int64_t>(1, 20000000 / e.state().size());
  for (std::int64_t step = 0; step < o.relax;) {
    const std::int64_t n = std::min(chunk, o.relax - step);
    e.advance(n);
    step += n;
    progress.update(step, static_cast<double>(step) * cfg.dt, "relax stacked bed");
  }
  return e;
}

// k × tile grains: k stacked copies of the settled tile, relaxed; cached
// as DIR/bed-N-seedS.ckpt, keyed by the tile's scene, k and the relaxation.
BenchBed stacked_bed(const BenchOptions& o, int threads) {
  const std::int64_t copies = o.grains / o.tile;
  BenchBed tile = grown_bed(o, o.tile, threads);
  const std::string key = "bench stacked bed (fliers on top): tile scene " + std::to_string(tile.bed.scene_hash) + ", " +
                          std::to_string(copies) + " copies, " + std::to_string(o.relax) + " relaxation steps, loose above quantile " + number(o.stack_quantile);
  const fs::path cached = o.out_dir / ("bed-" + std::to_string(o.grains) + "-seed" + std::to_string(o.seed) + ".ckpt");
  const fs::path sidecar = o.out_dir / ("bed-" + std::to_string(o.grains) + "-seed" + std::to_string(o.seed) + ".json");
  BenchBed r;
  r.source = cached.string();
  r.copies = copies;
  if (fs::exists(cached)) {
    try {
      r.bed = read_checkpoint(cached);
      if (r.bed.scene_hash == scene_hash(key)) {
        r.prepare_seconds = cached_seconds(sidecar);
        if (o.progress) std::cerr << "impactdem bench: reusing the stacked bed " << cached.string() << "\n";
        return r;
      }
    } catch (const CheckpointError&) {
    }
  }
  const auto t0 = Clock::now();
  const Scene scene = bench_scene(o, o.tile);
  PeriodicBox box = tile.bed.box;
  const TileSplit split = split_tile(tile.bed.state, o.stack_quantile);
  const double dz = stack_offset(tile.bed.state, split, box);
  box.height = static_cast<double>(copies) * box.height;
  if (o.progress)
    std::cerr << "impactdem bench: " << copies << " copies of the " << o.tile << "-grain bed stacked " << dz * 1e3
              << " mm apart (" << split.fliers.size() << " grains above its surface go on top), relaxing "
              << o.relax << " steps\n";
  const BedEngine e = relaxed(stack_copies(tile.bed.state, split, copies, dz), scene, box, o, threads);
  r.bed.build = build_identity();
  r.bed.scene_hash = scene_hash(key);
  r.bed.scene_path = key;
  r.bed.box = box;
  r.bed.counters = e.counters();
  r.bed.scheduled_steps = e.counters().step;
  r.bed.state = e.state();
  r.bed.history = e.history();
  write_checkpoint(cached, r.bed);
  r.prepare_seconds = tile.prepare_seconds + seconds_since(t0);
  OutputDir(o.out_dir).write_json(sidecar.filename().string(),
                                  {{"prepare_seconds", r.prepare_seconds}, {"stack_offset", dz}, {"copies", copies},
                                   {"fliers_per_copy", split.fliers.size()}});
  r.prepared_now = true;
  return r;
}

BenchBed bench_bed(const BenchOptions& o, int threads) {
  if (!o.bed_file.empty()) {
    BenchBed r;
    r.bed = read_checkpoint(o.bed_file);
    r.source = o.bed_file.string();
    return r;
  }
  if (o.tile > 0 && o.grains > o.tile) {
    if (o.grains % o.tile != 0)
      throw std::runtime_error("bench: " + std::to_string(o.grains) + " grains is more than the tile of " +
                               std::to_string(o.tile) + " but not a whole multiple of it; use k x " +
                               std::to_string(o.tile) + " grains (e.g. 207360) or --tile 0 to grow it whole");
    return stacked_bed(o, threads);
  }
  return grown_bed(o, o.grains, threads);
}

// The timed run starts where LAMMPS starts: the bed's positions at rest,
// no contact history, gravity and floor on.
BedEngine engine_at_rest(BenchBed& b, const Scene& scene, const BenchOptions& o, int threads) {
  BedState s = std::move(b.bed.state);  // one copy of the bed in memory while timing
  b.bed.history = ContactHistory{};
  for (auto* a : {&s.v, &s.w, &s.f, &s.t, &s.floor_spring, &s.lid_spring}) std::fill(a->begin(), a->end(), Vec3::Zero());
  std::fill(s.floor_touch.begin(), s.floor_touch.end(), 0);
  std::fill(s.lid_touch.begin(), s.lid_touch.end(), 0);
  s.x_ref = s.x;
  EngineConfig cfg = engine_config(*scene.bed, scene.contact, scene.gravity, scene.integrator.dt, threads);
  cfg.field.box = b.bed.box;
  cfg.field.gravity_on = true;
  cfg.pair_kernel = o.pair_kernel;
  BedEngine e(std::move(s), cfg);
  e.start_phase();
  return e;
}

std::string host_cpu() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

// The instruction set a kernel runs on (engine/pair_kernel.hpp).
std::string kernel_isa(const std::string& kernel) {
  if (kernel == "avx512") return "AVX-512F (8 doubles)";
  if (kernel == "avx2") return "AVX2 (4 doubles)";
  if (kernel == "base") return "baseline SIMD of the build (SSE2 on x86-64, 2 doubles)";
  return "scalar";
}

}  // namespace

int run_bench(const BenchOptions& o, const std::string& command_line) {
  const int threads = resolve_threads(o.threads);
  const Scene scene = bench_scene(o, o.bed_file.empty() && o.grains <= o.tile ? o.grains : o.tile);
  OutputDir out(o.out_dir);
  BenchBed b = bench_bed(o, threads);
  out.write("bed.lammps.data", lammps_data(b.bed.state, b.bed.box, scene.bed->density,
                                           "impactdem bench bed, " + std::to_string(b.bed.state.size()) + " grains"));
  BedEngine e = engine_at_rest(b, scene, o, threads);
  e.advance(o.warmup);
  const std::int64_t builds0 = e.counters().builds;
  const double n = static_cast<double>(e.state().size());
  std::vector<double> times;
  for (int r = 0; r < std::max(1, o.repeats); ++r) {
    const auto t0 = Clock::now();
    e.advance(o.steps);
    times.push_back(seconds_since(t0));
    if (o.progress)
      std::fprintf(stderr, "impactdem bench: repeat %d: %lld steps in %.3f s = %.3e particle-steps/s\n", r + 1,
                   static_cast<long long>(o.steps), times.back(), n * o.steps / times.back());
  }
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  const BedObservables obs = observe(e.state(), e.list(), e.field(), scene.gravity, threads);
  const BedAssessment a = assess_bed(e, scene.gravity, scene.bed->radius, threads);
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);

  nlohmann::json j;
  j["grains"] = e.state().size();
  j["steps"] = o.steps;
  j["repeats"] = times.size();
  j["threads"] = threads;
  j["pair_kernel"] = e.pair_kernel().name;
  j["pair_kernel_isa"] = kernel_isa(e.pair_kernel().name);
  j["host_cpu"] = host_cpu();
  j["git_commit"] = git_describe();
  j["scene"] = o.scene.string();
  j["warmup_steps"] = o.warmup;
  j["time_step"] = e.config().dt;
  j["skin"] = e.config().skin;
  j["fill"] = o.fill;
  j["prep_growth_steps"] = o.prep_growth;
  j["prep_settle_steps"] = o.prep_settle;
  j["stacked_copies"] = b.copies;
  j["relax_steps"] = b.copies > 1 ? o.relax : 0;
  j["box"] = {b.bed.box.lx, b.bed.box.ly};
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
  j["bed_source"] = b.source;
  j["bed_prepared_now"] = b.prepared_now;
  j["bed_prepare_seconds"] = b.prepare_seconds;
  j["lammps_data"] = "bed.lammps.data";
  j["peer_command"] = "/work/shared/bench/peer-bench.sh " + out.file("bed.lammps.data").string() + " " +
                      std::to_string(o.steps) + " 2";
  j["build"] = build_identity();
  j["command_line"] = command_line;
  out.write_json("bench.json", j);
  std::printf("%.6e particle-steps/s (median of %zu; %lld grains, %lld steps, %d threads, %s kernel; %.0f B/particle, "
              "%.2f neighbours and %.2f contacts per particle)\n",
              n * o.steps / median, times.size(), static_cast<long long>(e.state().size()),
              static_cast<long long>(o.steps), threads, e.pair_kernel().name.c_str(), static_cast<double>(e.bytes()) / n,
              2.0 * e.list().pairs() / n, 2.0 * obs.contacts / n);
  return 0;
}

}  // namespace impactdem::bed
