#pragma once
// Broad search, step 1: bin particles into cubic-ish cells no smaller than
// the list cutoff r_c = 2 R_max + skin, so every pair closer than r_c lies in
// the same or adjacent cells (27-cell stencil, periodic in x and y).
//
// z is open above: the number of z layers follows the highest particle at
// each build, capped so the grid never has more than ~4 cells per particle;
// everything above the cap (a grain splashed very high) and everything below
// the floor lands in the top or bottom layer. Clamping keeps the search
// exact: two particles closer than r_c are at most one layer apart even in
// the clamped layers.
#include <array>
#include <vector>

#include "engine/bed_state.hpp"
#include "engine/periodic_box.hpp"

namespace impactdem::bed {

// The most cells one z layer may have: nx·ny = ⌊Lx/r_c⌋·⌊Ly/r_c⌋. Cell
// indices are int, and with the layer cap (≤ 4 n + 64 cells in all once
// there are several layers) a layer within this bound keeps every index and
// offset far inside int's range; a box that needs more (cells much smaller
// than the period: a tiny radius and skin in a wide box) is refused.
inline constexpr long kMaxCellsPerLayer = 1L << 24;

class CellGrid {
 public:
  // Bins `x` (positions already wrapped into [0, L) in x and y). Particles
  // are listed cell by cell in the order of the geometric cell index (layer
  // by layer, cell_grid.cpp), each cell's members in ascending particle
  // index (stable counting sort), so the grid is a pure function of
  // (x, box, cutoff). Throws std::runtime_error for a box too small for the
  // minimum image, one that needs more than kMaxCellsPerLayer cells per
  // layer, and a position that is not finite (it has no cell).
  void build(const std::vector<Vec3>& x, const PeriodicBox& box, double cutoff);

  int cell_of(const Vec3& p) const;  // geometric index (iz·ny + iy)·nx + ix
  int cell_count() const { return nx_ * ny_ * nz_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int nz() const { return nz_; }
  // Distinct cells of the stencil around cell c, in a fixed order; returns
  // how many (27, fewer at the z ends or when a period holds < 3 cells).
  int stencil(int c, std::array<int, 27>& out) const;

  // Particles of cell c: members()[begin(c) .. end(c)).
  Index begin(int c) const { return cell_start_[c]; }
  Index end(int c) const { return cell_start_[c + 1]; }
  const std::vector<Index>& members() const { return members_; }

  std::size_t bytes() const;

 private:
  double cx_ = 0, cy_ = 0, cz_ = 0;
  int nx_ = 1, ny_ = 1, nz_ = 1;
  std::vector<Index> cell_start_;  // by cell, cell_count()+1 offsets into members_
  std::vector<Index> members_;     // particle indices in cell order
  std::vector<int> cell_;          // each particle's cell (scratch)
};

}  // namespace impactdem::bed
