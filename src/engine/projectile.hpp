#pragma once
// The projectile of the impact phase: one large sphere (the paper's 1.5 cm,
// 7.5× a grain radius) kept apart from the grains' SoA arrays, so the cell
// grid and the neighbour list keep the grain cutoff 2R + skin. Its candidate
// partners are the grains within R_p + R_g,max + skin of its position at the
// last build (one O(N) pass per neighbour-list build, a few hundred grains
// kept); the same skin criterion as the grains makes the list exact: the
// separation of a pair changes by at most |Δx_p| + |Δx_g| ≤ skin between
// builds. Contact law, history and walls: the same law and evaluators as
// every other contact, with i = projectile and j = grain (m*, R* of the
// pair; the floor: m* = m_p, R* = R_p).
//
// Determinism: the projectile's reactions are added to the grains' forces
// serially, in ascending grain id, after the grains' own pass and before the
// closing kick — a fixed order, whatever the thread count.
#include <cstdint>
#include <vector>

#include "engine/bed_state.hpp"
#include "engine/pair_forces.hpp"

namespace impactdem::bed {

struct Projectile {
  Vec3 x = Vec3::Zero(), v = Vec3::Zero(), w = Vec3::Zero();  // SI
  Vec3 f = Vec3::Zero(), t = Vec3::Zero();                    // force and torque of the last evaluation
  double radius = 0.0, mass = 0.0, inertia = 0.0;             // I = (2/5) m R²
  Vec3 x_ref = Vec3::Zero();                                  // position at the last build
  // Candidate grains, ascending id, with their contact history.
  std::vector<Index> candidate_id, candidate_index;
  std::vector<Vec3> spring;
  std::vector<double> max_overlap;  // ξ_m of each candidate's contact [m] (0 unless the law keeps it)
  std::vector<std::uint8_t> touching;
  Vec3 floor_spring = Vec3::Zero();
  double floor_max_overlap = 0.0;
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
