#include "engine/fused_pass.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "engine/particle_closing.hpp"
#include "engine/thread_share.hpp"

namespace impactdem::bed {
namespace {

// The first slot stored with a lower-index particle where particle i is
// the other one (the reverse index is ascending), or `none`.
inline Index first_incoming(const NeighborList& l, Index i, Index none) {
  const Index b = l.incoming_offset[i];
  return b < l.incoming_offset[i + 1] ? l.incoming[b] : none;
}

// The first slot of the kernel block that holds slot offset[i].
inline Index block_start(const NeighborList& l, Index i) {
  return l.offset[i] / NeighborList::kSlotBlock * NeighborList::kSlotBlock;
}

// The first slot of a thread's tail: the rows of its last max_span
// particles (block-aligned, not before its own first slot sb), the only
// rows of it that reach a higher thread's particles (a slot in another row
// lies within max_span rows below, neighbor_list.hpp).
inline Index tail_start(const NeighborList& l, IndexRange mine, Index sb) {
  const long last_span = std::max<long>(0, static_cast<long>(mine.end) - l.max_span());
  return std::max(sb, block_start(l, std::max<Index>(mine.begin, static_cast<Index>(last_span))));
}

// ready[t]: thread t has evaluated its tail; release/acquire, so its slot
// results and springs are visible to the thread that reads them. With more
// threads than flags there is no handover: every head particle waits for
// the barrier.
struct TailFlags {
  static constexpr int kMax = 64;
  std::atomic<bool> ready[kMax];
  explicit TailFlags(int threads) : on(threads <= kMax) {
    for (auto& f : ready) f.store(false, std::memory_order_relaxed);
  }
  void raise(int t) { ready[t].store(true, std::memory_order_release); }
  bool below_ready(int t) const {
    for (int u = 0; u < t; ++u)
      if (!ready[u].load(std::memory_order_acquire)) return false;
    return true;
  }
  const bool on;
};

}  // namespace

FusedResult fused_pass(BedState& s, NeighborList& list, const ForceField& field, double dt_spring, PairKernel kernel,
                       PairForces& out, const FusedClosing& closing, int threads, Index chunk, TeamBalance* balance) {
  const Index n = s.size();
  const Index slots = list.padded_slots();
  out.resize(slots);
  const PairSlots view = pair_slots(s, list, field, out);
  // what closing a particle needs (particle_closing.hpp copies it into registers per run)
  const ParticleForceSum sum(s, list, out, field, dt_spring);
  const KickDrift kd(s, field, closing.dt, closing.new_radius);
  const CloseParticles closer = particle_closer();
  chunk = std::max<Index>(1, chunk);
  // the padding slots are self-pairs of particle 0 (neighbor_list.hpp): it
  // is read by the last block, so it is closed after the barrier
  const Index padding_reads = static_cast<Index>(list.pairs()) < slots ? 0 : -1;
  TailFlags tails(threads);
  const bool handoff = tails.on;
  DriftExtremes extremes;
  double deepest = 0.0;
  if (balance) balance->begin_pass(threads, n);
  bool balanced = false;  // the team had the threads the balance splits for
  // min and max are exact: none of the reductions depends on the order
#pragma omp parallel num_threads(threads) reduction(extremes : extremes) reduction(max : deepest)
  {
    const double start = omp_get_wtime();
    DriftExtremes e;
    // this thread's particles (team_balance.hpp) and the slots they own
    // (block-aligned, as evaluate_pairs cuts them: the ranges tile [0, slots))
    const int me = omp_get_thread_num(), team = omp_get_num_threads();
    const IndexRange mine = balance ? balance->range(me, team, n) : thread_share(n);
    const Index sb = mine.begin == 0 ? 0 : block_start(list, mine.begin);
    const Index se = mine.end == n ? slots : block_start(list, mine.end);
    // kept between calls: no allocation per step
    static thread_local std::vector<Index> after_barrier, after_lower_tails;
    after_barrier.clear();
    after_lower_tails.clear();
    // particles [from, to), or listed[from..to), closed (particle_closing.hpp)
    const auto close = [&](const Index* listed, Index from, Index to) {
      if (to > from) closer(sum, kd, closing.drift, listed, from, to, e);
    };
    const auto evaluate = [&](Index from, Index to) {
      if (to > from) deepest = std::max(deepest, kernel(view, from, to, field.contact, dt_spring));
    };
    // The tail (tail_start) is evaluated first and flagged, so the next
    // thread can close its head particles early in its sweep instead of
    // after the barrier, while this one sweeps the rest.
    const bool early_tail = handoff && me + 1 < team && mine.end > mine.begin;
    const Index tail = early_tail ? tail_start(list, mine, sb) : se;
    if (early_tail) evaluate(tail, se);
    if (mine.begin == mine.end) evaluate(sb, se);  // no particles, slots left
    if (handoff) tails.raise(me);  // (raised by every thread: none waits forever)
    Index done = sb;          // slots [sb, done) evaluated (and [tail, se))
    Index next = mine.begin;  // the first particle not yet closed or set aside
    // closes particles in order while their slots are evaluated; sets aside
    // those that share a slot with another thread. The slots that touch
    // particle i are its row [offset_i, offset_{i+1}) and slots in the rows
    // of lower-index particles (neighbor_list.hpp): all evaluated once the
    // sweep has passed its row.
    // (from mine.begin + max_span on, every such slot is in this thread's rows)
    const Index checked_below = static_cast<Index>(std::min<long>(mine.end, static_cast<long>(mine.begin) + list.max_span()));
    const Index* offset = list.offset.data();
    const auto close_ready = [&]() {
      while (next < mine.end) {
        if (next >= checked_below && next != padding_reads) {
          // past the head: the run of particles whose rows are evaluated (row_end ≤ done ≤ se)
          const Index stop = static_cast<Index>(std::upper_bound(offset + next + 1, offset + mine.end + 1, done) - offset) - 1;
          close(nullptr, next, stop);
          next = stop;
          if (next == mine.end || offset[next + 1] <= se) break;  // the rest waits for more slots
        }
        const Index row_end = offset[next + 1];
        if (row_end > se || next == padding_reads) {
          after_barrier.push_back(next);  // a slot of it is another thread's to evaluate
        } else if (next < checked_below && first_incoming(list, next, sb) < sb) {
          (handoff ? after_lower_tails : after_barrier).push_back(next);  // a slot of it is in a lower thread's row
        } else if (row_end <= done) {
          close(nullptr, next, next + 1);
        } else {
          break;
        }
        ++next;
      }
    };
    // the particles set aside for the lower threads' tails, once those are
    // evaluated, as far as this thread's own slots of them are
    std::size_t waiting = 0;
    const auto close_handed_over = [&](bool wait) {
      if (waiting == after_lower_tails.size()) return;
      if (wait) {
        while (!tails.below_ready(me)) std::this_thread::yield();  // (more threads than cores)
      } else if (!tails.below_ready(me)) {
        return;
      }
      std::size_t ready = waiting;
      while (ready < after_lower_tails.size() && offset[after_lower_tails[ready] + 1] <= done) ++ready;
      close(after_lower_tails.data(), static_cast<Index>(waiting), static_cast<Index>(ready));
      waiting = ready;
    };
    for (Index c = mine.begin; c < mine.end;) {
      c = std::min<Index>(mine.end, c + chunk);
      const Index upto = std::min(tail, c == mine.end ? se : std::max(done, block_start(list, c)));
      evaluate(done, upto);
      done = upto == tail ? se : upto;
      close_ready();
      close_handed_over(false);
    }
    close_handed_over(true);
    if (balance && team == threads) balance->record(me, omp_get_wtime() - start);
    if (me == 0) balanced = team == threads;
#pragma omp barrier
    close(after_barrier.data(), 0, static_cast<Index>(after_barrier.size()));
    extremes = e;
  }
  if (balance && balanced) balance->end_pass();
  FusedResult r;
  if (closing.drift) r.drift = drift_result(extremes);
  r.deepest_overlap = deepest;
  return r;
}

}  // namespace impactdem::bed
