#pragma once
// A few-particle system (explicit scene): constant properties, the state, and
// what both integrators (Verlet and ARKODE) report. All pairs are checked by
// brute force — no neighbour grid for a handful of spheres (docs/model.md "What a scene pays for").
#include <optional>
#include <string>
#include <vector>

#include "physics/contact_history.hpp"
#include "physics/contact_laws.hpp"
#include "physics/contact_params.hpp"
#include "guards/run_guards.hpp"
#include "physics/vec3.hpp"
#include "scene/scene.hpp"

namespace impactdem {

// Identity of a contact: particle i against particle j (j > i) or wall w.
struct ContactId {
  int i = -1;
  int j = -1;     // −1 when a wall
  int wall = -1;  // −1 when a particle pair
  bool operator==(const ContactId&) const = default;
};

struct FewBodySystem {
  ContactParams contact;  // the paper law's parameters
  LawSelection law;       // which law acts, and the other laws' parameters
  Vec3 gravity = Vec3(0.0, 0.0, -9.8);
  std::vector<WallSpec> walls;
  std::vector<double> radius, mass, inertia;  // I = (2/5) m R²
  // Fixed particles (docs/scenes.md "Explicit scenes"): infinite mass and
  // inertia; they never move (zero velocity, spin and acceleration), and a
  // contact with one has m* = the other's mass. Particles past its end (a
  // system built without it) are free.
  std::vector<char> fixed;

  std::size_t size() const { return radius.size(); }
  bool is_fixed(int p) const { return static_cast<std::size_t>(p) < fixed.size() && fixed[static_cast<std::size_t>(p)]; }
  // Whether the contact can act on anything: not between two fixed
  // particles, nor between a fixed particle and a wall.
  bool acts(const ContactId& id) const { return !is_fixed(id.i) || (id.j >= 0 && !is_fixed(id.j)); }
  // Lightest effective mass of any contact the scene can form (for Δt_crit).
  double lightest_effective_mass() const;
  // Largest effective radius R* of any contact (a wall: R_i).
  double largest_effective_radius() const;
  // The stiffest contact for the law's stability limit: lightest m*, largest
  // R*, and the deepest overlap before the overlap guard stops a run,
  // kMaxOverlapFraction × the smallest radius (the bound of ξ for the Hertz
  // law's stiffness, docs/model.md "Stability").
  StiffestContact stiffest_contact() const;
  // m* and R* of one contact.
  PairScale pair_scale(const ContactId& id) const;
};

struct FewBodyState {
  std::vector<Vec3> x, v, w;  // position [m], velocity [m/s], angular velocity [1/s]
};

FewBodySystem make_system(const Scene& scene);
FewBodyState make_initial_state(const Scene& scene);

// One contact episode, from first touch (ξ_n crosses 0 upward) to separation.
struct ContactEpisode {
  ContactId id;
  double t_start = 0.0;
  double t_end = -1.0;          // < 0 while still in contact at the end of the run
  double max_overlap = 0.0;     // [m]
  double approach_speed = 0.0;  // ξ̇_n at first touch [m/s], > 0
  double separation_speed = 0.0;// ξ̇_n at separation [m/s], < 0
  bool ended() const { return t_end >= 0.0; }
  // e = −ξ̇_n(separation)/ξ̇_n(touch)
  double restitution() const { return -separation_speed / approach_speed; }
};

struct FewBodySample {
  double t;
  FewBodyState state;
};

struct FewBodyResult {
  std::vector<FewBodySample> samples;   // at the output interval, first and last included
  std::vector<ContactEpisode> contacts;
  std::int64_t steps = 0;               // Verlet steps, or ARKODE internal steps
  std::int64_t force_evals = 0;         // force (right-hand-side) evaluations, the start's included
  double energy_initial = 0.0;          // E of mechanical_energy() [J]
  double energy_final = 0.0;
  double wall_seconds = 0.0;
  std::optional<RunFailure> failure;    // set when the run stopped early; samples end at the last good state
  FewBodyState final_state;
  double final_time = 0.0;
};

// Kinetic energy Σ ½ m v² + ½ I ω² [J] (guards/energy_guard.hpp's
// body_kinetic_energy per particle): what widens the energy guard's scale.
double kinetic_energy(const FewBodySystem& sys, const FewBodyState& s);

// Mechanical energy [J], non-increasing in the continuous dissipative model:
//   E = Σ ½ m v² + ½ I ω² − m g·x + Σ_contacts ½ (1−γ_n) k_n ξ_n² + ½ k_s |ξ_s|²
// (the unloading branch stores ½(1−γ_n)k_n ξ_n²: loading loses 2γ_n k_n ξ_n ξ̇_n,
// unloading loses nothing; a sticking spring is conservative, slip dissipates).
// `histories` pairs a ContactId with its history (ξ_s, ξ_m); absent contacts
// have none.
// For a law other than the paper's, the stored energies are the law's
// (physics/contact_laws.hpp: normal_energy, tangential_energy).
using ContactHistories = std::vector<std::pair<ContactId, ContactHistory>>;
double mechanical_energy(const FewBodySystem& sys, const FewBodyState& s, const ContactHistories& histories);

}  // namespace impactdem
