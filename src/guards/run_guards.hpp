#pragma once
// When a run must stop because the model no longer holds, and how the stop
// is carried (docs/model.md "Validity"): the overlap guard
// (guards/overlap_guard.hpp), the energy guard (guards/energy_guard.hpp) and
// RunFailure, the stop every path reports.
#include <optional>
#include <string>

#include "guards/energy_guard.hpp"
#include "guards/overlap_guard.hpp"

namespace impactdem {

// Why a run stopped early (NaN/Inf, overlap too deep, energy growth, an
// engine error): the message names the quantity and its limit; t is the
// simulated time of the last good state [s]. Runs carry a stop as
// std::optional<RunFailure> (empty: the run finished).
struct RunFailure {
  std::string message;
  double t = 0.0;
};

}  // namespace impactdem
