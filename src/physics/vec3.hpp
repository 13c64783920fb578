#pragma once
// Small fixed-size vectors. Eigen's Vector3d compiles to plain scalar code at
// -O3; the bed engine keeps its state as structure-of-arrays and builds these
// only inside the pair kernel.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

namespace impactdem {
using Vec3 = Eigen::Vector3d;
}  // namespace impactdem
