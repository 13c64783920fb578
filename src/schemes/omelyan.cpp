// Omelyan–Mryglod–Folk fourth-order "position-extended Forest–Ruth-like"
// scheme PEFRL (Omelyan, Mryglod & Folk 2002, Comput. Phys. Commun. 146, 188,
// eq. (20)), with
//   ξ = 0.1786178958448091, λ = −0.2123418310626054, χ = −0.06626458266981849:
//   drift ξ, kick (1−2λ)/2, drift χ, kick λ, drift 1−2(χ+ξ), kick λ,
//   drift χ, kick (1−2λ)/2, drift ξ
// Order 4, four force evaluations per step; its leading error is about 1/100
// of Forest–Ruth's. Linear stability on x'' = −ω²x: ωΔt < 2.9894.
#include "schemes/factories.hpp"
#include "schemes/splitting.hpp"

namespace impactdem::schemes {
namespace {
const SchemeInfo info{IntegratorMethod::omelyan, "omelyan", 4, 4, 15, 2.9894495, 2.9894495, true,
                      "Omelyan, Mryglod & Folk 2002, Comput. Phys. Commun. 146, 188, eq. (20) (PEFRL)"};
constexpr double xi = 0.1786178958448091, lambda = -0.2123418310626054, chi = -0.06626458266981849;
}

std::unique_ptr<Scheme> make_omelyan() {
  return std::make_unique<SplittingScheme>(info, std::vector<SplitOp>{{true, xi},
                                                                       {false, 0.5 * (1.0 - 2.0 * lambda)},
                                                                       {true, chi},
                                                                       {false, lambda},
                                                                       {true, 1.0 - 2.0 * (chi + xi)},
                                                                       {false, lambda},
                                                                       {true, chi},
                                                                       {false, 0.5 * (1.0 - 2.0 * lambda)},
                                                                       {true, xi}});
}

}  // namespace impactdem::schemes
