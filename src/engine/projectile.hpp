#pragma once
// The projectile of the impact phase: one large sphere (the paper's 1.5 cm,
// 7.5× a grain radius) kept apart from the grains' SoA arrays, so the cell
// grid and the neighbour list keep the grain cutoff 2R + skin. Its candidate
// partners are the grains within R_p + R_g,max + S of its position at the
// last candidate build, S = kProjectileSkinFactor · skin (one O(N) pass per
// build, a few hundred grains kept). The candidates are rebuilt with every
// grain-list build and, between those, whenever the projectile has moved
// more than S − skin from where they were built — its own motion does not
// rebuild the grains' list. Exact: since the grains' last list build each
// grain has moved < skin/2 (the grains' criterion), so since the candidate
// build < skin, and the projectile < S − skin: the separation of a pair has
// changed by < S, and a grain outside R_p + R_g + S then cannot touch.
// Contact law, spring history and walls: the same evaluators as every other
// contact, with i = projectile and j = grain. Which grains are candidates
// does not change a bit of the result: only touching candidates add forces.
// (docs/impact.md "Engine"; docs/performance.md, issue 10 third session.)
//
// Determinism: the projectile's reactions are added to the grains' forces
// serially, in ascending grain id, after the grains' own pass and before the
// closing kick — a fixed order, whatever the thread count.
#include <cstdint>
#include <vector>

#include "engine/bed_state.hpp"
#include "engine/pair_forces.hpp"

namespace impactdem::bed {

// S / skin. At 3 the projectile moves 2 skins (0.4 mm at the paper's skin,
// 46 steps at 1.73 m/s) between candidate builds, against skin/2 (11.6
// steps) when it shared the grains' criterion and rebuilt their list.
inline constexpr double kProjectileSkinFactor = 3.0;

struct Projectile {
  Vec3 x = Vec3::Zero(), v = Vec3::Zero(), w = Vec3::Zero();  // SI
  Vec3 f = Vec3::Zero(), t = Vec3::Zero();                    // force and torque of the last evaluation
  double radius = 0.0, mass = 0.0, inertia = 0.0;             // I = (2/5) m R²
  Vec3 x_ref = Vec3::Zero();                                  // position at the last candidate build
  // Candidate grains, ascending id, with their contact history.
  std::vector<Index> candidate_id, candidate_index;
  std::vector<Vec3> spring;
  std::vector<std::uint8_t> touching;
  Vec3 floor_spring = Vec3::Zero();
  std::uint8_t floor_touch = 0;

  int contact_count() const;
};

// Rebuilds the candidate list around the current position (wrapped into the
// box), carrying the springs by grain id. Throws EngineError if a touching
// grain is no longer a candidate (moved more than the skin in one step).
void build_projectile_candidates(Projectile& p, const BedState& s, const PeriodicBox& box, double cutoff);

// Sets p.f, p.t (gravity, floor, grains) and adds each grain's reaction to
// s.f, s.t. dt_spring as in compute_forces. Returns the largest
// projectile–grain overlap ξ_n [m] (0: none), for the per-step guard.
double add_projectile_forces(Projectile& p, BedState& s, const ForceField& field, double dt_spring);

// v += Δt/2 F/m, ω += Δt/2 τ/I
void kick_projectile(Projectile& p, double dt);
// x += Δt v; returns |x − x_ref|²
double drift_projectile(Projectile& p, double dt);

}  // namespace impactdem::bed
