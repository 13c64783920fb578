#include "bed/pair_forces.hpp"

#include <algorithm>
#include <cstdint>

#include "bed/pair_kernel.hpp"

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

// The owners of one band, in order. Each owner's pairs go in two passes:
// first the distance filter, branch-free, compacting the candidates into a
// batch (and deleting the springs of contacts that ended); then, once the
// batch is full or the band ends, one kernel call evaluates all its
// candidates, W at a time (bed/pair_kernel.hpp), and flush() applies the
// results owner by owner, pair by pair, in list order — the same sums in
// the same order as evaluating each pair in place, whatever the kernel.
class BandPass {
 public:
  BandPass(BedState& s, NeighborList& list, const ForceField& field, const FlatWall& floor, const FlatWall& lid,
           double dt, PairBatch& batch)
      : s_(s), list_(list), field_(field), floor_(floor), lid_(lid), dt_(dt), b_(batch) {}

  void owner(Index i);
  // Evaluates and applies what is left; call at the end of a band.
  void finish() { flush(false); }

 private:
  static constexpr int kCapacity = PairBatch::kCapacity;
  struct Owner {
    Index i;
    Vec3 f, t;  // walls, then its pairs; added to F_i, τ_i once, when complete
    int end;    // its batch entries end here
  };
  void flush(bool last_owner_open);

  BedState& s_;
  NeighborList& list_;
  const ForceField& field_;
  const FlatWall& floor_;
  const FlatWall& lid_;
  const double dt_;
  PairBatch& b_;
  Owner queue_[kCapacity];
  int queued_ = 0;
  Index slot_[kCapacity], partner_[kCapacity];
};

// (The loops below work on local copies of the array pointers: their byte
// stores could otherwise alias the vectors' pointers and force reloads.)
void BandPass::owner(Index i) {
  const Index* partner = list_.partner.data();
  std::uint8_t* touching = list_.touching.data();
  Vec3* springs = list_.spring.data();
  const Vec3* x = s_.x.data();
  const Vec3* v = s_.v.data();
  const Vec3* w = s_.w.data();
  const double* radius = s_.radius.data();
  PairBatch& b = b_;
  const PeriodicBox box = field_.box;
  const Index begin = list_.offset[i], end = list_.offset[i + 1];
  if (queued_ == kCapacity || b.size + std::min<Index>(end - begin, kCapacity) > kCapacity) flush(false);
  const Vec3 xi = x[i], vi = v[i], wi = w[i];
  const double ri = radius[i];
  Owner& o = queue_[queued_++];
  o = {i, Vec3::Zero(), Vec3::Zero(), b.size};
  const ContactParams& p = field_.contact;
  // walls; the floor only when near it or still touching (add_wall_contact's own test, inlined)
  if (field_.floor_on && (xi.z() < ri || s_.floor_touch[i]))
    add_wall_contact(p, floor_, xi, ri, vi, wi, dt_, s_.floor_spring[i], s_.floor_touch[i], o.f, o.t);
  if (field_.lid_on) add_wall_contact(p, lid_, xi, ri, vi, wi, dt_, s_.lid_spring[i], s_.lid_touch[i], o.f, o.t);
  // Coarse filter before the exact test ξ_n > 0 of the kernel: skip the
  // evaluator when |x_ij|² ≥ (R_i + R_j)² (1 + 1e-12), far outside rounding.
  constexpr double filter = 1.0 + 1e-12;
  for (Index chunk = begin; chunk < end; chunk += kCapacity) {
    const Index stop = std::min<Index>(end, chunk + kCapacity);
    if (b.size + (stop - chunk) > kCapacity) {  // only an owner with > kCapacity pairs
      queue_[queued_ - 1].end = b.size;
      flush(true);
    }
    const int first = b.size;
    int m = first;
    for (Index q = chunk; q < stop; ++q) {
      const Index j = partner[q];
      // x_ij = x_i − x_j, nearest periodic images
      const Vec3 dx = box.separation(xi, x[j]);
      const double reach = ri + radius[j];
      const double d2 = dx.squaredNorm();
      slot_[m] = q;
      partner_[m] = j;
      b.dx[0][m] = dx.x();
      b.dx[1][m] = dx.y();
      b.dx[2][m] = dx.z();
      const bool candidate = (d2 < reach * reach * filter) & (d2 > 0.0);
      m += candidate;
      // not a candidate: not in contact; a contact that ended deletes its spring
      if (!candidate && touching[q]) {
        springs[q].setZero();
        touching[q] = 0;
      }
    }
    for (int c = first; c < m; ++c) {
      const Index j = partner_[c];
      const Vec3& spring = springs[slot_[c]];
      b.ri[c] = ri;
      b.rj[c] = radius[j];
      for (int d = 0; d < 3; ++d) {
        b.vi[d][c] = vi[d];
        b.wi[d][c] = wi[d];
        b.vj[d][c] = v[j][d];
        b.wj[d][c] = w[j][d];
        b.spring[d][c] = spring[d];
      }
    }
    b.size = m;
  }
  queue_[queued_ - 1].end = b.size;
}

// Evaluates the batch, then applies it owner by owner, entry by entry:
// F_i, τ_i into the owner's sum, −F_i, τ_j onto j, the spring back into the
// list; an owner's sum goes to F_i, τ_i once the owner is complete.
void BandPass::flush(bool last_owner_open) {
  PairBatch& b = b_;
  if (b.size > 0) evaluate_pairs(b, field_.contact, dt_);
  Vec3* f = s_.f.data();
  Vec3* t = s_.t.data();
  Vec3* springs = list_.spring.data();
  std::uint8_t* touching = list_.touching.data();
  int c = 0;
  for (int k = 0; k < queued_; ++k) {
    Owner& o = queue_[k];
    Vec3 fo = o.f, to = o.t;
    for (; c < o.end; ++c) {
      const Index q = slot_[c], j = partner_[c];
      const bool in = b.contact[c] != 0.0;
      if (in || touching[q]) springs[q] = Vec3(b.spring[0][c], b.spring[1][c], b.spring[2][c]);
      touching[q] = in;
      if (!in) continue;
      const Vec3 fc(b.force[0][c], b.force[1][c], b.force[2][c]);
      fo += fc;
      to += Vec3(b.torque_i[0][c], b.torque_i[1][c], b.torque_i[2][c]);
      // on j: −F_i and τ_j
      f[j] -= fc;
      t[j] += Vec3(b.torque_j[0][c], b.torque_j[1][c], b.torque_j[2][c]);
    }
    o.f = fo;
    o.t = to;
    if (k + 1 < queued_ || !last_owner_open) {
      f[o.i] += fo;
      t[o.i] += to;
    }
  }
  if (last_owner_open) {  // it goes on in the next batch
    queue_[0] = queue_[queued_ - 1];
    queue_[0].end = 0;
    queued_ = 1;
  } else {
    queued_ = 0;
  }
  b.size = 0;
}

}  // namespace

void compute_forces(BedState& s, NeighborList& list, const CellGrid& grid, const ForceField& field, double dt,
                    int threads) {
  const FlatWall floor = floor_wall();
  const FlatWall lid = lid_wall(field.box.height);
  const std::vector<Index>& members = grid.members();
  const int bands = grid.slabs();
#pragma omp parallel num_threads(threads)
  {
    PairBatch batch;  // per thread
    BandPass pass(s, list, field, floor, lid, dt, batch);
    for (int phase = 0; phase < 2; ++phase) {
      // bands of one parity; the implicit barrier of `omp for` ends the phase
#pragma omp for schedule(dynamic, 1)
      for (int b = phase; b < bands; b += 2) {
        const Index end = grid.slab_begin(b + 1);
        for (Index k = grid.slab_begin(b); k < end; ++k) pass.owner(members[k]);
        pass.finish();
      }
    }
  }
}

}  // namespace impactdem::bed
