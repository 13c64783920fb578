#include "engine/bed_engine.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "engine/fused_pass.hpp"
#include "engine/verlet_step.hpp"
#include "guards/overlap_guard.hpp"
#include "physics/contact_laws.hpp"

namespace impactdem::bed {

BedEngine::BedEngine(BedState state, const EngineConfig& config)
    : state_(std::move(state)), config_(config),
      kernel_(resolve_pair_kernel(config.pair_kernel, config.field.law.model)) {
  if (config_.threads < 1) config_.threads = 1;
  // a law's plastic state ξ_m per contact, where it keeps one (zero: no contact)
  const bool plastic = law_keeps_max_overlap(config_.field.law);
  list_.keeps_max_overlap = plastic;
  for (auto* a : {&state_.floor_max_overlap, &state_.lid_max_overlap}) {
    if (!plastic) a->clear();
    else if (a->size() != static_cast<std::size_t>(state_.size())) a->assign(state_.size(), 0.0);
  }
  state_.set_time_step(config_.dt);
  state_.update_index_of_id();
  state_.prefer_huge_pages();
}

void BedEngine::rebuild(bool wrap_and_sort) {
  const int nt = config_.threads;
  // The history leaves the slots (keyed by ids) before anything moves.
  const ContactHistory history = list_.history(state_.id);
  const Index n = state_.size();
  if (wrap_and_sort) {
    // x into [0, L) in x and y (the list and the minimum image assume it)
#pragma omp parallel for schedule(static) num_threads(nt)
    for (Index i = 0; i < n; ++i) config_.field.box.wrap(state_.x[i]);
  }
  grid_.build(state_.x, config_.field.box, cutoff());
  if (wrap_and_sort && config_.sort_every > 0 && counters_.builds % config_.sort_every == 0) {
    // Spatial sort: particles in cell order (a stable counting sort), so a
    // particle's neighbours sit close to it in memory.
    state_.permute(grid_.members(), nt);
    grid_.build(state_.x, config_.field.box, cutoff());
    ++counters_.sorts;
  }
  list_.build(state_.x, state_.id, grid_, config_.field.box, cutoff(), nt);
  const std::size_t lost = list_.restore(history, state_.id, nt);
  if (lost > 0)
    throw EngineError("step " + std::to_string(counters_.step) + ": " + std::to_string(lost) +
                      " touching pairs fell outside the neighbour cutoff — particles moved more "
                      "than the skin in one step (explosion or far too large a time step)");
  state_.x_ref = state_.x;
  // the projectile's partners: grains within R_p + R_max + skin
  if (projectile_) build_projectile_candidates(*projectile_, state_, config_.field.box, config_.max_radius + config_.skin);
  ++counters_.builds;
  force_rebuild_ = false;
}

BedEngine::PassOverlaps BedEngine::pair_pass(double dt_spring) {
  PassOverlaps o;
  o.grains = evaluate_pairs(state_, list_, config_.field, dt_spring, kernel_.run, pair_forces_, config_.threads);
  // serially, before the grains' sums: a fixed order for the reactions
  if (projectile_) o.projectile = add_projectile_forces(*projectile_, state_, config_.field, dt_spring);
  return o;
}

double BedEngine::deepest_wall_overlap(bool floor) const {
  const Index n = state_.size();
  const double h = config_.field.box.height;
  double deepest = 0.0;
#pragma omp parallel for schedule(static) num_threads(config_.threads) reduction(max : deepest)
  for (Index i = 0; i < n; ++i) {
    const double z = state_.x[i].z(), r = state_.radius[i];
    deepest = std::max(deepest, floor ? r - z : z + r - h);
  }
  return deepest;
}

void BedEngine::check_overlaps(std::int64_t step, const DriftResult& drift, const PassOverlaps& pass) const {
  // ξ_floor = R_i − z_i (floor at z = 0), ξ_lid = z_i + R_i − H; the limit
  // is the sample guard's: overlap_limit(R), R the grain radius
  // (bed_run.cpp). The drift's extremes bound them (R_i ≤ R): ξ_floor ≤
  // R − z_min, ξ_lid ≤ z_max + R − H; only when a bound passes the limit is
  // the exact value scanned — in settling and impact never (the lowest grain
  // rests at z ≈ R), in growth while grains still sit below R/2.
  const double limit = overlap_limit(config_.max_radius);
  const ForceField& f = config_.field;
  const double r = config_.max_radius, h = f.box.height;
  const bool floor_may = f.floor_on && r - drift.lowest > limit, lid_may = f.lid_on && drift.highest + r - h > limit;
  const std::pair<const char*, double> overlaps[] = {
      {"grain-grain", pass.grains},
      {"grain-floor", floor_may ? deepest_wall_overlap(true) : 0.0},
      {"grain-lid", lid_may ? deepest_wall_overlap(false) : 0.0},
      {"projectile-grain", pass.projectile},
  };
  for (const auto& [kind, xi] : overlaps) {
    if (xi <= limit) continue;
    throw EngineError("step " + std::to_string(step) + ": a " + kind + " overlap " +
                      overlap_past_grain_limit(xi, config_.max_radius));
  }
}

void BedEngine::start_phase() {
  rebuild(true);
  reset_forces(state_, config_.field, config_.threads);
  pair_pass(0.0);
  add_pair_forces(ParticleForceSum(state_, list_, pair_forces_, config_.field, 0.0), state_.size(), config_.threads);
}

void BedEngine::resume(const ContactHistory& history, const EngineCounters& counters) {
  counters_ = counters;
  grid_.build(state_.x_ref, config_.field.box, cutoff());
  list_.build(state_.x_ref, state_.id, grid_, config_.field.box, cutoff(), config_.threads);
  const std::size_t lost = list_.restore(history, state_.id, config_.threads);
  if (lost > 0)
    throw EngineError("checkpoint: " + std::to_string(lost) +
                      " stored contacts have no pair in the rebuilt neighbour list (corrupt checkpoint)");
  if (projectile_) build_projectile_candidates(*projectile_, state_, config_.field.box, config_.max_radius + config_.skin);
}

void BedEngine::advance(std::int64_t steps) {
  if (steps <= 0) return;
  const int nt = config_.threads;
  const double dt = config_.dt;
  const double limit2 = 0.25 * config_.skin * config_.skin;  // (skin/2)²
  const ForceField& field = config_.field;
  // the projectile's opening kick and drift, with the grains'
  auto projectile_drift = [&](DriftResult& d) {
    if (!projectile_) return;
    kick_projectile(*projectile_, dt);
    const double p2 = drift_projectile(*projectile_, dt);
    d.max_displacement2 = std::max(d.max_displacement2, p2);
    d.finite = d.finite && std::isfinite(p2);
  };
  DriftResult drift = kick_and_drift(state_, field, dt, growth_.radius_at(counters_.step + 1), nt);
  projectile_drift(drift);
  for (std::int64_t k = 0; k < steps; ++k) {
    const std::int64_t s = counters_.step + 1;  // the step being completed
    if (!drift.finite)
      throw EngineError("step " + std::to_string(s) + ": a position became NaN or infinite");
    if (force_rebuild_ || drift.max_displacement2 > limit2) rebuild(true);
    // the walls before the sweep moves the grains, the pairs after it: both
    // guards name step s, whose positions they measure
    check_overlaps(s, drift, PassOverlaps{});
    PassOverlaps pass;
    // the projectile first: it reads only the state, and its reactions
    // reach F before the pair sums, as in pair_pass()
    if (projectile_) pass.projectile = add_projectile_forces(*projectile_, state_, field, dt);
    // the pair pass and the particles' finish (force sum, kicks, drift) in one sweep (fused_pass.hpp)
    const bool last = k + 1 == steps;
    const ParticleFinish finish =
        last ? ParticleFinish::kick_only() : ParticleFinish::kicks_and_drift(dt, growth_.radius_at(s + 1));
    const FusedResult r = fused_pass(
        state_, list_, field, pair_forces_,
        {.kernel = kernel_.run, .dt_spring = dt, .finish = finish, .threads = nt, .balance = &balance_});
    pass.grains = r.deepest_overlap;
    check_overlaps(s, DriftResult{}, pass);
    if (projectile_) kick_projectile(*projectile_, dt);  // closing kick of step s
    if (!last) {
      drift = r.drift;
      projectile_drift(drift);
    }
    counters_.step = s;
  }
}

}  // namespace impactdem::bed
