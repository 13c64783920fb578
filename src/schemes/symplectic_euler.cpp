// Symplectic (semi-implicit) Euler, kick then drift:
//   u_{n+1} = u_n + Δt a(q_n, u_n, s_n)
//   q_{n+1} = q_n + Δt u_{n+1},   s_{n+1} = s_n + Δt r(q_n, u_{n+1}, s_n)
// Order 1, one force evaluation per step, symplectic; on x'' = −ω²x the
// one-step matrix has trace 2 − (ωΔt)², stable for ωΔt < 2.
#include "schemes/factories.hpp"
#include "schemes/splitting.hpp"

namespace impactdem::schemes {
namespace {
const SchemeInfo info{IntegratorMethod::symplectic_euler, "symplectic_euler", 1, 1, 9, 2.0, 2.0, false,
                      "Hairer, Lubich & Wanner 2006, Geometric Numerical Integration, Thm VI.3.3"};
}

std::unique_ptr<Scheme> make_symplectic_euler() {
  return std::make_unique<SplittingScheme>(info, std::vector<SplitOp>{{false, 1.0}, {true, 1.0}});
}

}  // namespace impactdem::schemes
