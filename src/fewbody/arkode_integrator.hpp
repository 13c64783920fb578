#pragma once
// ARKODE reference path, with its log of mode switches (for validation:
// "the contact entered the stuck mode at t and stayed"). integrate_arkode()
// in integrate.hpp is this without the log.
//
// Scheme: "explicit" → ERKStep with the Dormand–Prince 5(4) pair
// (ARKODE_DORMAND_PRINCE_7_4_5; why: arkode_stepper.cpp);
// "implicit" → ARKStep, fully implicit 5th-order DIRK (ARK548L2SA_DIRK_8_4_5)
// with a dense direct linear solver and a finite-difference Jacobian.
// Tolerances: rtol, and atol as a pure number scaled per component by the
// scene's overlap scale and contact time (Model::tolerances); atol = rtol
// makes rtol the relative accuracy of overlaps, velocities and springs.
// Model, roots and events: arkode_model.hpp, arkode_events.hpp.
#include <vector>

#include "fewbody/integrate.hpp"
#include "fewbody/system.hpp"

namespace impactdem {

enum class ArkodeEventKind {
  touch,                 // contact starts (ξ_n = 0 upward), or active at t = 0
  separation,            // contact ends (ξ_n = 0 downward)
  loading_to_unloading,  // ξ̇_n = 0, switch to the unloading branch (Walton–Braun: the turnaround, ξ_m = ξ_n)
  unloading_to_loading,  // ξ̇_n = 0, switch to the loading branch (Walton–Braun: ξ_n reached ξ_m again)
  enter_stuck,           // ξ̇_n = 0 and both branches push it back: Filippov mode
  stuck_to_loading,      // solved s reached +1
  stuck_to_unloading,    // solved s reached −1
  stick_to_slip,         // k_s|ξ_s| reached μ|F_n| (or slipping from the touch)
  slip_to_stick,         // λ = ξ̂_s·v_s − ċ reached 0, or the cap rose past the spring
  spring_cut,            // the cap dropped at a branch switch: ξ_s cut to it
  overlap_guard,         // ξ_n reached kMaxOverlapFraction × smaller radius (run stops)
  force_separation,      // Walton–Braun: ξ_n fell to ξ₀, F_n = 0 (detached until ξ_n = 0 or ξ₀ again)
  force_touch,           // Walton–Braun: a detached contact's ξ_n rose to ξ₀ (back on the unloading line)
};
const char* to_string(ArkodeEventKind kind);

struct ArkodeEvent {
  double t;
  ContactId id;
  ArkodeEventKind kind;
  double overlap;       // ξ_n at the event [m]
  double overlap_rate;  // ξ̇_n at the event [m/s]
};

struct ArkodeRun {
  FewBodyResult result;
  std::vector<ArkodeEvent> events;  // in time order
};

ArkodeRun integrate_arkode_with_events(const FewBodySystem& sys, const FewBodyState& initial,
                                       const IntegratorSettings& settings,
                                       const IntegrateOptions& options);

}  // namespace impactdem
