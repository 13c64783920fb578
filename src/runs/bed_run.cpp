// `impactdem run BED_SCENE -o DIR`: the protocol loop of a bed scene —
// phases, samples, snapshots, checkpoints, progress, the final report.
// The engine (bed_engine.hpp) does the stepping; this file decides when
// to stop and look (docs/bed.md).
#include "runs/bed_run.hpp"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "bed/bed_observables.hpp"
#include "bed/bed_protocol.hpp"
#include "bed/bed_report.hpp"
#include "engine/bed_engine.hpp"
#include "checkpoint/checkpoint.hpp"
#include "io/output_dir.hpp"
#include "io/progress.hpp"
#include "io/vtk_writer.hpp"
#include "physics/closed_forms.hpp"
#include "guards/run_guards.hpp"
#include "physics/stability.hpp"
#include "io/exit_codes.hpp"
#include "runs/impact_run.hpp"
#include "runs/output_record.hpp"
#include "runs/settle_extension.hpp"
#include "runs/resume_note.hpp"
#include "runs/stop_signal.hpp"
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

std::int64_t next_multiple(std::int64_t step, std::int64_t every) { return (step / every + 1) * every; }

std::string vtk_name(std::int64_t step) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "vtk/bed_%09lld.vtp", static_cast<long long>(step));
  return buf;
}

void validate(const Scene& scene) {
  const BedSettings& b = *scene.bed;
  const std::string f = scene.path;
  if (b.lammps && scene.growth.steps != 0)
    throw SceneError(f + ": [growth] steps: a bed from_lammps is grown already; set 0 (it settles for [settle] steps)");
  if (!b.lammps && scene.growth.steps < 1)
    throw SceneError(f + ": [growth] steps: a bed needs at least 1 growth step");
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

// The run guards of a bed sample (docs/bed.md "Protocol"): finite
// energies, the overlap guard (guards/overlap_guard.hpp) and, under gravity,
// the energy guard against the reference taken when the phase began.
std::optional<RunFailure> check_bed_guards(const BedObservables& o, std::int64_t step, double t, const BedPhase& phase,
                                           const RunRecord& record, double grain_radius) {
  char buf[256];
  if (!std::isfinite(o.kinetic()) || !std::isfinite(o.potential)) {
    std::snprintf(buf, sizeof buf, "step %lld: the kinetic or potential energy is NaN/Inf", static_cast<long long>(step));
    return RunFailure{buf, t};
  }
  if (overlap_too_deep(o.max_overlap, grain_radius))
    return RunFailure{
        "step " + std::to_string(step) + ": an overlap " + overlap_past_grain_limit(o.max_overlap, grain_radius), t};
  if (phase.gravity && record.has_energy_reference) {
    const double e = o.kinetic() + o.potential + o.elastic;
    const EnergyGuard guard(record.energy_reference, std::abs(record.energy_reference));
    if (!guard.holds(e, kSettlingEnergyGrowthTolerance)) {
      std::snprintf(buf, sizeof buf,
                    "step %lld: energy grew from %.6g J to %.6g J during settling (tolerance %.0g of its scale): "
                    "unstable time step?",
                    static_cast<long long>(step), record.energy_reference, e, kSettlingEnergyGrowthTolerance);
      return RunFailure{buf, t};
    }
  }
  return std::nullopt;
}

// The engine configuration of the scene with the pair kernel the command line chose.
EngineConfig engine_config_for(const Scene& scene, int threads, const std::string& pair_kernel) {
  EngineConfig c = engine_config(scene, threads);
  c.pair_kernel = pair_kernel;
  return c;
}

// One bed run: its engine, its record (series rows, snapshots, energy
// reference: what a checkpoint carries) and the files it writes.
class BedRun {
 public:
  BedRun(const Scene& scene, const RunOptions& opt, const BedRunHooks& hooks)
      : scene_(scene), opt_(opt), hooks_(hooks), bed_(*scene.bed),
        threads_(resolve_threads(opt.threads)), config_(engine_config_for(scene, threads_, opt.pair_kernel)), dt_(config_.dt),
        phases_(bed_phases(bed_, scene.growth.steps, scene.settle.steps)), total_(phases_.back().end),
        hash_(scene_hash(scene.resolved_toml)), ck_path_(opt.out_dir / "checkpoint.bin"),
        sample_every_(scene.output.interval > 0.0
                          ? std::max<std::int64_t>(1, std::llround(scene.output.interval / dt_))
                          : 1),
        vtk_every_(scene.output.vtk_every), ck_every_(scene.output.checkpoint_every),
        // Chunks of ≈ 2·10⁷ particle-steps keep the progress line on time.
        chunk_(std::max<std::int64_t>(1, 20000000 / std::max<std::int64_t>(1, bed_.count))),
        progress_(total_, bed_.count, opt.progress) {}

  int run();

 private:
  void start_engine(std::optional<Checkpoint>& ck);
  void write_series();
  void checkpoint();
  void snapshot(std::int64_t step);
  bool sample(std::int64_t step, const BedPhase& phase);  // false: a guard stopped the run
  void begin_phase(std::int64_t step, const BedPhase& phase);
  // Steps through `phase` from `step`; false when the kill hook fired.
  bool run_phase(std::int64_t& step, const BedPhase& phase);
  int report(std::int64_t first_step, const std::optional<Checkpoint>& ck, double wall_seconds);
  int stopped(std::int64_t step) const;

  const Scene& scene_;
  const RunOptions& opt_;
  const BedRunHooks& hooks_;
  const BedSettings& bed_;
  const int threads_;
  const EngineConfig config_;
  const double dt_;
  const std::vector<BedPhase> phases_;
  const std::int64_t total_;
  const std::uint64_t hash_;
  const std::filesystem::path ck_path_;
  const std::int64_t sample_every_, vtk_every_, ck_every_, chunk_;
  std::optional<OutputDir> out_;
  std::unique_ptr<BedEngine> engine_;
  RunRecord record_;
  std::optional<RunFailure> failure_;
  int stopped_by_ = 0;  // the signal that stopped the run (runs/stop_signal.hpp), 0: none
  BuildMatch build_match_;  // of the checkpoint resumed (default: this build)
  std::optional<std::int64_t> last_checkpoint_;  // step of the last checkpoint written or resumed from
  std::optional<SettleExtension> extension_;     // resumed from a checkpoint of another settle.steps
  Progress progress_;
  RunClock clock_;
};

void BedRun::write_series() {
  std::string csv = series_header();
  for (const auto& r : record_.series_rows) csv += r;
  out_->write("series.csv", csv);
}

void BedRun::checkpoint() {
  // streamed from the engine's own arrays: no copy of the state
  static const std::string build = build_identity(), physics = physics_build_options(), no_phase;
  const ContactHistory history = engine_->history();
  write_checkpoint(ck_path_, CheckpointView{kBedKind, build, physics, hash_, scene_.path, engine_->field().box,
                                            total_, engine_->counters(), engine_->state(), history, record_,
                                            no_phase});
  last_checkpoint_ = engine_->counters().step;
  write_series();
}

void BedRun::snapshot(std::int64_t step) {
  const std::string name = vtk_name(step);
  write_vtp(out_->file(name), engine_->state(), contact_counts(engine_->state(), engine_->list()),
            static_cast<double>(step) * dt_);
  if (record_.snapshots.empty() || record_.snapshots.back().step < step)
    record_.snapshots.push_back({step, static_cast<double>(step) * dt_, name});
  out_->write("bed.pvd", pvd_document(record_.snapshots));
}

bool BedRun::sample(std::int64_t step, const BedPhase& phase) {
  const BedObservables o = observe(engine_->state(), engine_->list(), engine_->field(), scene_.gravity, threads_);
  const double t = static_cast<double>(step) * dt_;
  record_.series_rows.push_back(
      series_row(step, t, phase.name, o, engine_->state().radius.empty() ? 0.0 : engine_->state().radius[0]));
  failure_ = check_bed_guards(o, step, t, phase, record_, bed_.radius);
  return !failure_;
}

// At a phase's first step: the engine's phase start, the energy reference of
// a gravity phase, and the first row and snapshot of a fresh run.
void BedRun::begin_phase(std::int64_t step, const BedPhase& phase) {
  engine_->start_phase();
  if (phase.gravity) {
    const BedObservables o = observe(engine_->state(), engine_->list(), engine_->field(), scene_.gravity, threads_);
    record_.energy_reference = o.kinetic() + o.potential + o.elastic;
    record_.has_energy_reference = true;
  }
  if (step == 0) {
    if (!sample(0, phase)) return;
    if (vtk_every_ > 0) snapshot(0);
  }
}

bool BedRun::run_phase(std::int64_t& step, const BedPhase& phase) {
  progress_.update(step, static_cast<double>(step) * dt_, phase.name);
  while (step < phase.end) {
    std::int64_t next = std::min(phase.end, next_multiple(step, sample_every_));
    if (vtk_every_ > 0) next = std::min(next, next_multiple(step, vtk_every_));
    if (ck_every_ > 0) next = std::min(next, next_multiple(step, ck_every_));
    next = std::min(next, step + chunk_);
    if (hooks_.kill_after_step > step) next = std::min(next, hooks_.kill_after_step);
    engine_->advance(next - step);
    step = next;
    const bool at_end = step == phase.end;
    if ((step % sample_every_ == 0 || at_end) && !sample(step, phase)) break;
    if ((vtk_every_ > 0 && step % vtk_every_ == 0) || at_end) snapshot(step);
    const bool checkpointed = ck_every_ > 0 && step % ck_every_ == 0 && step != total_;
    if (checkpointed) checkpoint();
    progress_.update(step, static_cast<double>(step) * dt_, phase.name);
    if (hooks_.kill_after_step == step) return false;
    if (const int sig = stop_requested(); sig != 0 && step < total_) {
      if (!checkpointed) checkpoint();
      stopped_by_ = sig;
      return false;
    }
  }
  return true;
}

// The engine from the checkpoint being resumed, or from a random start.
void BedRun::start_engine(std::optional<Checkpoint>& ck) {
  if (ck) {
    engine_ = std::make_unique<BedEngine>(std::move(ck->state), config_);
    engine_->resume(ck->history, ck->counters);
    record_ = std::move(ck->record);
    last_checkpoint_ = ck->counters.step;
    if (opt_.progress)
      std::cerr << "impactdem: resuming " << out_->path().string() << " at step " << ck->counters.step << "/"
                << total_ << "\n";
  } else {
    engine_ = std::make_unique<BedEngine>(initial_bed(bed_), config_);
  }
}

// After a stop signal: the checkpoint of `step` is written; says so and
// where to resume from.
int BedRun::stopped(std::int64_t step) const {
  std::cerr << "impactdem: stopped by signal " << stopped_by_ << " after step " << step << ": checkpoint written to "
            << ck_path_.string() << "; `impactdem run … --resume` goes on from there\n";
  return exit_code_for_signal(stopped_by_);
}

int BedRun::run() {
  const StopSignals signals;  // SIGTERM, SIGINT: stop at a step boundary with a checkpoint
  const std::string note =
      check_bed_time_step(bed_, scene_.contact, scene_.law, scene_.integrator.dt, scene_.integrator.allow_unstable_dt);
  // Everything that can refuse does so before the directory is touched.
  std::optional<Checkpoint> ck;
  if (opt_.resume) {
    ck = read_checkpoint(ck_path_);
    // the same bed with another settle.steps continues (settle_extension.hpp)
    extension_ = settle_extension(*ck, scene_, hash_, total_);
    const std::uint64_t want = extension_ ? extension_->checkpoint_hash : hash_;
    build_match_ = check_compatible(*ck, ck_path_, {kBedKind, want, scene_.path, opt_.resume_any_build});
    if (extension_ && opt_.progress)
      std::cerr << "impactdem: settling the bed of settle.steps = " << extension_->settle_steps << " on to "
                << scene_.settle.steps << "\n";
    std::cerr << other_build_warning(build_match_, ck_path_);
  }
  clock_ = RunClock{};
  const auto process_start = Clock::now();
  out_.emplace(opt_.out_dir);
  // The summary of an earlier run here vouches for files this run is about
  // to replace: gone (durably) before the first of them, back at the end.
  remove_file_durably(out_->file("summary.json"));
  write_output_record(opt_.out_dir, output_record(kBedRun, scene_));
  create_directories_durably(out_->file("vtk"));
  if (!note.empty() && opt_.progress) std::cerr << "impactdem: " << note << "\n";
  start_engine(ck);
  const std::int64_t first_step = engine_->counters().step;

  try {
    std::int64_t step = engine_->counters().step;
    // a bed from_lammps taken as it is (no growth, no settling): its list,
    // forces and first sample all the same, for the report and the impact
    if (total_ == 0 && !ck) {
      enter_phase(*engine_, phases_.back(), bed_);
      begin_phase(0, phases_.back());
    }
    for (const BedPhase& phase : phases_) {
      if (phase.end == phase.begin || step >= phase.end) continue;
      enter_phase(*engine_, phase, bed_);
      if (step == phase.begin) begin_phase(step, phase);
      if (failure_) break;
      if (!run_phase(step, phase)) return stopped_by_ ? stopped(step) : kExitKilled;
      if (failure_) break;
    }
  } catch (const EngineError& e) {
    failure_ = RunFailure{e.what(), static_cast<double>(engine_->counters().step) * dt_};
  }
  return report(first_step, ck, std::chrono::duration<double>(Clock::now() - process_start).count());
}

// The final checkpoint (or, after a failure, the series) and the report
// files: profile.csv, bed_report.md, provenance.json, then summary.json.
int BedRun::report(std::int64_t first_step, const std::optional<Checkpoint>& ck, double wall_seconds) {
  const BedAssessment a = assess_bed(*engine_, scene_.gravity, bed_.radius, threads_);
  BedRunFacts facts;
  facts.grains = bed_.count;
  facts.steps = engine_->counters().step;
  facts.growth_steps = scene_.growth.steps;
  facts.settle_steps = scene_.settle.steps;
  facts.dt = dt_;
  if (scene_.law.model == ContactModel::paper) {
    const double m = engine_->state().mass.empty() ? 1.0 : engine_->state().mass[0];
    facts.dt_critical = stability_limit(scene_.contact, closed_form::effective_mass(m, m)).dt_critical;
  } else {
    facts.dt_critical = bed_stability_limit(bed_, scene_.contact, scene_.law).dt_critical;
  }
  facts.builds = engine_->counters().builds;
  facts.sorts = engine_->counters().sorts;
  facts.failure = failure_;
  if (!failure_) checkpoint();  // the final state: what export-lammps and later phases read
  else write_series();
  facts.wall_seconds = wall_seconds;
  facts.steps_this_process = facts.steps - first_step;
  out_->write("profile.csv", profile_csv(a.profile));
  out_->write("bed_report.md", report_markdown(a, facts));
  nlohmann::json prov = make_provenance(scene_, threads_, clock_, opt_.command_line);
  prov["resumed_from_step"] = ck ? nlohmann::json(ck->counters.step) : nlohmann::json(nullptr);
  prov["resumed_with_other_build"] = other_build_note(build_match_);
  prov["resumed_with_other_settle_steps"] =
      extension_ ? nlohmann::json(extension_->settle_steps) : nlohmann::json(nullptr);
  prov["pair_kernel"] = engine_->pair_kernel().name;
  out_->write_json("provenance.json", prov);
  // summary.json last: it is the completion marker of the files above, each
  // written durably before it.
  nlohmann::json summary = summary_json(a, facts);
  add_vouched_files(summary, opt_.out_dir, scene_);
  out_->write_json("summary.json", summary);
  std::cout << one_line_report(a) << "\n";
  if (failure_) {
    std::cerr << "impactdem: run stopped: " << failure_->message
              << "\nimpactdem: " << resume_note(ck_every_, last_checkpoint_, ck_path_) << "\n";
    return kExitRunStopped;
  }
  if (!a.at_rest)
    std::cerr << "impactdem: the bed is NOT at rest after settling (KE/PE = " << a.kinetic_to_potential << " > "
              << rest_ratio_text() << "); see bed_report.md\n";
  return kExitOk;
}

}  // namespace

int resolve_threads(int requested) { return requested > 0 ? requested : omp_get_num_procs(); }

int run_bed(const Scene& scene, const RunOptions& opt, const BedRunHooks& hooks) {
  validate(scene);  // before BedRun reads [bed] and the phases
  return BedRun(scene, opt, hooks).run();
}

}  // namespace bed
}  // namespace impactdem
