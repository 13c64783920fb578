#pragma once
// Solid-sphere volume, mass and moment of inertia (docs/model.md "Bodies").
//   V = (4/3) π R³ = π D³/6,   m = ρ V,   I = (2/5) m R²   (SI: m, kg/m³, kg, kg m²)
// Each form keeps the operation order its callers have always used, so the
// results stay bitwise those of the runs before these helpers existed: the
// grains' and few-body spheres' m = (4/3) π R·R·R ρ, the projectile's
// m = ρ π/6 · D·D·D (its scene key is the diameter).
#include <cmath>
#include <numbers>

namespace impactdem {

// V = (4/3) π R³ [m³]
inline double sphere_volume(double radius) { return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius; }

// V = π D³/6 [m³], from the diameter
inline double sphere_volume_from_diameter(double diameter) {
  return std::numbers::pi / 6.0 * diameter * diameter * diameter;
}

// m = (4/3) π R³ ρ [kg]
inline double sphere_mass(double radius, double density) {
  return 4.0 / 3.0 * std::numbers::pi * radius * radius * radius * density;
}

// m = ρ π D³/6 [kg], from the diameter (the projectile)
inline double sphere_mass_from_diameter(double diameter, double density) {
  return density * std::numbers::pi / 6.0 * diameter * diameter * diameter;
}

// V = N (4/3) π R³ of N spheres of radius R [m³], as N·4/3·π·pow(R, 3):
// the bench bed's box height (and with it the bench scene and its cached
// beds) and the stack tile's packing fractions (N = 1) depend on these bits.
inline double spheres_volume(double count, double radius) {
  return count * 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3);
}

// I = (2/5) m R² [kg m²] about any axis through the centre
inline double sphere_inertia(double mass, double radius) { return 0.4 * mass * radius * radius; }

}  // namespace impactdem
