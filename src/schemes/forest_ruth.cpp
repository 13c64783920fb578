// Forest–Ruth fourth-order symplectic scheme (Forest & Ruth 1990, Physica D
// 43, 105), position form, θ = 1/(2 − 2^{1/3}) ≈ 1.3512:
//   drift θ/2, kick θ, drift (1−θ)/2, kick (1−2θ), drift (1−θ)/2, kick θ, drift θ/2
// Order 4, three force evaluations per step. Linear stability on
// x'' = −ω²x (|trace| of the one-step matrix ≤ 2): ωΔt < 1.5734.
#include <cmath>

#include "schemes/factories.hpp"
#include "schemes/splitting.hpp"

namespace impactdem::schemes {
namespace {
const SchemeInfo info{IntegratorMethod::forest_ruth, "forest_ruth", 4, 3, 15, 1.5734019, 1.5734019, true,
                      "Forest & Ruth 1990, Physica D 43, 105"};
}

std::unique_ptr<Scheme> make_forest_ruth() {
  const double th = 1.0 / (2.0 - std::cbrt(2.0));
  return std::make_unique<SplittingScheme>(
      info, std::vector<SplitOp>{{true, 0.5 * th},
                                 {false, th},
                                 {true, 0.5 * (1.0 - th)},
                                 {false, 1.0 - 2.0 * th},
                                 {true, 0.5 * (1.0 - th)},
                                 {false, th},
                                 {true, 0.5 * th}});
}

}  // namespace impactdem::schemes
