#pragma once
// Broad search, step 2: a half Verlet list with a skin. Every pair closer
// than the cutoff r_c = 2 R_max + skin appears once, *stored* with the
// particle of the lower *index* (its row: the pair lies where that particle
// lies in memory, so a particle's slots are all evaluated by the time the
// sweep has passed it, engine/fused_pass.hpp) and *oriented* by the lower
// *id*: owner[p], the evaluator's "i", is the lower id of the two, so the
// pair's orientation — and with it the evaluator's bits and the sign of its
// spring — never depends on the particles' order in memory.
// The list stays valid until some particle has moved more than skin/2 since
// the build (two particles approach by at most twice that).
//
// Per pair slot p (CSR over rows: offset[i] ≤ p < offset[i+1] are the slots
// stored with particle i, paired with particles of higher index):
//   owner[p]     the evaluator's i: the one of the two with the lower id
//   partner[p]   the evaluator's j, the other one (other(p, k) = the one of
//                the two that is not k)
//   spring[d][p] component d of the tangential spring ξ_s of the contact
//                (i = owner), the history; zero when not touching
//   max_overlap[p]  ξ_m of the contact (the law's plastic state), only for a
//                law that keeps it (keeps_max_overlap; Walton–Braun): else
//                empty; zero when not touching
//   touching[p]  1 if the pair was in contact at the last force evaluation
// The per-slot arrays are padded to a whole number of kSlotBlock slots with
// self-pairs (owner = partner = 0: distance 0, never a contact) so the pair
// kernels evaluate whole vectors; pairs() is the real count.
//
// The reverse index: the slots stored with a lower-index particle where
// particle j is the other one, incoming[incoming_offset[j] ..
// incoming_offset[j+1]), in ascending slot order. With it each particle sums
// its own forces (engine/pair_forces.hpp; the pair kernels store each
// slot's force as the force on the particle it is stored with).
#include <array>
#include <cstdint>
#include <vector>

#include "engine/bed_state.hpp"
#include "engine/cell_grid.hpp"
#include "engine/periodic_box.hpp"

namespace impactdem::bed {

// Contact history by particle id, independent of indices: for each owner id
// the (partner id, spring, ξ_m) of every pair that was touching. It is what
// a rebuild, a spatial sort and a checkpoint carry.
struct ContactHistory {
  std::vector<Index> offset;      // by owner id, size N+1
  std::vector<Index> partner_id;
  std::vector<Vec3> spring;
  std::vector<double> max_overlap;  // ξ_m [m] beside each spring, or empty (a law without it)
  std::size_t size() const { return partner_id.size(); }
};

class NeighborList {
 public:
  // Builds the list from positions `x` (wrapped into the box) and the ids.
  // Springs start at zero; call restore() to bring the history back.
  void build(const std::vector<Vec3>& x, const std::vector<Index>& id, const CellGrid& grid,
             const PeriodicBox& box, double cutoff, int threads);

  ContactHistory history(const std::vector<Index>& id) const;
  // Attaches `h` (keyed by ids) to the current slots. Returns the number of
  // history entries that found no slot (0 when the list is valid).
  std::size_t restore(const ContactHistory& h, const std::vector<Index>& id, int threads);

  static constexpr Index kSlotBlock = 16;  // the widest kernel's slots per iteration (2 × 8, pair_kernel_avx512.cpp)

  Index owners() const { return static_cast<Index>(offset.size()) - 1; }
  std::size_t pairs() const { return pairs_; }
  // The largest index distance of a listed pair (0 if none): particle i's
  // slots in other rows lie in the rows of i − max_span() … i − 1.
  Index max_span() const { return max_span_; }
  Index padded_slots() const { return static_cast<Index>(partner.size()); }
  Vec3 spring_at(Index p) const { return Vec3(spring[0][p], spring[1][p], spring[2][p]); }
  // The particle of slot p that is not k (k one of its two).
  Index other(Index p, Index k) const { return owner[p] ^ partner[p] ^ k; }
  std::size_t bytes() const;

  double cutoff = 0.0;
  bool keeps_max_overlap = false;  // the law keeps ξ_m per contact (set before build)
  std::vector<Index> offset;  // owners()+1 (rows, by index)
  std::vector<Index> owner, partner;
  std::array<std::vector<double>, 3> spring;
  std::vector<double> max_overlap;
  std::vector<std::uint8_t> touching;
  std::vector<Index> incoming_offset;  // owners()+1
  std::vector<Index> incoming;         // slots, by the higher-index particle

 private:
  // The build's steps, in order (neighbor_list.cpp).
  int search_partners(const std::vector<Vec3>& x, const CellGrid& grid, const PeriodicBox& box, int threads);
  Index lay_out_rows(Index n);
  void fill_slots(const std::vector<Index>& id, Index padded, int ranges, int threads);
  void index_incoming();

  std::vector<std::vector<Index>> scratch_;  // per owner range: its rows' partners, in row order
  std::vector<Index> scratch_count_;         // per particle: its row's length; then the reverse index's fill pointer
  std::size_t pairs_ = 0;
  Index max_span_ = 0;
};

}  // namespace impactdem::bed
