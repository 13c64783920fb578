// Velocity Verlet (Swope et al. 1982), kick–drift–kick:
//   u_{n+½} = u_n + Δt/2 a_n
//   q_{n+1} = q_n + Δt u_{n+½},   s_{n+1} = s_n + Δt r(q_n, u_{n+½}, s_n)
//   a_{n+1} = a(q_{n+1}, u_{n+½}, s_{n+1})        (velocity-dependent parts at the half step)
//   u_{n+1} = u_{n+½} + Δt/2 a_{n+1}
// Order 2, one force evaluation per step (the last one is reused by the next
// step's first kick), stable for ωΔt < 2. This unit is the model-problem
// form; few-body runs with method = "verlet" use fewbody/verlet_integrator.cpp
// (the same update; there the spring moves inside the force evaluation with
// r(q_{n+1}, u_{n+½}), docs/verlet.md).
#include "schemes/factories.hpp"
#include "schemes/splitting.hpp"

namespace impactdem::schemes {
namespace {
const SchemeInfo info{IntegratorMethod::verlet, "verlet", 2, 1, 15, 2.0, 2.0, true,
                      "Swope, Andersen, Berens & Wilson 1982, J. Chem. Phys. 76, 637"};
const SchemeInfo lagged_info{IntegratorMethod::verlet, "verlet_lagged_spring", 2, 1, 15, 2.0, 2.0, true,
                             "velocity Verlet with s_{n+1} = s_n + Δt r(q_n, u_n, s_n) (Xue et al. 2022)"};
}

// The spring at an inconsistent time level: s_{n+1} = s_n + Δt r(q_n, u_n, s_n)
// (explicit Euler on ξ_s' = v_s) while x takes the midpoint velocity.
std::unique_ptr<Scheme> make_velocity_verlet_lagged_spring() {
  return std::make_unique<SplittingScheme>(
      lagged_info, std::vector<SplitOp>{{false, 0.5}, {true, 1.0}, {false, 0.5}}, true);
}

std::unique_ptr<Scheme> make_velocity_verlet() {
  return std::make_unique<SplittingScheme>(info,
                                           std::vector<SplitOp>{{false, 0.5}, {true, 1.0}, {false, 0.5}});
}

}  // namespace impactdem::schemes
