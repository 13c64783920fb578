// Position Verlet (the leapfrog in drift–kick–drift form):
//   q_{n+½} = q_n + Δt/2 u_n,          s likewise with r(q_n, u_n, s_n)
//   u_{n+1} = u_n + Δt a(q_{n+½}, u_n, s_{n+½})
//   q_{n+1} = q_{n+½} + Δt/2 u_{n+1},  s likewise
// Order 2, one force evaluation per step (at the half-step positions and
// the start-of-step velocities), stable for ωΔt < 2.
#include "schemes/factories.hpp"
#include "schemes/splitting.hpp"

namespace impactdem::schemes {
namespace {
const SchemeInfo info{IntegratorMethod::position_verlet, "position_verlet", 2, 1, 9, 2.0, 2.0, true,
                      "Tuckerman, Berne & Martyna 1992, J. Chem. Phys. 97, 1990 (position form)"};
}

std::unique_ptr<Scheme> make_position_verlet() {
  return std::make_unique<SplittingScheme>(info,
                                           std::vector<SplitOp>{{true, 0.5}, {false, 1.0}, {true, 0.5}});
}

}  // namespace impactdem::schemes
