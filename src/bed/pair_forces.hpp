#pragma once
// Force evaluation of the bed in two passes, each parallel over disjoint
// ranges with no shared writes:
//
//   1. the pair pass (evaluate_pairs): every neighbour-list slot (i, j), i
//      the owner (lower id), evaluated once by a pair kernel
//      (bed/pair_kernel.hpp) into its own entries of PairForces:
//        F_ij (on i; on j it is −F_ij) and u_ij = n̂ × F_s, 0 where not touching
//   2. the sum (add_particle_forces, per particle i, in a fixed order):
//        F_i += walls (floor, then lid) + Σ_{slots owned by i} F_ij
//                                      − Σ_{slots with partner i} F_ji
//        τ_i += walls + Σ_{owned and partnered slots} (−R_i) u
//      (τ_i = r_c,i × F_s = −R_i u on either side of a contact, the
//      evaluator's own expression, physics/contact_force.hpp)
//      each sum in ascending slot order, so F and τ are a pure function of
//      the list and the state, whatever the thread count (docs/bed.md,
//      "Determinism"). The integrator fuses this sum with its kicks and
//      drift (bed/verlet_step.hpp).
//
// The caller initialises F (gravity) and τ (zero) before the sum — the
// drift pass does it — and may add other forces in between (the
// projectile's reactions, bed/projectile.hpp).
#include <array>
#include <vector>

#include "bed/bed_state.hpp"
#include "bed/neighbor_list.hpp"
#include "bed/periodic_box.hpp"
#include "bed/wall_forces.hpp"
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

// Pass 1: evaluates every slot of `list` into `out` (resized to the list),
// advancing the springs by Δt = dt_spring (0 at the start of a phase).
void evaluate_pairs(const BedState& s, NeighborList& list, const ForceField& field, double dt_spring,
                    PairForces& out, int threads);

// Pass 2 for one particle: adds its walls and its slots' results to F_i, τ_i.
inline void add_particle_forces(BedState& s, Index i, const NeighborList& list, const PairForces& pf,
                                const ForceField& field, double dt_spring) {
  Vec3 f = Vec3::Zero(), t = Vec3::Zero();
  const Vec3& xi = s.x[i];
  const double ri = s.radius[i];
  // the floor only when near it or still touching (add_wall_contact's own test, inlined)
  if (field.floor_on && (xi.z() < ri || s.floor_touch[i]))
    add_wall_contact(field.contact, floor_wall(), xi, ri, s.v[i], s.w[i], dt_spring, s.floor_spring[i],
                     s.floor_touch[i], f, t);
  if (field.lid_on)
    add_wall_contact(field.contact, lid_wall(field.box.height), xi, ri, s.v[i], s.w[i], dt_spring,
                     s.lid_spring[i], s.lid_touch[i], f, t);
  const double* fx = pf.force[0].data();
  const double* fy = pf.force[1].data();
  const double* fz = pf.force[2].data();
  const double* ux = pf.moment[0].data();
  const double* uy = pf.moment[1].data();
  const double* uz = pf.moment[2].data();
  const double lever = -ri;  // τ = −R_i u
  for (Index q = list.offset[i]; q < list.offset[i + 1]; ++q) {
    f += Vec3(fx[q], fy[q], fz[q]);
    t += lever * Vec3(ux[q], uy[q], uz[q]);
  }
  for (Index k = list.incoming_offset[i]; k < list.incoming_offset[i + 1]; ++k) {
    const Index q = list.incoming[k];
    f -= Vec3(fx[q], fy[q], fz[q]);
    t += lever * Vec3(ux[q], uy[q], uz[q]);
  }
  s.f[i] += f;
  s.t[i] += t;
}

// Pass 2 alone (no integration): every particle's sum (the initial forces
// of a phase).
void add_pair_forces(BedState& s, const NeighborList& list, const PairForces& pf, const ForceField& field,
                     double dt_spring, int threads);

}  // namespace impactdem::bed
