#pragma once
// The per-particle parts of the velocity-Verlet step (the project's scheme,
// the same as the few-body path):
//   kick   v += Δt/2 · F/m,  ω += Δt/2 · τ/I     (as v += [Δt/(2m)] F)
//   drift  x += Δt v
// After its opening kick a particle's F and τ are free, so the drift pass
// also starts the next force sum (F = m g or 0, τ = 0; pair_forces.hpp).
//
// The passes that finish a step (sum_and_kick, sum_kick_kick_drift and the
// fused pass) start with the particle's force sum (walls and pair
// slots, ParticleForceSum): once a particle's F is complete nothing else
// waits for it, so its closing kick — and, unless a sample falls between,
// the next step's opening kick and drift — follow in the same pass. The
// fused and the split forms run the same expressions in the same order, so
// they give the same bits (tests/unit_bed_determinism.cpp checks it).
#include <algorithm>

#include "engine/bed_state.hpp"
#include "engine/pair_forces.hpp"

namespace impactdem::bed {

struct DriftResult {
  double max_displacement2 = 0.0;  // max |x − x_ref|² [m²]
  bool finite = true;              // no NaN/Inf in the positions
  // The lowest and highest centre after the drift, for the per-step wall
  // overlap guard (bed_engine.cpp): they bound every floor overlap R − z and
  // lid overlap z + R − H from above, at two instructions a grain on values
  // already in registers. (min/max are exact: thread-count independent.)
  double lowest = 1e300;    // min z [m]
  double highest = -1e300;  // max z [m]
};

// The reductions of a drift pass, folded one particle at a time (min and
// max are exact: none depends on the order or the thread count).
struct DriftExtremes {
  double max_d2 = 0.0;       // max |x − x_ref|² [m²]
  double lowest = 1e300;     // min z [m]
  double highest = -1e300;   // max z [m]
  int bad = 0;               // 1 once a |x − x_ref|² is not finite
  inline __attribute__((always_inline)) void fold(double d2, double z) {
    max_d2 = std::max(max_d2, d2);
    bad |= !(d2 < 1e300);
    lowest = std::min(lowest, z);
    highest = std::max(highest, z);
  }
  void merge(const DriftExtremes& o) {
    max_d2 = std::max(max_d2, o.max_d2);
    bad |= o.bad;
    lowest = std::min(lowest, o.lowest);
    highest = std::max(highest, o.highest);
  }
};
#pragma omp declare reduction(extremes : DriftExtremes : omp_out.merge(omp_in))

// The arrays of the kicks and the drift as raw pointers, with the drift's
// settings, taken once per pass and held by value in each thread: through
// BedState's vectors every store, and the rare out-of-line wall contact,
// makes the compiler reload each array's address (docs/performance.md,
// "The fused pass").
// A drift's new radius that leaves every radius as it is (no growth).
inline constexpr double kRadiiUnchanged = -1.0;

struct KickDrift {
  KickDrift(BedState& s, const ForceField& field, double dt, double new_radius)
      : x(s.x.data()), v(s.v.data()), w(s.w.data()), f(s.f.data()), t(s.t.data()), radius(s.radius.data()),
        mass(s.mass.data()), kick_v(s.kick_v.data()), kick_w(s.kick_w.data()), x_ref(s.x_ref.data()), dt(dt),
        new_radius(new_radius), gravity(field.gravity), gravity_on(field.gravity_on) {}
  // for the kicks alone (no drift settings)
  static KickDrift kicks_only(BedState& s) { return KickDrift(s, ForceField{}, 0.0, kRadiiUnchanged); }
  Vec3 *x, *v, *w, *f, *t;
  double* radius;
  const double *mass, *kick_v, *kick_w;
  const Vec3* x_ref;
  double dt;          // [s]
  double new_radius;  // ≥ 0: the drift sets every radius (growth)
  Vec3 gravity;       // [m/s²]
  bool gravity_on;

  // One particle's half kick: v += Δt/(2m) F,  ω += Δt/(2I) τ
  inline __attribute__((always_inline)) void kick(Index i) const {
    v[i] += kick_v[i] * f[i];
    w[i] += kick_w[i] * t[i];
  }
  // The closing kick of a step and the opening kick of the next with the
  // particle's F and τ (as kick() twice: (v + Δv) + Δv), then its drift.
  inline __attribute__((always_inline)) void kick_kick_drift(Index i, const Vec3& force, const Vec3& torque,
                                                             DriftExtremes& e) const {
    const Vec3 dv = kick_v[i] * force, dw = kick_w[i] * torque;
    v[i] = (v[i] + dv) + dv;
    w[i] = (w[i] + dw) + dw;
    drift(i, e);
  }
  // One particle's drift x += Δt v (and radius, if ≥ 0); F, τ start over;
  // |x − x_ref|² and the new height go into e.
  inline __attribute__((always_inline)) void drift(Index i, DriftExtremes& e) const {
    x[i] += dt * v[i];
    if (new_radius >= 0.0) radius[i] = new_radius;
    f[i] = gravity_on ? Vec3(mass[i] * gravity) : Vec3::Zero();
    t[i].setZero();
    e.fold((x[i] - x_ref[i]).squaredNorm(), x[i].z());
  }
};

// The result of a drift pass from its reductions.
DriftResult drift_result(const DriftExtremes& e);

// Opening half kick and drift, then F, τ reset for the next force sum;
// `new_radius` ≥ 0 sets every radius (growth).
DriftResult kick_and_drift(BedState& s, const ForceField& field, double dt, double new_radius, int threads);

// Force sum (of the pair pass's results into s, engine/pair_forces.hpp), then
// the closing half kick of the step.
void sum_and_kick(BedState& s, const ParticleForceSum& forces, int threads);
// Force sum, closing kick, opening kick and drift (and the reset) in one pass.
DriftResult sum_kick_kick_drift(BedState& s, const ParticleForceSum& forces, const ForceField& field, double dt,
                                double new_radius, int threads);

}  // namespace impactdem::bed
