// `impactdem run BED_SCENE -o DIR`: the protocol loop of a bed scene —
// phases, samples, snapshots, checkpoints, progress, the final report.
// The engine (bed_engine.hpp) does the stepping; this file decides when
// to stop and look.
#include "runs/bed_run.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "engine/bed_engine.hpp"
#include "bed/bed_observables.hpp"
#include "bed/bed_protocol.hpp"
#include "bed/bed_report.hpp"
#include "output/checkpoint.hpp"
#include "runs/impact_run.hpp"
#include "output/progress.hpp"
#include "output/vtk_writer.hpp"
#include "output/output_dir.hpp"
#include "physics/closed_forms.hpp"
#include "physics/stability.hpp"
#include "scene/scene_error.hpp"

namespace impactdem {

// A scene with an impact phase prepares its bed in DIR/bed (or reuses it),
// then runs the impact into DIR (impact_run.hpp).
int run_bed_scene(const Scene& scene, const RunOptions& options) {
  if (scene.projectile && scene.impact.steps > 0) return run_bed_and_impact(scene, options);
  return bed::run_bed(scene, options, {});
}

namespace bed {
namespace {

using Clock = std::chrono::steady_clock;

// Overlap guard (SPEC §3): ξ_n beyond this fraction of the grain radius stops
// the run — the linear law means nothing that deep.
constexpr double kMaxOverlapFraction = 0.5;
// Energy guard in settling: E = KE + PE + elastic may not rise above its
// value at the start of settling by more than 1% of that energy's scale.
constexpr double kEnergyGrowthTolerance = 1e-2;

std::int64_t next_multiple(std::int64_t step, std::int64_t every) { return (step / every + 1) * every; }

std::string vtk_name(std::int64_t step) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "vtk/bed_%09lld.vtp", static_cast<long long>(step));
  return buf;
}

void validate(const Scene& scene) {
  const BedSettings& b = *scene.bed;
  const std::string f = scene.path;
  if (scene.growth.steps < 1) throw SceneError(f + ": [growth] steps: a bed needs at least 1 growth step");
  // (impact scenes come here with [projectile] removed: prepare_bed)
  if (scene.impact.steps > 0 || scene.projectile)
    throw SceneError(f + ": [projectile]/[impact]: an impact needs both [projectile] and [impact] steps > 0; "
                         "remove both to prepare the bed only");
  if (scene.integrator.method != IntegratorMethod::verlet)
    throw SceneError(f + ": [integrator] method: bed scenes run with \"verlet\" only");
  const double cutoff = 2.0 * b.radius + b.skin;
  if (!(2.0 * cutoff < b.size.x() && 2.0 * cutoff < b.size.y()))
    throw SceneError(f + ": [bed] size: Lx and Ly must exceed 2 (2 radius + skin) = " + std::to_string(2 * cutoff) +
                     " m for the periodic neighbour search");
  if (!(b.size.z() > 2.0 * b.radius)) throw SceneError(f + ": [bed] size: H must exceed the grain diameter");
  if (b.count > 2000000000) throw SceneError(f + ": [bed] count: at most 2e9 grains");
}

}  // namespace

int resolve_threads(int requested) { return requested > 0 ? requested : omp_get_num_procs(); }

int run_bed(const Scene& scene, const RunOptions& opt, const BedRunHooks& hooks) {
  validate(scene);
  const BedSettings& bed = *scene.bed;
  const std::string note =
      check_bed_time_step(bed, scene.contact, scene.integrator.dt, scene.integrator.allow_unstable_dt);
  const int threads = resolve_threads(opt.threads);
  EngineConfig config = engine_config(scene, threads);
  config.pair_kernel = opt.pair_kernel;
  const double dt = config.dt;
  const std::vector<BedPhase> phases = bed_phases(bed, scene.growth.steps, scene.settle.steps);
  const std::int64_t total = phases.back().end;
  const std::uint64_t hash = scene_hash(scene.resolved_toml);
  const std::filesystem::path ck_path = opt.out_dir / "checkpoint.bin";

  // Everything that can refuse does so before the directory is touched.
  std::optional<Checkpoint> ck;
  if (opt.resume) {
    ck = read_checkpoint(ck_path);
    check_compatible(*ck, ck_path, hash, scene.path);
  }
  RunClock clock;
  const auto session_start = Clock::now();
  OutputDir out(opt.out_dir);
  std::filesystem::create_directories(out.file("vtk"));
  if (!note.empty() && opt.progress) std::cerr << "impactdem: " << note << "\n";

  RunRecord record;
  std::unique_ptr<BedEngine> engine;
  if (ck) {
    engine = std::make_unique<BedEngine>(std::move(ck->state), config);
    engine->resume(ck->history, ck->counters);
    record = std::move(ck->record);
    if (opt.progress)
      std::cerr << "impactdem: resuming " << out.path().string() << " at step " << ck->counters.step << "/" << total
                << "\n";
  } else {
    engine = std::make_unique<BedEngine>(random_bed(bed), config);
  }
  const std::int64_t first_step = engine->counters().step;
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - session_start).count(); };

  const std::int64_t sample_every =
      scene.output.interval > 0.0 ? std::max<std::int64_t>(1, std::llround(scene.output.interval / dt)) : 1;
  const std::int64_t vtk_every = scene.output.vtk_every;
  const std::int64_t ck_every = scene.output.checkpoint_every;
  // Chunks of ≈ 2·10⁷ particle-steps keep the progress line on time.
  const std::int64_t chunk = std::max<std::int64_t>(1, 20000000 / std::max<std::int64_t>(1, bed.count));
  Progress progress(total, bed.count, opt.progress);
  std::optional<std::string> failure;
  std::string phase_name = phases.front().name;

  auto write_series = [&] {
    std::string csv = series_header();
    for (const auto& r : record.series_rows) csv += r;
    out.write("series.csv", csv);
  };
  const std::string build = build_identity();
  auto checkpoint = [&] {
    // streamed from the engine's own arrays: no copy of the state
    const ContactHistory history = engine->history();
    write_checkpoint(ck_path, CheckpointView{build, hash, scene.path, engine->field().box, total, engine->counters(),
                                             engine->state(), history, record});
    write_series();
  };
  auto snapshot = [&](std::int64_t step) {
    const std::string name = vtk_name(step);
    write_vtp(out.file(name), engine->state(), contact_counts(engine->state(), engine->list()),
              static_cast<double>(step) * dt);
    if (record.snapshots.empty() || record.snapshots.back().step < step)
      record.snapshots.push_back({step, static_cast<double>(step) * dt, name});
    out.write("bed.pvd", pvd_document(record.snapshots));
  };
  // A sample: one series row, and the run guards (SPEC §3).
  auto sample = [&](std::int64_t step, const BedPhase& phase) -> bool {
    const BedObservables o = observe(engine->state(), engine->list(), engine->field(), scene.gravity, threads);
    record.series_rows.push_back(
        series_row(step, static_cast<double>(step) * dt, phase.name, o, engine->state().radius.empty() ? 0.0 : engine->state().radius[0]));
    char buf[256];
    if (!std::isfinite(o.kinetic()) || !std::isfinite(o.potential)) {
      std::snprintf(buf, sizeof buf, "step %lld: the kinetic or potential energy is NaN/Inf", static_cast<long long>(step));
      failure = buf;
    } else if (o.max_overlap > kMaxOverlapFraction * bed.radius) {
      std::snprintf(buf, sizeof buf, "step %lld: an overlap of %.3g m exceeds %.2g of the grain radius (%.3g m)",
                    static_cast<long long>(step), o.max_overlap, kMaxOverlapFraction, bed.radius);
      failure = buf;
    } else if (phase.gravity && record.has_energy_reference) {
      const double e = o.kinetic() + o.potential + o.elastic;
      const double scale = std::abs(record.energy_reference);
      if (e - record.energy_reference > kEnergyGrowthTolerance * scale) {
        std::snprintf(buf, sizeof buf,
                      "step %lld: energy grew from %.6g J to %.6g J during settling (tolerance %.0g of its scale): "
                      "unstable time step?",
                      static_cast<long long>(step), record.energy_reference, e, kEnergyGrowthTolerance);
        failure = buf;
      }
    }
    return !failure;
  };

  try {
    std::int64_t step = engine->counters().step;
    for (const BedPhase& phase : phases) {
      if (phase.end == phase.begin || step >= phase.end) continue;
      phase_name = phase.name;
      enter_phase(*engine, phase, bed);
      if (step == phase.begin) {
        engine->start_phase();
        if (phase.gravity) {
          const BedObservables o = observe(engine->state(), engine->list(), engine->field(), scene.gravity, threads);
          record.energy_reference = o.kinetic() + o.potential + o.elastic;
          record.has_energy_reference = true;
        }
        if (step == 0) {
          if (!sample(0, phase)) break;
          if (vtk_every > 0) snapshot(0);
        }
      }
      progress.update(step, static_cast<double>(step) * dt, phase.name);
      while (step < phase.end) {
        std::int64_t next = std::min(phase.end, next_multiple(step, sample_every));
        if (vtk_every > 0) next = std::min(next, next_multiple(step, vtk_every));
        if (ck_every > 0) next = std::min(next, next_multiple(step, ck_every));
        next = std::min(next, step + chunk);
        if (hooks.kill_after_step > step) next = std::min(next, hooks.kill_after_step);
        engine->advance(next - step);
        step = next;
        const bool at_end = step == phase.end;
        if ((step % sample_every == 0 || at_end) && !sample(step, phase)) break;
        if ((vtk_every > 0 && step % vtk_every == 0) || at_end) snapshot(step);
        if (ck_every > 0 && step % ck_every == 0 && step != total) checkpoint();
        progress.update(step, static_cast<double>(step) * dt, phase.name);
        if (hooks.kill_after_step == step) return kKilledExitCode;
      }
      if (failure) break;
    }
  } catch (const EngineError& e) {
    failure = e.what();
  }

  // The report.
  const BedAssessment a = assess_bed(*engine, scene.gravity, bed.radius, threads);
  BedRunFacts facts;
  facts.grains = bed.count;
  facts.steps = engine->counters().step;
  facts.growth_steps = scene.growth.steps;
  facts.settle_steps = scene.settle.steps;
  facts.dt = dt;
  {
    const double m = engine->state().mass.empty() ? 1.0 : engine->state().mass[0];
    facts.dt_critical = stability_limit(scene.contact, closed_form::effective_mass(m, m)).dt_critical;
  }
  facts.builds = engine->counters().builds;
  facts.sorts = engine->counters().sorts;
  facts.failure = failure;
  if (!failure) checkpoint();  // the final state: what export-lammps and later phases read
  else write_series();
  facts.wall_seconds = elapsed();
  facts.session_steps = facts.steps - first_step;
  out.write("profile.csv", profile_csv(a.profile));
  out.write("bed_report.md", report_markdown(a, facts));
  out.write_json("summary.json", summary_json(a, facts));
  nlohmann::json prov = make_provenance(scene, threads, clock, opt.command_line);
  prov["resumed_from_step"] = ck ? nlohmann::json(ck->counters.step) : nlohmann::json(nullptr);
  prov["pair_kernel"] = engine->pair_kernel().name;
  out.write_json("provenance.json", prov);
  std::cout << one_line_report(a) << "\n";
  if (failure) {
    std::cerr << "impactdem: run stopped: " << *failure
              << "\nimpactdem: the last good state is the last checkpoint in " << ck_path.string() << "\n";
    return 3;
  }
  if (!a.at_rest)
    std::cerr << "impactdem: the bed is NOT at rest after settling (KE/PE = " << a.kinetic_to_potential
              << " > 1e-6); see bed_report.md\n";
  return 0;
}

}  // namespace bed
}  // namespace impactdem
