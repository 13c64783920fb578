#pragma once
// When a run must stop because the model no longer holds, and how the stop is carried (docs/model.md "Validity").
#include <optional>
#include <string>

namespace impactdem {

// Overlap guard: a run stops when an overlap ξ_n exceeds this fraction of the
// (smaller) radius of its contact: the linear law means nothing that deep.
// Used by the few-body integrators (Verlet, ARKODE) and the bed and impact runs.
inline constexpr double kMaxOverlapFraction = 0.5;

// Why a run stopped early (NaN/Inf, overlap too deep, energy growth, an
// engine error): the message names the quantity and its limit; t is the
// simulated time of the last good state [s]. Runs carry a stop as
// std::optional<RunFailure> (empty: the run finished).
struct RunFailure {
  std::string message;
  double t = 0.0;
};

}  // namespace impactdem
