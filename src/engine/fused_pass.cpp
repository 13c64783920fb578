#include "engine/fused_pass.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/thread_share.hpp"

namespace impactdem::bed {
namespace {

// The first slot stored with a lower-index particle where particle i is
// the other one (the reverse index is ascending), or `none`.
inline Index first_incoming(const NeighborList& l, Index i, Index none) {
  const Index b = l.incoming_offset[i];
  return b < l.incoming_offset[i + 1] ? l.incoming[b] : none;
}

}  // namespace

FusedResult fused_pass(BedState& s, NeighborList& list, const ForceField& field, double dt_spring, PairKernel kernel,
                       PairForces& out, const FusedClosing& closing, int threads, Index chunk) {
  const Index n = s.size();
  const Index slots = list.padded_slots();
  out.resize(slots);
  const PairSlots view = pair_slots(s, list, field, out);
  const ParticleForceSum sum(s, list, out, field, dt_spring);
  const auto block_start = [&](Index i) { return list.offset[i] / NeighborList::kSlotBlock * NeighborList::kSlotBlock; };
  chunk = std::max<Index>(1, chunk);
  // the padding slots are self-pairs of particle 0 (neighbor_list.hpp): it
  // is read by the last block, so it is closed after the barrier
  const Index padding_reads = static_cast<Index>(list.pairs()) < slots ? 0 : -1;
  double max_d2 = 0.0, lowest = 1e300, highest = -1e300, deepest = 0.0;
  int bad = 0;
  // min and max are exact: none of the reductions depends on the order
#pragma omp parallel num_threads(threads) reduction(max : max_d2, highest, deepest) reduction(min : lowest) \
    reduction(| : bad)
  {
    // this thread's particles and the slots they own (block-aligned, as
    // evaluate_pairs cuts them: the ranges tile [0, slots))
    const IndexRange mine = thread_share(n);
    const Index sb = mine.begin == 0 ? 0 : block_start(mine.begin);
    const Index se = mine.end == n ? slots : block_start(mine.end);
    static thread_local std::vector<Index> after_barrier;  // kept between calls: no allocation per step
    after_barrier.clear();
    // (always inlined: called out of line it reloads every array pointer per particle)
    const auto close = [&](Index i) __attribute__((always_inline)) {
      sum.add(i);
      kick_one(s, i);  // closing kick of this step
      if (closing.drift) {
        kick_one(s, i);  // opening kick of the next
        const double d2 = drift_one(s, field, closing.dt, closing.new_radius, i);
        max_d2 = std::max(max_d2, d2);
        bad |= !(d2 < 1e300);
        reach(s, i, lowest, highest);
      }
    };
    Index done = sb;          // slots [sb, done) evaluated
    Index next = mine.begin;  // the first particle not yet closed or set aside
    // closes particles in order while their slots are evaluated; sets aside
    // those that share a slot with another thread. The slots that touch
    // particle i are its row [offset_i, offset_{i+1}) and slots in the rows
    // of lower-index particles (neighbor_list.hpp): all evaluated once the
    // sweep has passed its row.
    // (from mine.begin + max_span on, every such slot is in this thread's rows)
    const Index checked_below = static_cast<Index>(std::min<long>(mine.end, static_cast<long>(mine.begin) + list.max_span()));
    const auto close_ready = [&]() __attribute__((always_inline)) {
      for (; next < mine.end; ++next) {
        const Index row_end = list.offset[next + 1];
        if (row_end > se || (next < checked_below && first_incoming(list, next, sb) < sb) || next == padding_reads) {
          after_barrier.push_back(next);
        } else if (row_end <= done) {
          close(next);
        } else {
          break;
        }
      }
    };
    for (Index c = mine.begin; c < mine.end;) {
      c = std::min<Index>(mine.end, c + chunk);
      const Index upto = c == mine.end ? se : std::max(done, block_start(c));
      if (upto > done) deepest = std::max(deepest, kernel(view, done, upto, field.contact, dt_spring));
      done = upto;
      close_ready();
    }
    if (mine.begin == mine.end && se > sb) deepest = std::max(deepest, kernel(view, sb, se, field.contact, dt_spring));  // no particles, slots left
#pragma omp barrier
    for (const Index i : after_barrier) close(i);
  }
  FusedResult r;
  if (closing.drift) r.drift = drift_result(max_d2, bad, lowest, highest);
  r.deepest_overlap = deepest;
  return r;
}

}  // namespace impactdem::bed
