#pragma once
// The run loop of every fixed-step few-body integrator: velocity Verlet
// (verlet_integrator.cpp) and the schemes of src/schemes/
// (fixed_step_integrator.cpp). The loop owns what they share — contact
// episodes from the sign of ξ_n after every step (fewbody/contact_tracker.hpp),
// samples at the output interval, the run guards (non-finite state, the
// overlap guard against the smallest radius of the scene, the energy guard
// of a dissipative scene; guards/run_guards.hpp) and the roll-back to the
// last good step when one trips; a FixedStepper is the part that varies:
// the state and how one step advances it.
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "fewbody/integrate.hpp"
#include "physics/contact_kinematics.hpp"

namespace impactdem {

class FixedStepper {
 public:
  virtual ~FixedStepper() = default;
  // The name a stop message starts with ("Verlet stopped at …").
  virtual std::string_view name() const = 0;
  // Exact (to rounding) under a constant force: only then is the energy
  // guard's contact-free part checked.
  virtual bool exact_free_flight() const = 0;
  // Before the first step, at the initial state (forces, a history).
  virtual void start(double dt) = 0;
  virtual void step(double dt) = 0;
  // The candidate contacts: every pair, then every particle–wall combination.
  virtual std::size_t candidate_count() const = 0;
  virtual ContactId candidate(std::size_t c) const = 0;
  virtual ContactKinematics kinematics(std::size_t c) const = 0;
  virtual bool finite() const = 0;
  // The particles now, and the contacts' non-empty histories (for mechanical_energy()).
  virtual const FewBodyState& state() = 0;
  virtual ContactHistories histories() const = 0;
  // Keep the state as the last good one / go back to it after a guard tripped.
  virtual void keep_as_good() = 0;
  virtual void restore_good() = 0;
  // Force evaluations after `steps` steps, the start's included.
  virtual std::int64_t force_evals(std::int64_t steps) const = 0;
};

// Runs `stepper` from `initial` (its state at the start) for
// options.duration at Δt = dt.
FewBodyResult run_fixed_steps(const FewBodySystem& sys, const FewBodyState& initial, FixedStepper& stepper, double dt,
                              const IntegrateOptions& options);

}  // namespace impactdem
