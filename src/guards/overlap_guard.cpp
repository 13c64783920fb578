#include "guards/overlap_guard.hpp"

#include <cstdio>

namespace impactdem {

std::string overlap_past_grain_limit(double overlap, double grain_radius) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "of %.3g m exceeds %.2g of the grain radius (%.3g m)", overlap, kMaxOverlapFraction,
                grain_radius);
  return buf;
}

}  // namespace impactdem
