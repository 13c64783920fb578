#pragma once
// Broad search, step 2: a half Verlet list with a skin. Every pair closer
// than the cutoff r_c = 2 R_max + skin appears once, owned by the particle
// with the lower *id* (so the pair's orientation — which particle is "i" in
// the contact evaluator — never depends on the particles' order in memory).
// The list stays valid until some particle has moved more than skin/2 since
// the build (two particles approach by at most twice that).
//
// Per pair slot p (CSR over owners):
//   owner[p]     index of the owner i (offset[i] ≤ p < offset[i+1])
//   partner[p]   index of the other particle j
//   spring[d][p] component d of the tangential spring ξ_s of the contact
//                (i = owner), the history; zero when not touching
//   touching[p]  1 if the pair was in contact at the last force evaluation
// The per-slot arrays are padded to a whole number of kSlotBlock slots with
// self-pairs (owner = partner = 0: distance 0, never a contact) so the pair
// kernels evaluate whole vectors; pairs() is the real count.
//
// The reverse index: the slots where particle j is the *partner*,
// incoming[incoming_offset[j] .. incoming_offset[j+1]), in ascending slot
// order. With it each particle sums its own forces (engine/pair_forces.hpp).
#include <array>
#include <cstdint>
#include <vector>

#include "engine/bed_state.hpp"
#include "engine/cell_grid.hpp"
#include "engine/periodic_box.hpp"

namespace impactdem::bed {

// Contact history by particle id, independent of indices: for each owner id
// the (partner id, spring) of every pair that was touching. It is what a
// rebuild, a spatial sort and a checkpoint carry.
struct ContactHistory {
  std::vector<Index> offset;      // by owner id, size N+1
  std::vector<Index> partner_id;
  std::vector<Vec3> spring;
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

  static constexpr Index kSlotBlock = 8;  // the widest kernel's lane count

  Index owners() const { return static_cast<Index>(offset.size()) - 1; }
  std::size_t pairs() const { return pairs_; }
  Index padded_slots() const { return static_cast<Index>(partner.size()); }
  Vec3 spring_at(Index p) const { return Vec3(spring[0][p], spring[1][p], spring[2][p]); }
  std::size_t bytes() const;

  double cutoff = 0.0;
  std::vector<Index> offset;  // owners()+1
  std::vector<Index> owner, partner;
  std::array<std::vector<double>, 3> spring;
  std::vector<std::uint8_t> touching;
  std::vector<Index> incoming_offset;  // owners()+1
  std::vector<Index> incoming;         // slots, by partner

 private:
  std::vector<std::vector<Index>> scratch_;  // per-thread partner buffers
  std::vector<Index> scratch_count_;
  std::size_t pairs_ = 0;
};

}  // namespace impactdem::bed
