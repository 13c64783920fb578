#pragma once
// Small fixed-size vectors. Eigen's Vector3d compiles to plain scalar code at
// -O3; the bed engine keeps its state as structure-of-arrays and builds these
// only inside the pair kernel.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

#include "simd/lanes.hpp"

namespace impactdem {
using Vec3 = Eigen::Vector3d;

// Between Eigen's vectors and the evaluators' V3<double> (simd/lanes.hpp).
inline V3<double> to_v3(const Vec3& a) { return {a.x(), a.y(), a.z()}; }
inline Vec3 to_vec3(const V3<double>& a) { return Vec3(a.x, a.y, a.z); }
}  // namespace impactdem
