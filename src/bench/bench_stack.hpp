#pragma once
// The geometry of the bench's stacked bed (bench/bench.hpp, docs/performance.md,
// "The bench beds"): k copies of one settled tile of n grains, one on
// top of the other, without overlap, and with the velocities that close the
// gaps between them in a known number of steps.
//
//   - the tile's n grains sorted by height (ties by index); its lowest
//     n − c grains are its *bed*, the top c = round((1 − q) n) its *crust*
//     (the rough surface that would hold the next copy high above most of
//     the surface; q = the stack quantile);
//   - copy i = 0 … k−1 is the tile's bed lifted by i Δz, with ids i n + id:
//     Δz the least lift at which a copy overlaps the one below nowhere
//     (fit_above), so the worst pair just touches and elsewhere a gap of up
//     to ≈ 2R is left;
//   - the *cap* is the tile's top k c grains (its own surface, k crusts'
//     worth), lifted by the same rule to sit on the top copy, with the k c
//     crust ids (copy by copy, each copy's crust in height order): every id
//     0 … k n − 1 once, and the stack ends in the tile's own surface;
//   - the closing distances: at a lift of Δz the interfaces are looser than
//     the bulk; a copy's grains fill (their volume)/(φ_b A) of height at the
//     tile's bulk packing fraction φ_b over the box's area A, so each
//     interface has D = Δz − that height to close (the cap its own D_cap,
//     counted from the cut plane of its bottom, a bulk cut), and part p of
//     the stack must come down by p D (the cap by (k − 1) D + D_cap) —
//     the relaxation (bench/bench.cpp) drives every part down by its
//     distance at once, so the k interfaces close together instead of in a
//     cascade of free falls (copy i would land at √(2 g i gap), the top one
//     after 3× the first one's fall time: ≈ 8600 steps of 5 µs at 1 mm).
// A pure function of the tile.
#include <cstdint>
#include <vector>

#include "engine/bed_state.hpp"
#include "engine/periodic_box.hpp"

namespace impactdem::bed {

// How the grains `upper` of a tile sit on its grains `lower` when `upper`
// is lifted by `lift` and `lower` by `lower_lift` (index sets into one state).
struct StackFit {
  double lift = 0.0;      // least lift of `upper` with no overlap, + 10⁻³ R_max clearance [m]
  double mean_gap = 0.0;  // mean empty height between the two surfaces at that lift (below) [m]
};

// lift: for every pair (i ∈ lower, j ∈ upper) at lateral distance ρ < R_i + R_j
// (nearest periodic images), z_j + lift ≥ z_i + lower_lift + √((R_i + R_j)² − ρ²).
// Only the lower set's top band and the upper set's bottom band (4 R_max
// thick) are searched; a pair outside them is ≥ 2 R_max apart once the lift is
// ≥ top(lower) + lower_lift − bottom(upper) − 2 R_max, which is taken as a floor.
// mean_gap: on a lateral grid of spacing R_max/2, the mean of (lowest point of
// the upper set's spheres) − (highest point of the lower set's) over the
// points both cover: how far the upper set falls, on average, to lie flush.
StackFit fit_above(const BedState& tile, const std::vector<Index>& lower, double lower_lift,
                   const std::vector<Index>& upper, const PeriodicBox& box);

struct TileStack {
  BedState state;                 // k n grains, copy by copy, then the cap; at rest, x_ref = x
  std::vector<int> part;          // per grain: its copy 0 … k−1, or k for the cap
  std::vector<double> closing;    // per part: how far it must come down [m] (0 for copy 0)
  Index crust = 0;                // c, grains per copy that went to the cap
  StackFit copy_fit;              // a copy on the one below (lift = Δz)
  StackFit cap_fit;               // the cap on the top copy (lift counted from the tile's own place)
  double bulk_fraction = 0.0;     // φ_b of the tile: grain volume / volume in its bulk band
};

// Throws std::invalid_argument unless k ≥ 2, 0.5 ≤ q ≤ 1 and k c ≤ n.
TileStack stack_tile(const BedState& tile, const PeriodicBox& box, std::int64_t copies, double quantile);

}  // namespace impactdem::bed
