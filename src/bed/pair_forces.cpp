#include "bed/pair_forces.hpp"

#include <algorithm>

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
  void apply(int c, Owner& o);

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

void BandPass::owner(Index i) {
  const Index begin = list_.offset[i], end = list_.offset[i + 1];
  if (queued_ == kCapacity || b_.size + std::min<Index>(end - begin, kCapacity) > kCapacity) flush(false);
  const Vec3 xi = s_.x[i], vi = s_.v[i], wi = s_.w[i];
  const double ri = s_.radius[i];
  Owner& o = queue_[queued_++];
  o = {i, Vec3::Zero(), Vec3::Zero(), b_.size};
  const ContactParams& p = field_.contact;
  if (field_.floor_on)
    add_wall_contact(p, floor_, xi, ri, vi, wi, dt_, s_.floor_spring[i], s_.floor_touch[i], o.f, o.t);
  if (field_.lid_on) add_wall_contact(p, lid_, xi, ri, vi, wi, dt_, s_.lid_spring[i], s_.lid_touch[i], o.f, o.t);
  // Coarse filter before the exact test ξ_n > 0 of the kernel: skip the
  // evaluator when |x_ij|² ≥ (R_i + R_j)² (1 + 1e-12), far outside rounding.
  constexpr double filter = 1.0 + 1e-12;
  for (Index chunk = begin; chunk < end; chunk += kCapacity) {
    const Index stop = std::min<Index>(end, chunk + kCapacity);
    if (b_.size + (stop - chunk) > kCapacity) {  // only an owner with > kCapacity pairs
      queue_[queued_ - 1].end = b_.size;
      flush(true);
    }
    const int first = b_.size;
    int m = first;
    for (Index q = chunk; q < stop; ++q) {
      const Index j = list_.partner[q];
      // x_ij = x_i − x_j, nearest periodic images
      const Vec3 dx = field_.box.separation(xi, s_.x[j]);
      const double reach = ri + s_.radius[j];
      const double d2 = dx.squaredNorm();
      slot_[m] = q;
      partner_[m] = j;
      for (int d = 0; d < 3; ++d) b_.dx[d][m] = dx[d];
      const bool candidate = (d2 < reach * reach * filter) & (d2 > 0.0);
      m += candidate;
      // not a candidate: not in contact; a contact that ended deletes its spring
      if (!candidate && list_.touching[q]) {
        list_.spring[q].setZero();
        list_.touching[q] = 0;
      }
    }
    for (int c = first; c < m; ++c) {
      const Index j = partner_[c];
      const Vec3& spring = list_.spring[slot_[c]];
      b_.ri[c] = ri;
      b_.rj[c] = s_.radius[j];
      for (int d = 0; d < 3; ++d) {
        b_.vi[d][c] = vi[d];
        b_.wi[d][c] = wi[d];
        b_.vj[d][c] = s_.v[j][d];
        b_.wj[d][c] = s_.w[j][d];
        b_.spring[d][c] = spring[d];
      }
    }
    b_.size = m;
  }
  queue_[queued_ - 1].end = b_.size;
}

// Batch entry c of owner o: F_i, τ_i into o; −F_i, τ_j onto j; the spring
// back into the list.
inline void BandPass::apply(int c, Owner& o) {
  const Index q = slot_[c], j = partner_[c];
  const bool in = b_.contact[c] != 0.0;
  if (in || list_.touching[q]) list_.spring[q] = Vec3(b_.spring[0][c], b_.spring[1][c], b_.spring[2][c]);
  list_.touching[q] = in;
  if (!in) return;
  const Vec3 f(b_.force[0][c], b_.force[1][c], b_.force[2][c]);
  o.f += f;
  o.t += Vec3(b_.torque_i[0][c], b_.torque_i[1][c], b_.torque_i[2][c]);
  // on j: −F_i and τ_j
  s_.f[j] -= f;
  s_.t[j] += Vec3(b_.torque_j[0][c], b_.torque_j[1][c], b_.torque_j[2][c]);
}

void BandPass::flush(bool last_owner_open) {
  if (b_.size > 0) evaluate_pairs(b_, field_.contact, dt_);
  int c = 0;
  for (int k = 0; k < queued_; ++k) {
    Owner& o = queue_[k];
    for (; c < o.end; ++c) apply(c, o);
    if (k + 1 < queued_ || !last_owner_open) {
      s_.f[o.i] += o.f;
      s_.t[o.i] += o.t;
    }
  }
  if (last_owner_open) {  // it goes on in the next batch
    queue_[0] = queue_[queued_ - 1];
    queue_[0].end = 0;
    queued_ = 1;
  } else {
    queued_ = 0;
  }
  b_.size = 0;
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
