#pragma once
// Measured stability limits K_crit = ω Δt of the fixed-step schemes
// (docs/integrators.md §4), by bisection on bounded amplitude:
//   undamped:  x'' = −ω² x
//   damped:    x'' = −ω+² x (1 + γ s)/(1 + γ),  s = sgn(x ẋ)   (the hysteretic
//              normal law, with tension allowed so the contact never opens;
//              γ = 0.6 of Table 1, K in units of the stiff branch ω+)
// A run of 1000 periods of ω (ω+) from x = 0, ẋ = ω is "bounded" when it stays
// finite and its largest |x| over the last 10 periods is at most twice that
// over the first 10 (a stable scheme's amplitude is constant or decays; an
// unstable one grows geometrically, by orders of magnitude over the run).
// K_crit is the first K, going up from 0.05 in steps of 0.05 and then by
// bisection to 1e-4 relative, where a run is not bounded.
#include "scene/scene.hpp"

namespace impactdem {

struct StabilityScan {
  double k_critical;  // largest bounded K found (0 when even K = 0.05 grows)
  int bisections;
};

bool bounded_at(IntegratorMethod method, double k, double gamma);
StabilityScan measure_k_critical(IntegratorMethod method, double gamma);

}  // namespace impactdem
