#pragma once
// One factory per scheme unit (registry.cpp collects them).
#include <memory>

#include "schemes/scheme.hpp"

namespace impactdem::schemes {

std::unique_ptr<Scheme> make_euler();
std::unique_ptr<Scheme> make_symplectic_euler();
std::unique_ptr<Scheme> make_velocity_verlet();
std::unique_ptr<Scheme> make_position_verlet();
std::unique_ptr<Scheme> make_beeman();
std::unique_ptr<Scheme> make_gear(int order);  // 3, 4, 5
std::unique_ptr<Scheme> make_rk4();
std::unique_ptr<Scheme> make_forest_ruth();
std::unique_ptr<Scheme> make_omelyan();

}  // namespace impactdem::schemes
