#pragma once
// Geometry and relative motion of one contact (SPEC §1), the input of every
// contact evaluator. Conventions:
//   n̂      = (x_i − x_j)/|x_i − x_j|, from j to i (wall: its unit normal,
//            pointing into the side where the particle lives)
//   ξ_n    = R_i + R_j − |x_i − x_j|          (wall: R_i − (x_i − p)·n̂)
//   ξ̇_n    = −(v_i − v_j)·n̂
//   r_c,i  = −R_i n̂, r_c,j = +R_j n̂          lever arms, |r_c| = R (SPEC)
//   v_c    = (v_i + ω_i × r_c,i) − (v_j + ω_j × r_c,j)
//   v_s    = v_c − (v_c·n̂) n̂                  tangential slip velocity
//   dn̂/dt  = (v_ij − (v_ij·n̂) n̂)/|x_i − x_j| (wall: 0)
#include <cmath>

#include "physics/vec3.hpp"

namespace impactdem {

struct ContactKinematics {
  Vec3 normal;          // n̂
  double distance;      // |x_i − x_j| [m] (wall: (x_i − p)·n̂)
  double overlap;       // ξ_n [m]
  double overlap_rate;  // ξ̇_n [m/s]
  Vec3 v_slip;          // v_s [m/s]
  Vec3 lever_i;         // r_c,i [m]
  Vec3 lever_j;         // r_c,j [m] (zero for a wall)
  Vec3 normal_rate;     // dn̂/dt [1/s]
};

// Sphere i against sphere j. `dx` = x_i − x_j (already minimum-imaged in a
// periodic box). Valid for any distance > 0 (overlap may be negative).
inline ContactKinematics sphere_sphere_kinematics(const Vec3& dx, double ri, double rj,
                                                  const Vec3& vi, const Vec3& vj,
                                                  const Vec3& wi, const Vec3& wj) {
  ContactKinematics k;
  k.distance = dx.norm();
  k.normal = dx / k.distance;
  k.overlap = ri + rj - k.distance;
  const Vec3 v_ij = vi - vj;
  k.overlap_rate = -v_ij.dot(k.normal);
  k.lever_i = -ri * k.normal;
  k.lever_j = rj * k.normal;
  // v_c = v_ij + ω_i × r_c,i − ω_j × r_c,j
  const Vec3 v_c = v_ij + wi.cross(k.lever_i) - wj.cross(k.lever_j);
  k.v_slip = v_c - v_c.dot(k.normal) * k.normal;
  // dn̂/dt = (v_ij − (v_ij·n̂) n̂)/|x_ij|
  k.normal_rate = (v_ij + k.overlap_rate * k.normal) / k.distance;
  return k;
}

// Sphere i against a flat wall through `point` with unit `normal`
// (infinite mass, no rotation: R_j → ∞ in the laws).
inline ContactKinematics sphere_wall_kinematics(const Vec3& x, double r, const Vec3& v,
                                                const Vec3& w, const Vec3& point,
                                                const Vec3& normal) {
  ContactKinematics k;
  k.normal = normal;
  k.distance = (x - point).dot(normal);
  k.overlap = r - k.distance;
  k.overlap_rate = -v.dot(normal);
  k.lever_i = -r * normal;
  k.lever_j = Vec3::Zero();
  const Vec3 v_c = v + w.cross(k.lever_i);
  k.v_slip = v_c - v_c.dot(normal) * normal;
  k.normal_rate = Vec3::Zero();
  return k;
}

}  // namespace impactdem
