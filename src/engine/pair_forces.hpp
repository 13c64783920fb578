#pragma once
// Force evaluation of the bed in two passes, each parallel over disjoint
// ranges with no shared writes:
//
//   1. the pair pass (evaluate_pairs): every neighbour-list slot (i, j), i
//      the owner (lower id), evaluated once by a pair kernel
//      (engine/pair_kernel.hpp) into its own entries of PairForces:
//        F, the force on the slot's lower-index particle (the one it is
//        stored with; on the other it is −F), and u_ij = n̂ × F_s, 0 where
//        not touching
//   2. the sum (ParticleForceSum, per particle i, in a fixed order):
//        F_i += walls (floor, then lid) + Σ_{slots stored with i} F
//                                      − Σ_{slots of i stored with another} F
//        τ_i += walls + Σ_{the same slots} (−R_i) u
//      (τ_i = r_c,i × F_s = −R_i u on either side of a contact, the
//      evaluator's own expression, physics/contact_force.hpp)
//      each sum in ascending slot order, so F and τ are a pure function of
//      the list and the state, whatever the thread count (docs/bed.md,
//      "Determinism"). The integrator fuses this sum with its kicks and
//      drift (engine/verlet_step.hpp).
//
// The caller initialises F (gravity) and τ (zero) before the sum — the
// drift pass does it — and may add other forces in between (the
// projectile's reactions, engine/projectile.hpp).
#include <array>
#include <vector>

#include "engine/bed_state.hpp"
#include "engine/neighbor_list.hpp"
#include "engine/pair_kernel.hpp"
#include "engine/periodic_box.hpp"
#include "engine/wall_forces.hpp"
#include "physics/contact_params.hpp"

namespace impactdem::bed {

struct ForceField {
  ContactParams contact;
  PeriodicBox box;
  Vec3 gravity = Vec3(0.0, 0.0, -9.8);
  bool gravity_on = false;
  bool floor_on = true;
  bool lid_on = false;  // lid at z = box.height
};

// The pair pass's results, by slot (components [d][slot]), SI units.
struct PairForces {
  std::array<std::vector<double>, 3> force;   // F_ij on the owner i [N]
  std::array<std::vector<double>, 3> moment;  // u_ij = n̂ × F_s [N]
  void resize(Index slots);
  std::size_t bytes() const;
};

// F_i = m_i g (gravity on) or 0, τ_i = 0: the start of every force sum.
void reset_forces(BedState& s, const ForceField& field, int threads);

// The kernels' view of `list`, `s` and `out` (out must already have the
// list's padded size).
PairSlots pair_slots(const BedState& s, NeighborList& list, const ForceField& field, PairForces& out);

// Pass 1: evaluates every slot of `list` into `out` (resized to the list),
// advancing the springs by Δt = dt_spring (0 at the start of a phase).
// `kernel`: one of engine/pair_kernel.hpp's (all give the same bits).
// Returns the largest grain–grain overlap ξ_n of the pass [m] (0: none).
double evaluate_pairs(const BedState& s, NeighborList& list, const ForceField& field, double dt_spring,
                      PairKernel kernel, PairForces& out, int threads);

// Pass 2 for one particle: its walls and its slots' results added to F_i,
// τ_i (written into `s`; each add(i) touches particle i only, so threads may
// share one object). Built once per pass (raw pointers, so the per-particle
// call inlines into the integrator's loop with nothing to reload).
class ParticleForceSum {
 public:
  ParticleForceSum(BedState& s, const NeighborList& list, const PairForces& pf, const ForceField& field,
                   double dt_spring)
      : s_(s), field_(field), floor_(floor_wall()), lid_(lid_wall(field.box.height)), dt_(dt_spring),
        offset_(list.offset.data()), in_offset_(list.incoming_offset.data()), incoming_(list.incoming.data()),
        fx_(pf.force[0].data()), fy_(pf.force[1].data()), fz_(pf.force[2].data()),
        ux_(pf.moment[0].data()), uy_(pf.moment[1].data()), uz_(pf.moment[2].data()) {}

  inline __attribute__((always_inline)) void add(Index i) const {
    Vec3 fw = Vec3::Zero(), tw = Vec3::Zero();
    const Vec3& xi = s_.x[i];
    const double ri = s_.radius[i];
    // the floor only when near it or still touching (add_wall_contact's own test, inlined)
    if (field_.floor_on && (xi.z() < ri || s_.floor_touch[i]))
      add_wall_contact(field_.contact, floor_, xi, ri, s_.v[i], s_.w[i], dt_, s_.floor_spring[i],
                       s_.floor_touch[i], fw, tw);
    if (field_.lid_on)
      add_wall_contact(field_.contact, lid_, xi, ri, s_.v[i], s_.w[i], dt_, s_.lid_spring[i], s_.lid_touch[i],
                       fw, tw);
    double f0 = fw.x(), f1 = fw.y(), f2 = fw.z(), t0 = tw.x(), t1 = tw.y(), t2 = tw.z();
    const double lever = -ri;  // τ = −R_i u on either side
    for (Index q = offset_[i]; q < offset_[i + 1]; ++q) {  // stored with i: F on i
      f0 += fx_[q];
      f1 += fy_[q];
      f2 += fz_[q];
      t0 += lever * ux_[q];
      t1 += lever * uy_[q];
      t2 += lever * uz_[q];
    }
    for (Index k = in_offset_[i]; k < in_offset_[i + 1]; ++k) {  // stored with another: −F on i
      const Index q = incoming_[k];
      f0 -= fx_[q];
      f1 -= fy_[q];
      f2 -= fz_[q];
      t0 += lever * ux_[q];
      t1 += lever * uy_[q];
      t2 += lever * uz_[q];
    }
    s_.f[i] += Vec3(f0, f1, f2);
    s_.t[i] += Vec3(t0, t1, t2);
  }

 private:
  BedState& s_;
  const ForceField& field_;
  const FlatWall floor_, lid_;
  const double dt_;
  const Index *offset_, *in_offset_, *incoming_;
  const double *fx_, *fy_, *fz_, *ux_, *uy_, *uz_;
};

// Pass 2 alone (no integration) for particles 0..n−1: the initial forces
// of a phase.
void add_pair_forces(const ParticleForceSum& forces, Index n, int threads);

}  // namespace impactdem::bed
