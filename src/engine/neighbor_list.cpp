#include "engine/neighbor_list.hpp"

#include "engine/huge_pages.hpp"
#include "engine/thread_share.hpp"

#include <omp.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace impactdem::bed {

// The list in four steps: the search (each owner's partners), the rows'
// layout (offsets and storage), the slots (owner and partner by id) and the
// reverse index.
void NeighborList::build(const std::vector<Vec3>& x, const std::vector<Index>& id, const CellGrid& grid,
                         const PeriodicBox& box, double cutoff_in, int threads) {
  cutoff = cutoff_in;
  const int ranges = search_partners(x, grid, box, threads);
  const Index padded = lay_out_rows(static_cast<Index>(x.size()));
  fill_slots(id, padded, ranges, threads);
  index_incoming();
}

// Each thread of the team lists the partners of one contiguous range of
// owners (thread_share) into its own buffer, and the length of each row;
// the ranges are then read in owner order, so the list depends neither on
// the thread count nor on the team size the runtime gives (below `threads`
// with dynamic teams). Returns the number of ranges (the team size).
int NeighborList::search_partners(const std::vector<Vec3>& x, const CellGrid& grid, const PeriodicBox& box,
                                  int threads) {
  const Index n = static_cast<Index>(x.size());
  const double cut2 = cutoff * cutoff;
  const std::vector<Index>& members = grid.members();
  scratch_.resize(threads);
  scratch_count_.resize(n);
  int ranges = 1;
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    if (t == 0) ranges = omp_get_num_threads();  // read after the region's implicit barrier
    const IndexRange owners_here = thread_share(n);
    std::vector<Index>& found = scratch_[t];
    found.clear();
    std::array<int, 27> cells;
    for (Index i = owners_here.begin; i < owners_here.end; ++i) {
      const Vec3 xi = x[i];
      const int stencil_cells = grid.stencil(grid.cell_of(xi), cells);
      Index count = 0;
      for (int c = 0; c < stencil_cells; ++c) {
        for (Index k = grid.begin(cells[c]); k < grid.end(cells[c]); ++k) {
          const Index j = members[k];
          // stored with the lower index; |x_i − x_j| < r_c (nearest images)
          if (j <= i) continue;
          if (box.separation(xi, x[j]).squaredNorm() < cut2) {
            found.push_back(j);
            ++count;
          }
        }
      }
      scratch_count_[i] = count;
    }
  }
  return ranges;
}

// The rows' offsets from their lengths, and room for the per-slot arrays.
// Returns the slot count padded to whole kSlotBlocks.
Index NeighborList::lay_out_rows(Index n) {
  offset.resize(static_cast<std::size_t>(n) + 1);
  offset[0] = 0;
  long total = 0;
  for (Index i = 0; i < n; ++i) {
    total += scratch_count_[i];
    if (total > std::numeric_limits<Index>::max())
      throw std::runtime_error("neighbour list: more than 2^31 pairs");
    offset[i + 1] = static_cast<Index>(total);
  }
  pairs_ = static_cast<std::size_t>(total);
  const Index padded = static_cast<Index>((total + kSlotBlock - 1) / kSlotBlock * kSlotBlock);
  // growing arrays get new buffers on huge pages, with 1/8 to spare (the
  // list's size drifts by a few slots from build to build)
  for (auto* a : {&owner, &partner}) reserve_huge(*a, padded, padded / 8);
  for (auto& component : spring) reserve_huge(component, padded, padded / 8);
  if (keeps_max_overlap) reserve_huge(max_overlap, padded, padded / 8);
  reserve_huge(touching, padded, padded / 8);
  reserve_huge(incoming, static_cast<std::size_t>(total), static_cast<std::size_t>(total) / 8);
  return padded;
}

// The slots, range by range from the search's buffers: row i pairs i with
// its partners (higher indices) in the search's order, each oriented by id
// (the evaluator's i is the lower id); the padding is self-pairs of 0.
// Springs start at zero, nothing touching.
void NeighborList::fill_slots(const std::vector<Index>& id, Index padded, int ranges, int threads) {
  const Index n = owners();
  owner.assign(padded, 0);
  partner.assign(padded, 0);
  Index span = 0;
  // (in a full team, thread k fills the range it searched)
#pragma omp parallel for schedule(static) num_threads(threads) reduction(max : span)
  for (int k = 0; k < ranges; ++k) {
    const IndexRange rows = thread_share(n, k, ranges);
    const std::vector<Index>& found = scratch_[k];  // these rows' partners, from offset[rows.begin] on
    const Index base = offset[rows.begin];
    for (Index i = rows.begin; i < rows.end; ++i)
      for (Index m = offset[i]; m < offset[i + 1]; ++m) {
        const Index j = found[m - base];
        const bool i_lower_id = id[i] < id[j];
        owner[m] = i_lower_id ? i : j;
        partner[m] = i_lower_id ? j : i;
        span = std::max(span, j - i);
      }
  }
  max_span_ = span;
  for (auto& component : spring) component.assign(padded, 0.0);
  if (keeps_max_overlap) max_overlap.assign(padded, 0.0);
  else max_overlap.clear();
  touching.assign(padded, 0);
}

// The reverse index, a counting sort of the slots by their higher-index
// particle max(owner, partner) (ascending slot order within each).
void NeighborList::index_incoming() {
  const Index n = owners();
  incoming_offset.assign(static_cast<std::size_t>(n) + 1, 0);
  for (Index p = 0; p < offset[n]; ++p) ++incoming_offset[std::max(owner[p], partner[p]) + 1];
  for (Index j = 0; j < n; ++j) incoming_offset[j + 1] += incoming_offset[j];
  incoming.resize(offset[n]);
  std::vector<Index>& fill = scratch_count_;  // reused as the fill pointer
  std::copy(incoming_offset.begin(), incoming_offset.end() - 1, fill.begin());
  for (Index p = 0; p < offset[n]; ++p) incoming[fill[std::max(owner[p], partner[p])]++] = p;
}

ContactHistory NeighborList::history(const std::vector<Index>& id) const {
  ContactHistory h;
  if (offset.empty()) {  // never built: no history
    h.offset.assign(id.size() + 1, 0);
    return h;
  }
  const Index n = owners();
  const Index real = offset[n];
  // by owner id, each owner's entries in ascending slot order
  h.offset.assign(static_cast<std::size_t>(n) + 1, 0);
  for (Index p = 0; p < real; ++p) h.offset[id[owner[p]] + 1] += touching[p];
  for (Index k = 0; k < n; ++k) h.offset[k + 1] += h.offset[k];
  h.partner_id.resize(h.offset[n]);
  h.spring.resize(h.offset[n]);
  if (!max_overlap.empty()) h.max_overlap.resize(h.offset[n]);
  std::vector<Index> fill(h.offset.begin(), h.offset.end() - 1);
  for (Index p = 0; p < real; ++p) {
    if (!touching[p]) continue;
    const Index q = fill[id[owner[p]]]++;
    h.partner_id[q] = id[partner[p]];
    h.spring[q] = spring_at(p);
    if (!max_overlap.empty()) h.max_overlap[q] = max_overlap[p];
  }
  return h;
}

std::size_t NeighborList::restore(const ContactHistory& h, const std::vector<Index>& id, int threads) {
  const Index n = owners();
  long found = 0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(+ : found)
  for (Index i = 0; i < n; ++i) {
    for (Index p = offset[i]; p < offset[i + 1]; ++p) {
      const Index oid = id[owner[p]], pid = id[partner[p]];
      for (Index q = h.offset[oid]; q < h.offset[oid + 1]; ++q) {
        if (h.partner_id[q] == pid) {
          for (int d = 0; d < 3; ++d) spring[d][p] = h.spring[q][d];
          if (!max_overlap.empty() && !h.max_overlap.empty()) max_overlap[p] = h.max_overlap[q];
          touching[p] = 1;
          ++found;
          break;
        }
      }
    }
  }
  return h.size() - static_cast<std::size_t>(found);
}

std::size_t NeighborList::bytes() const {
  std::size_t b = (offset.capacity() + owner.capacity() + partner.capacity() + incoming_offset.capacity() +
                   incoming.capacity() + scratch_count_.capacity()) *
                      sizeof(Index) +
                  touching.capacity();
  for (const auto& component : spring) b += component.capacity() * sizeof(double);
  b += max_overlap.capacity() * sizeof(double);
  for (const auto& s : scratch_) b += s.capacity() * sizeof(Index);
  return b;
}

}  // namespace impactdem::bed
