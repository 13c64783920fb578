#pragma once
// The overlap guard (docs/model.md "Validity"): a run stops when an overlap
// ξ_n exceeds kMaxOverlapFraction of the radius it is measured against —
// the smaller radius of the contact (ARKODE), the smallest radius of the
// scene (the fixed-step few-body loop), the grain radius (bed and impact).
// The linear law means nothing that deep.
#include <string>

namespace impactdem {

inline constexpr double kMaxOverlapFraction = 0.5;

// The deepest allowed overlap against `radius` [m]: kMaxOverlapFraction · R.
inline double overlap_limit(double radius) { return kMaxOverlapFraction * radius; }

// ξ_n > kMaxOverlapFraction · R: the guard trips.
inline bool overlap_too_deep(double overlap, double radius) { return overlap > overlap_limit(radius); }

// "of <ξ> m exceeds <fraction> of the grain radius (<R> m)", the tail of the
// bed's and the impact's overlap stop ("step N: an overlap " + this).
std::string overlap_past_grain_limit(double overlap, double grain_radius);

}  // namespace impactdem
