#pragma once
// The two few-particle integrators behind one call. Both use the contact
// evaluators of physics/ — one source of truth for the force law.
#include "fewbody/system.hpp"
#include "physics/stability.hpp"
#include "scene/scene.hpp"

namespace impactdem {

struct IntegrateOptions {
  double duration = 0.0;          // simulated time [s]
  double output_interval = 1e-5;  // between samples [s]; 0 = every step (Verlet) / every internal step (ARKODE)
  bool record_samples = true;     // false: only the first and last sample (validation sweeps)
};

// Fixed-step velocity Verlet (translation + rotation), Δt = settings.dt.
// Refuses an unstable Δt (StabilityError) unless settings.allow_unstable_dt.
FewBodyResult integrate_verlet(const FewBodySystem& sys, const FewBodyState& initial,
                               const IntegratorSettings& settings, const IntegrateOptions& options);

// ARKODE adaptive reference with event location at every non-smooth switch.
FewBodyResult integrate_arkode(const FewBodySystem& sys, const FewBodyState& initial,
                               const IntegratorSettings& settings, const IntegrateOptions& options);

inline FewBodyResult integrate(const FewBodySystem& sys, const FewBodyState& initial,
                               const IntegratorSettings& settings, const IntegrateOptions& options) {
  return settings.method == IntegratorMethod::arkode ? integrate_arkode(sys, initial, settings, options)
                                                     : integrate_verlet(sys, initial, settings, options);
}

// Throws StabilityError naming Δt_crit and a safe Δt when settings.dt is
// above the limit and the override is off.
void check_time_step(const FewBodySystem& sys, const IntegratorSettings& settings);

}  // namespace impactdem
