#pragma once
// The bed's box: periodic in x and y with periods Lx, Ly; bounded below by
// the floor at z = 0 and, during growth, above by a lid at z = H. Open above
// once the lid is off: a grain that flies out is never lost (docs/bed.md "Protocol").
#include <cmath>

#include "simd/lanes.hpp"
#include "physics/vec3.hpp"

namespace impactdem::bed {

// Minimum image of one component, d − L if d > L/2, d + L if d < −L/2, on
// any lane type (the pair kernels); PeriodicBox::min_image is its T = double.
template <class T>
IMPACTDEM_LANES_INLINE T min_image(const T& d, double period) {
  const T half(0.5 * period), whole(period);
  return select(d > half, d - whole, select(d < -half, d + whole, d));
}

struct PeriodicBox {
  double lx = 0.075, ly = 0.075;  // periods [m]
  double height = 0.25;           // H: lid height during growth [m]

  // Minimum image of one component: the separation of the nearest images.
  // Valid while |d| < 1.5 L (positions are wrapped at every list build and
  // move far less than L between builds).
  static double min_image(double d, double period) { return bed::min_image<double>(d, period); }
  // x_i − x_j of the nearest images.
  Vec3 separation(const Vec3& xi, const Vec3& xj) const {
    return Vec3(min_image(xi.x() - xj.x(), lx), min_image(xi.y() - xj.y(), ly), xi.z() - xj.z());
  }
  // Into [0, L) in x and y; z untouched.
  static double wrap(double c, double period) {
    if (c >= period || c < 0.0) c -= period * std::floor(c / period);
    // c + L can round to L for a tiny negative c
    return c >= period ? 0.0 : c;
  }
  void wrap(Vec3& x) const {
    x.x() = wrap(x.x(), lx);
    x.y() = wrap(x.y(), ly);
  }
};

}  // namespace impactdem::bed
