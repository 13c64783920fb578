#pragma once
// The bed engine: owns the state, the cell grid and the neighbour list, and
// fixes the order of a step in one place (advance()):
//
//   1. v += Δt/2 F/m, ω += Δt/2 τ/I; x += Δt v      (radius set if growing)
//   2. if max |x − x_ref| > skin/2: rebuild (wrap, sort every k-th, list,
//      history carried by ids)
//   3. the pair pass from x(t+Δt) and the half-step v, ω (every list slot;
//      springs advanced by v_s Δt inside evaluate_contact, pair_forces.hpp);
//      then the projectile (impact phase, projectile.hpp) adds its forces
//      and reactions, serially
//   4. per particle: F, τ summed (walls, then its slots), then
//      v += Δt/2 F/m, ω += Δt/2 τ/I
//
// Step 4 and step 1 of the next step run in one pass unless a sample falls
// between.
//
// Guards at every step (docs/bed.md "Protocol"): after step 1 the
// positions must be finite, and after step 3 no overlap — grain–grain,
// grain–floor, grain–lid, projectile–grain — may exceed kMaxOverlapFraction
// (guards/overlap_guard.hpp) of the grain radius; otherwise advance() throws
// EngineError naming the step. The extremes come from the passes that
// already touch the data (a max per W slots in the pair kernel, a min and a
// max of z per grain in the drift), so the guard costs a few instructions
// per grain-step (docs/performance.md, "Per-step guards").
// Everything is a pure function of the state and the list, so results are
// bitwise independent of the thread count.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "engine/bed_state.hpp"
#include "engine/cell_grid.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/pair_forces.hpp"
#include "engine/pair_kernel.hpp"
#include "engine/projectile.hpp"
#include "engine/team_balance.hpp"
#include "engine/verlet_step.hpp"

namespace impactdem::bed {

class EngineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct EngineConfig {
  ForceField field;
  double dt = 5e-6;          // [s]
  double skin = 0.2e-3;      // Verlet-list skin [m]
  double max_radius = 1e-3;  // largest radius any grain reaches: cutoff = 2 R_max + skin
  int threads = 1;
  int sort_every = 1;        // spatial sort every k-th list build; 0 = never
  // The pair kernel (engine/pair_kernel.hpp): "auto" or a kernel name,
  // instantiated for the law field.law.model. Every kernel gives the same
  // bits; this only chooses the speed.
  std::string pair_kernel = "auto";
};

// Growth: for steps first < s ≤ first + steps, every radius is
//   R(s) = R_target · (s − first)/steps       (linear, R = R_target at the end)
// (radius_at: kRadiiUnchanged for the other steps)
struct GrowthSchedule {
  bool active = false;
  std::int64_t first = 0;
  std::int64_t steps = 0;
  double target = 0.0;
  double radius_at(std::int64_t s) const {
    if (!active || s <= first || s > first + steps) return kRadiiUnchanged;
    return target * (static_cast<double>(s - first) / static_cast<double>(steps));
  }
};

struct EngineCounters {
  std::int64_t step = 0;      // completed steps
  std::int64_t builds = 0;    // neighbour-list builds so far
  std::int64_t sorts = 0;     // spatial sorts so far
};

struct DriftResult;  // engine/verlet_step.hpp

class BedEngine {
 public:
  BedEngine(BedState state, const EngineConfig& config);

  // Start of a phase: rebuild the list and evaluate forces with Δt = 0 for
  // the springs (the project's "initial forces").
  void start_phase();
  // Resume: the list is rebuilt from the stored x_ref (no wrap, no sort —
  // exactly the list the interrupted run had) and the history reattached.
  void resume(const ContactHistory& history, const EngineCounters& counters);

  void advance(std::int64_t steps);

  void set_field(const ForceField& field) { config_.field = field; }
  const ForceField& field() const { return config_.field; }
  void set_growth(const GrowthSchedule& g) { growth_ = g; }
  void set_threads(int threads) { config_.threads = threads; }
  // The impact phase's projectile (owned by the caller; nullptr: none). It
  // joins every step: kicks and drift with the grains, its candidates
  // rebuilt with the list, its forces after the grains' pass.
  void set_projectile(Projectile* p) { projectile_ = p; }
  void force_rebuild() { force_rebuild_ = true; }  // at the next step (tests)
  void rebuild_now() { rebuild(true); }            // wrap, sort if due, list, history

  const BedState& state() const { return state_; }
  BedState& mutable_state() { return state_; }
  const NeighborList& list() const { return list_; }
  const CellGrid& grid() const { return grid_; }
  const EngineConfig& config() const { return config_; }
  const EngineCounters& counters() const { return counters_; }
  const PairKernelInfo& pair_kernel() const { return kernel_; }  // the one config().pair_kernel chose
  double cutoff() const { return 2.0 * config_.max_radius + config_.skin; }
  ContactHistory history() const { return list_.history(state_.id); }
  std::size_t bytes() const { return state_.bytes() + grid_.bytes() + list_.bytes() + pair_forces_.bytes(); }

 private:
  // The deepest overlaps of a pair pass [m].
  struct PassOverlaps {
    double grains = 0.0;      // grain–grain
    double projectile = 0.0;  // projectile–grain
  };
  void rebuild(bool wrap_and_sort);
  PassOverlaps pair_pass(double dt_spring);
  // The largest floor (or lid) overlap of any grain [m], by a pass over them.
  double deepest_wall_overlap(bool floor) const;
  // Throws EngineError when an overlap of step `step` is past the guard.
  void check_overlaps(std::int64_t step, const DriftResult& drift, const PassOverlaps& pass) const;

  BedState state_;
  EngineConfig config_;
  PairKernelInfo kernel_;
  GrowthSchedule growth_;
  EngineCounters counters_;
  CellGrid grid_;
  NeighborList list_;
  PairForces pair_forces_;
  TeamBalance balance_;  // the fused pass's split of the particles (team_balance.hpp)
  bool force_rebuild_ = false;
  Projectile* projectile_ = nullptr;
};

}  // namespace impactdem::bed
