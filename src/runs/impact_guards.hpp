#pragma once
// The impact phase's energy guard (docs/impact.md "Impact guards"). Every
// contact of the model dissipates or stores energy (docs/model.md "Energy"),
// so the total mechanical energy of projectile + bed,
//   E = Σ ½ m v² + ½ I ω²   (grains and projectile)
//     + Σ −m g·x            (gravitational, floor at z = 0)
//     + Σ ½ (1 − γ_n) k_n ξ_n² + ½ k_s |ξ_s|²   (every contact: grain–grain,
//                              grain–wall, projectile–grain, projectile–floor)
// cannot grow; velocity Verlet's discrete energy only oscillates by
// O((ω Δt)²) of what the contacts exchange. A growth past the tolerance
// means an instability (a Δt or k_n the bed cannot take), and the run stops
// (the guard and its tolerance kImpactEnergyGrowthTolerance:
// guards/energy_guard.hpp).
// (The overlap guard runs in the engine at every step: engine/bed_engine.hpp.)
#include <cstdint>
#include <optional>

#include "bed/bed_observables.hpp"
#include "engine/bed_engine.hpp"
#include "guards/run_guards.hpp"

namespace impactdem {

// E of the state, split as the guard reports it [J]; `grains` are the bed's
// observables of the same state (bed/bed_observables.hpp).
struct ImpactEnergy {
  double kinetic = 0.0, potential = 0.0, elastic = 0.0;
  double bed_potential = 0.0;  // of the grains alone: left out of the scale
  double total() const { return kinetic + potential + elastic; }
};
ImpactEnergy impact_energy(const bed::BedObservables& grains, const bed::Projectile& p, const bed::BedState& s,
                           const bed::ForceField& field, const Vec3& gravity);

// The reference E₀ and scale, fixed at the first sample of the impact. The
// scale is E₀ less the grains' own potential energy — the energy that can
// move (the projectile's kinetic and potential energy, the bed's kinetic and
// elastic): the bed's weight m g z depends on its depth, not on the impact,
// and would blunt the guard on deep beds.
class ImpactEnergyGuard {
 public:
  explicit ImpactEnergyGuard(const ImpactEnergy& e0) : guard_(e0.total(), std::abs(e0.total() - e0.bed_potential)) {}
  // The guard of a resumed impact, from the E₀ and scale its checkpoint kept.
  ImpactEnergyGuard(double reference, double scale) : guard_(reference, scale) {}
  // The stop, if E at step k (time t) grew past the tolerance.
  std::optional<RunFailure> check(std::int64_t k, double t, const ImpactEnergy& e) const;
  double reference() const { return guard_.reference(); }
  double scale() const { return guard_.scale(); }

 private:
  EnergyGuard guard_;
};

}  // namespace impactdem
