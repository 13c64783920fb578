#include "bed/pair_forces.hpp"

#include <algorithm>

#include "physics/contact_force.hpp"
#include "physics/contact_kinematics.hpp"

namespace impactdem::bed {

void reset_forces(BedState& s, const ForceField& field, int threads) {
  const Index n = s.size();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (Index i = 0; i < n; ++i) {
    s.f[i] = field.gravity_on ? Vec3(s.mass[i] * field.gravity) : Vec3::Zero();
    s.t[i].setZero();
  }
}

namespace {

// One owner: walls, then its pairs in list order. The pairs go in two
// passes over chunks of the owner's slots: first the distance filter,
// branch-free, compacting the candidates (and deleting the springs of
// contacts that ended); then the evaluator on the candidates only. Same
// pairs, same order, same sums as a single loop — fewer mispredicted
// branches around the evaluator (≈ 10% on a dense bed, docs/performance.md).
inline void owner_forces(Index i, BedState& s, NeighborList& list, const ForceField& field, const FlatWall& floor,
                         const FlatWall& lid, double dt) {
  const ContactParams& p = field.contact;
  const PeriodicBox& box = field.box;
  const Vec3 xi = s.x[i], vi = s.v[i], wi = s.w[i];
  const double ri = s.radius[i];
  Vec3 fi = Vec3::Zero(), ti = Vec3::Zero();
  if (field.floor_on) add_wall_contact(p, floor, xi, ri, vi, wi, dt, s.floor_spring[i], s.floor_touch[i], fi, ti);
  if (field.lid_on) add_wall_contact(p, lid, xi, ri, vi, wi, dt, s.lid_spring[i], s.lid_touch[i], fi, ti);
  // Coarse filter before the exact test ξ_n > 0 of the kinematics: skip the
  // evaluator when |x_ij|² ≥ (R_i + R_j)² (1 + 1e-12), far outside rounding.
  constexpr double filter = 1.0 + 1e-12;
  constexpr int kChunk = 32;
  Index slot[kChunk];
  Vec3 sep[kChunk];
  for (Index begin = list.offset[i], end = list.offset[i + 1]; begin < end; begin += kChunk) {
    const Index stop = std::min<Index>(end, begin + kChunk);
    int m = 0;
    for (Index q = begin; q < stop; ++q) {
      const Index j = list.partner[q];
      // x_ij = x_i − x_j, nearest periodic images
      const Vec3 dx = box.separation(xi, s.x[j]);
      const double reach = ri + s.radius[j];
      const double d2 = dx.squaredNorm();
      slot[m] = q;
      sep[m] = dx;
      const bool candidate = (d2 < reach * reach * filter) & (d2 > 0.0);
      m += candidate;
      // not a candidate: not in contact; a contact that ended deletes its spring
      if (!candidate && list.touching[q]) {
        list.spring[q].setZero();
        list.touching[q] = 0;
      }
    }
    for (int c = 0; c < m; ++c) {
      const Index q = slot[c];
      const Index j = list.partner[q];
      const ContactKinematics k = sphere_sphere_kinematics(sep[c], ri, s.radius[j], vi, s.v[j], wi, s.w[j]);
      if (k.overlap > 0.0) {
        const ContactForce cf = evaluate_contact(p, k, list.spring[q], dt);
        fi += cf.force_i;
        ti += cf.torque_i;
        // on j: −F_i and τ_j
        s.f[j] -= cf.force_i;
        s.t[j] += cf.torque_j;
        list.touching[q] = 1;
      } else if (list.touching[q]) {
        list.spring[q].setZero();
        list.touching[q] = 0;
      }
    }
  }
  s.f[i] += fi;
  s.t[i] += ti;
}

}  // namespace

void compute_forces(BedState& s, NeighborList& list, const CellGrid& grid, const ForceField& field, double dt,
                    int threads) {
  const FlatWall floor = floor_wall();
  const FlatWall lid = lid_wall(field.box.height);
  const std::vector<Index>& members = grid.members();
  const int bands = grid.slabs();
#pragma omp parallel num_threads(threads)
  for (int phase = 0; phase < 2; ++phase) {
    // bands of one parity; the implicit barrier of `omp for` ends the phase
#pragma omp for schedule(dynamic, 1)
    for (int b = phase; b < bands; b += 2) {
      const Index end = grid.slab_begin(b + 1);
      for (Index k = grid.slab_begin(b); k < end; ++k) owner_forces(members[k], s, list, field, floor, lid, dt);
    }
  }
}

}  // namespace impactdem::bed
