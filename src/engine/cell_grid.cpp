#include "engine/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace impactdem::bed {

void CellGrid::build(const std::vector<Vec3>& x, const PeriodicBox& box, double cutoff) {
  // The minimum image is unique only while r_c < L/2.
  if (!(2.0 * cutoff < box.lx && 2.0 * cutoff < box.ly))
    throw std::runtime_error("bed box " + std::to_string(box.lx) + " x " + std::to_string(box.ly) +
                             " m is too small for the neighbour cutoff " + std::to_string(cutoff) +
                             " m: each period must exceed twice the cutoff (2 (2R + skin))");
  const Index n = static_cast<Index>(x.size());
  const double cells_x = std::max(1.0, std::floor(box.lx / cutoff));
  const double cells_y = std::max(1.0, std::floor(box.ly / cutoff));
  if (!(cells_x * cells_y <= static_cast<double>(kMaxCellsPerLayer)))
    throw std::runtime_error("bed box " + std::to_string(box.lx) + " x " + std::to_string(box.ly) +
                             " m needs " + std::to_string(cells_x * cells_y) + " cells per layer of the cutoff " +
                             std::to_string(cutoff) + " m, more than the grid's " +
                             std::to_string(kMaxCellsPerLayer) + ": raise the grain radius or the skin, or " +
                             "shrink the box");
  nx_ = static_cast<int>(cells_x);
  ny_ = static_cast<int>(cells_y);
  cx_ = box.lx / nx_;
  cy_ = box.ly / ny_;
  cz_ = cutoff;
  double zmax = 0.0;
  for (Index i = 0; i < n; ++i) {
    if (!x[i].allFinite())
      throw std::runtime_error("bed particle at index " + std::to_string(i) +
                               " has a position that is not finite: it has no cell");
    zmax = std::max(zmax, x[i].z());
  }
  const long layers_cap = std::max<long>(1, (4L * n + 64) / (static_cast<long>(nx_) * ny_));
  const double layers = std::floor(zmax / cz_) + 1.0;
  nz_ = static_cast<int>(std::min<double>(layers, static_cast<double>(layers_cap)));

  // Cell order: the geometric index (iz·ny + iy)·nx + ix — layer by layer
  // from the floor up, each layer row by row. A particle's neighbours lie
  // within one layer (nx·ny cells, ≈ 1800 grains on the paper's box) of it
  // in memory at any bed height, so the partner window of the pair pass and
  // the sums stays inside the L2 cache (2 MiB ≈ 3,000 grains of state,
  // slots and records). An order of tiles spanning the bed's whole height
  // would put every neighbour across a tile edge a whole tile away in
  // memory (≈ 13,000 grains at 207k), beyond L2 (docs/performance.md,
  // "Cell order"). The spatial sort follows this order.
  const int nc = cell_count();

  // Stable counting sort of the particle indices by cell.
  cell_start_.assign(static_cast<std::size_t>(nc) + 1, 0);
  cell_.resize(n);
  for (Index i = 0; i < n; ++i) {
    cell_[i] = cell_of(x[i]);
    ++cell_start_[cell_[i] + 1];
  }
  for (int c = 0; c < nc; ++c) cell_start_[c + 1] += cell_start_[c];
  members_.resize(n);
  std::vector<Index> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (Index i = 0; i < n; ++i) members_[fill[cell_[i]]++] = i;
}

namespace {

// ⌊q⌋ clamped to [0, n − 1], clamped before the conversion so that no
// double outside int's range is converted (undefined behaviour); a NaN,
// which the grid's build refuses, would give 0.
int cell_index(double q, int n) {
  const double f = std::floor(q);
  if (!(f > 0.0)) return 0;
  return f >= n - 1 ? n - 1 : static_cast<int>(f);
}

}  // namespace

int CellGrid::cell_of(const Vec3& p) const {
  // ix = ⌊x/c_x⌋ clamped to [0, n_x − 1] (x is wrapped; the clamp only
  // catches x = L − ε rounding up, or x = −0); iz clamped at the floor and the cap.
  const int ix = cell_index(p.x() / cx_, nx_);
  const int iy = cell_index(p.y() / cy_, ny_);
  const int iz = cell_index(p.z() / cz_, nz_);
  return (iz * ny_ + iy) * nx_ + ix;
}

int CellGrid::stencil(int c, std::array<int, 27>& out) const {
  const int ix = c % nx_, iy = (c / nx_) % ny_, iz = c / (nx_ * ny_);
  int m = 0;
  for (int dz = -1; dz <= 1; ++dz) {
    const int z = iz + dz;
    if (z < 0 || z >= nz_) continue;
    for (int dy = -1; dy <= 1; ++dy) {
      const int y = (iy + dy + ny_) % ny_;
      for (int dx = -1; dx <= 1; ++dx) {
        const int xx = (ix + dx + nx_) % nx_;
        const int cell = (z * ny_ + y) * nx_ + xx;
        if ((nx_ < 3 || ny_ < 3) && std::find(out.begin(), out.begin() + m, cell) != out.begin() + m)
          continue;  // the same cell reached twice through the period
        out[m++] = cell;
      }
    }
  }
  return m;
}

std::size_t CellGrid::bytes() const {
  return cell_start_.capacity() * sizeof(Index) + members_.capacity() * sizeof(Index) +
         cell_.capacity() * sizeof(int);
}

}  // namespace impactdem::bed
