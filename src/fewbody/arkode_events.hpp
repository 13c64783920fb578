#pragma once
// Events of the ARKODE reference path: the root functions that locate every
// non-smooth switch, and the mode changes made when one fires.
//
// Root functions (ARKODE's g_i(t, y)), one table rebuilt at every restart:
//   open contact       touch         g = ξ_n                 direction +1
//   active contact     separation    g = ξ_n                 direction −1
//                      overlap guard g = f R_min − ξ_n       direction −1  (run stops)
//   loading            branch        g = ξ̇_n                 direction −1
//   unloading          branch        g = ξ̇_n                 direction +1
//   stuck              stuck exit    g = 1 − s*, g = 1 + s*  direction −1 each
//   stick (μ > 0)      cap reached   g = μ F_n − k_s|ξ_s|    direction −1
//   slip  (μ > 0)      slip ends     g = λ = ξ̂_s·v_s − ċ     direction −1
// and for the Walton–Braun law's modes (arkode_model.hpp):
//   loading            turnaround    g = ξ̇_n                 direction −1
//   unloading          force sep.    g = ξ_n − ξ₀            direction −1
//                      reload        g = ξ_n − ξ_m           direction +1
//   detached           force touch   g = ξ_n − ξ₀            direction +1
//   smooth             peak          g = ξ̇_n                 direction −1
//     (no mode change: the event records the episode's largest overlap)
//   stick or slip      force zero    g = F_n                 both directions
//     (spring–dashpot, Hertz: their damping pulls near the end of a contact;
//     the cap μ|F_n| has a kink there, so g of cap reached or slip ends can
//     cross zero and back within one step, and the event be missed)
// (the spring–dashpot and Hertz laws' cap is μ|F_n| − k_t|ξ_s|).
//
// Sign bookkeeping at a restart: ARKODE returns a root at the far side of
// the sign change (g has already crossed, or is 0), and every function set
// up for the new mode either starts at 0 (ARKODE deactivates a function that
// is zero at its initial time until it moves off zero) or moves away from 0
// in the direction that is not watched. So the event just handled is never
// seen again at the restart point, and each function watches only the
// crossing that ends its own mode.
//
// Mode changes at an event (handle_events):
//   touch       → loading; ξ_s = 0, slipping from the start iff the trial
//                 spring force grows faster than the cap,
//                 k_s|v_s| > μ k_n (1+γ_n) ξ̇_n
//   separation  → open; the spring is deleted
//   branch      → stuck if the stuck solve gives s ∈ [−1, 1] (the forces of
//                 both branches push ξ̇_n back to 0), else the other branch;
//                 stuck contacts whose s leaves [−1, 1] are released until
//                 the stuck set is consistent
//   stuck exit  → loading (s* reached +1) or unloading (−1)
//   turnaround  → unloading, ξ_m = ξ_n (Walton–Braun)
//   reload      → loading (Walton–Braun)
//   force sep.  → detached; the spring is deleted (F_n = 0, so is the cap)
//   force touch → unloading; ξ_s = 0, slipping iff k_t|v_s| > μ k₂ ξ̇_n
//   cap reached → slip if λ > 0
//   force zero  → the tangential mode as after a branch change (below): the
//                 spring is cut to the cap (0 there) and slips while λ > 0
//   slip ends   → stick, spring on the cap
//   a branch change moves the cap discontinuously: a spring longer than the
//   new cap is cut to it (as the discrete law does) and slips while λ > 0;
//   a slipping spring left inside a raised cap sticks; any other slipping
//   spring is put back on its cap (removes the drift of its length).
// Several roots at one time are handled together; the stuck set is then
// made consistent once for all of them.
#include <optional>
#include <string>
#include <vector>

#include "fewbody/arkode_integrator.hpp"
#include "fewbody/arkode_model.hpp"
#include "guards/run_guards.hpp"

namespace impactdem::arkode {

enum class RootKind {
  touch, separation, overlap_guard, branch, stuck_high, stuck_low, cap_reached, slip_ends,
  turnaround, force_separation, reload, force_touch,  // Walton–Braun
  peak,                                                // smooth laws: ξ̇_n = 0, the largest overlap (no mode change)
  force_zero                                           // spring–dashpot, Hertz: F_n = 0 (the cap μ|F_n| turns)
};

struct Root {
  int contact;
  RootKind kind;
  int direction;  // ARKODE root direction: +1 increasing, −1 decreasing
};

std::vector<Root> build_roots(const Model& model);
// g_i for an evaluated state (Model::evaluate with the current modes).
void evaluate_roots(const Model& model, const std::vector<Root>& roots, const Evaluation& e,
                    double* g);

// Everything the event handler writes to.
struct EventSink {
  std::vector<ContactEpisode>* episodes;
  std::vector<ArkodeEvent>* log;
};

// Modes at the start of a run: contacts with ξ_n > 0 start active (episode
// opened at t), loading/unloading by the sign of ξ̇_n, stuck where ξ̇_n = 0
// and the stuck solve allows it; springs start at zero (no history).
// `e` holds the decoded initial state; evaluated on return. Returns a
// failure when an initial overlap is already past the guard (its root would
// never see a crossing).
std::optional<RunFailure> initialise_modes(Model& model, double t, Evaluation& e, EventSink sink);

// Applies the roots that fired (ARKODE's rootsfound) at (t, e): mode changes,
// episodes, springs. Returns the failure (at t) when the overlap guard fired.
// `e` is evaluated on return, with the new modes; the caller re-encodes y.
std::optional<RunFailure> handle_events(Model& model, const std::vector<Root>& roots, const std::vector<int>& fired,
                                        double t, Evaluation& e, EventSink sink);

// max_overlap of every open episode, from the evaluated state.
void track_max_overlap(const Model& model, const Evaluation& e,
                       std::vector<ContactEpisode>& episodes);

}  // namespace impactdem::arkode
