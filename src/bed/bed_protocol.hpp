#pragma once
// The bed preparation protocol (docs/bed.md "Protocol"):
//   growth   grains at seeded random positions in the whole box, radius
//            0 → R linearly over the growth steps, masses and inertias from
//            R, gravity off, lid at z = H, floor at z = 0;
//   settling gravity on, lid removed; energy drains to a resting bed.
// A phase is a range of global step numbers (begin, end]; its start
// evaluates forces with Δt = 0 for the springs.
#include <string>
#include <vector>

#include "engine/bed_engine.hpp"
#include "scene/scene.hpp"

namespace impactdem::bed {

struct BedPhase {
  std::string name;          // "growth", "settle"
  std::int64_t begin = 0;    // global step at which the phase starts
  std::int64_t end = 0;      // global step at which it ends
  bool gravity = false;
  bool lid = false;
  bool growth = false;
};

std::vector<BedPhase> bed_phases(const BedSettings& bed, std::int64_t growth_steps,
                                 std::int64_t settle_steps);

// N grains with ids 0..N−1 at the project's random positions (bed_random.hpp),
// radius 0, zero velocities, m = (4/3)πR³ρ and I = (2/5)mR² from the target R.
BedState random_bed(const BedSettings& bed);
// The grains (atom type 1) of a bed's from_lammps file, ids 0…N−1 in the
// file's id order, with their positions, velocities, spins and full radii;
// m = (4/3)πR³ρ and I = (2/5)mR² of each (docs/bed.md "A bed from LAMMPS").
BedState lammps_bed(const BedSettings& bed);
// The bed's first state: lammps_bed with from_lammps, else random_bed.
BedState initial_bed(const BedSettings& bed);

// Engine settings of a bed scene (contact law, box, Δt, skin, threads).
EngineConfig engine_config(const Scene& scene, int threads);
EngineConfig engine_config(const BedSettings& bed, const ContactParams& contact, const Vec3& gravity,
                           double dt, int threads, const LawSelection& law = {});

// Switches the engine to `phase` (gravity, lid, growth schedule). A lid
// that goes away takes its springs with it.
void enter_phase(BedEngine& engine, const BedPhase& phase, const BedSettings& bed);

// Refuses an unstable Δt (StabilityError, physics/stability.hpp;
// docs/model.md "Stability") with the limit and a safe value, unless
// allowed; returns a note when Δt is stable but coarse (empty otherwise).
std::string check_bed_time_step(const BedSettings& bed, const ContactParams& contact, double dt,
                                bool allow_unstable);
// The stiffest contact of a bed for the Δt limit (lightest m*, largest R*,
// the overlap guard's deepest ξ_n), and the law's limit there (the paper's:
// its own, at m* = m/2).
StiffestContact bed_stiffest_contact(const BedSettings& bed);
StabilityLimit bed_stability_limit(const BedSettings& bed, const ContactParams& contact, const LawSelection& law);
// The same for the law `law` (the paper's: the call above): Δt_crit of its
// stiffest mode (the law's `stability`) at the stiffest contact of a bed.
std::string check_bed_time_step(const BedSettings& bed, const ContactParams& contact, const LawSelection& law,
                                double dt, bool allow_unstable);

}  // namespace impactdem::bed
