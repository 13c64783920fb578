// The registry: IntegratorMethod → scheme unit.
#include <stdexcept>
#include <string>

#include "schemes/integrator_names.hpp"
#include "schemes/factories.hpp"

namespace impactdem::schemes {

std::unique_ptr<Scheme> make_scheme(IntegratorMethod method) {
  using M = IntegratorMethod;
  switch (method) {
    case M::euler: return make_euler();
    case M::symplectic_euler: return make_symplectic_euler();
    case M::verlet: return make_velocity_verlet();
    case M::position_verlet: return make_position_verlet();
    case M::beeman: return make_beeman();
    case M::gear3: return make_gear(3);
    case M::gear4: return make_gear(4);
    case M::gear5: return make_gear(5);
    case M::rk4: return make_rk4();
    case M::forest_ruth: return make_forest_ruth();
    case M::omelyan: return make_omelyan();
    case M::arkode: break;
  }
  throw std::invalid_argument("make_scheme: \"" + std::string(to_string(method)) +
                              "\" is not a fixed-step scheme");
}

const SchemeInfo& scheme_info(IntegratorMethod method) {
  // infos are static in their units; a made scheme hands out a reference to its own
  static const auto all = [] {
    std::vector<std::unique_ptr<Scheme>> v;
    for (IntegratorMethod m : fixed_step_methods()) v.push_back(make_scheme(m));
    return v;
  }();
  for (const auto& s : all)
    if (s->info().method == method) return s->info();
  throw std::invalid_argument("scheme_info: \"" + std::string(to_string(method)) + "\" is not a fixed-step scheme");
}

const std::vector<IntegratorMethod>& fixed_step_methods() {
  using M = IntegratorMethod;
  static const std::vector<M> m = {M::euler, M::symplectic_euler, M::verlet, M::position_verlet,
                                   M::beeman, M::gear3, M::gear4, M::gear5, M::rk4, M::forest_ruth,
                                   M::omelyan};
  return m;
}

}  // namespace impactdem::schemes
