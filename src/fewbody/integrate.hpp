#pragma once
// The few-particle integrators behind one call. Both use the contact
// evaluators of physics/ — one source of truth for the force law.
#include "fewbody/system.hpp"
#include "physics/stability.hpp"
#include "scene/scene.hpp"
#include "schemes/scheme.hpp"

namespace impactdem {

struct IntegrateOptions {
  double duration = 0.0;          // simulated time [s]
  double output_interval = 1e-5;  // between samples [s]; 0 = every step (Verlet) / every internal step (ARKODE)
  bool record_samples = true;     // false: only the first and last sample (validation sweeps)
  bool energy_guard = true;       // stop a dissipative scene whose energy grows (fixed-step and ARKODE;
                                  // off: the integrator study, which records what the scheme does)
};

// Fixed-step velocity Verlet (translation + rotation), Δt = settings.dt.
// Refuses an unstable Δt (StabilityError) unless settings.allow_unstable_dt.
FewBodyResult integrate_verlet(const FewBodySystem& sys, const FewBodyState& initial,
                               const IntegratorSettings& settings, const IntegrateOptions& options);

// ARKODE adaptive reference with event location at every non-smooth switch.
FewBodyResult integrate_arkode(const FewBodySystem& sys, const FewBodyState& initial,
                               const IntegratorSettings& settings, const IntegrateOptions& options);

// Any other fixed-step scheme of src/schemes/ (docs/integrators.md), Δt = settings.dt.
// Refuses a Δt above the scheme's own limit (StabilityError) unless settings.allow_unstable_dt.
FewBodyResult integrate_fixed_step(const FewBodySystem& sys, const FewBodyState& initial,
                                   const IntegratorSettings& settings, const IntegrateOptions& options);

// The same with a scheme object (the study's variants): no Δt check.
FewBodyResult integrate_with_scheme(const FewBodySystem& sys, const FewBodyState& initial,
                                    std::unique_ptr<schemes::Scheme> scheme, const IntegratorSettings& settings,
                                    const IntegrateOptions& options);

inline FewBodyResult integrate(const FewBodySystem& sys, const FewBodyState& initial,
                               const IntegratorSettings& settings, const IntegrateOptions& options) {
  if (settings.method == IntegratorMethod::arkode) return integrate_arkode(sys, initial, settings, options);
  if (settings.method == IntegratorMethod::verlet) return integrate_verlet(sys, initial, settings, options);
  return integrate_fixed_step(sys, initial, settings, options);
}

// Throws StabilityError naming Δt_crit and a safe Δt when settings.dt is
// above the limit and the override is off: velocity Verlet's 2/ω_max for
// verlet (check_time_step), the running scheme's K_crit/ω_max for the other
// fixed-step schemes (check_scheme_time_step; both do nothing for arkode's).
void check_time_step(const FewBodySystem& sys, const IntegratorSettings& settings);
void check_scheme_time_step(const FewBodySystem& sys, const IntegratorSettings& settings);

}  // namespace impactdem
