#pragma once
// Particle–wall contacts of the bed: the floor (z = 0, normal +z) always, the
// lid (z = H, normal −z) during growth only. Flat, infinite mass, no
// rotation — the same law and evaluator as every other contact (R_j → ∞,
// physics/contact_kinematics.hpp; m* = m_i, R* = R_i,
// physics/contact_history.hpp), with one history per particle and wall
// (the spring, and ξ_m where the law keeps it).
#include <cstdint>

#include "physics/contact_force.hpp"
#include "physics/contact_kinematics.hpp"
#include "physics/law_params.hpp"

namespace impactdem::bed {

struct FlatWall {
  Vec3 point;
  Vec3 normal;  // unit, into the side where the grains live
};

inline FlatWall floor_wall() { return {Vec3::Zero(), Vec3::UnitZ()}; }
inline FlatWall lid_wall(double height) { return {Vec3(0.0, 0.0, height), -Vec3::UnitZ()}; }

// Adds the wall's force and torque on particle i to (f, t). The spring is
// the contact's history; `touch` records whether the contact exists, and a
// contact that ends deletes its spring (docs/model.md "Tangential force").
inline void add_wall_contact(const ContactParams& p, const FlatWall& wall, const Vec3& x, double r,
                             const Vec3& v, const Vec3& w, double dt, Vec3& spring,
                             std::uint8_t& touch, Vec3& f, Vec3& t) {
  // ξ_n = R − (x − p)·n̂ > 0: in contact (the same expression as the kinematics)
  if ((x - wall.point).dot(wall.normal) < r) {
    const ContactKinematics k = sphere_wall_kinematics(x, r, v, w, wall.point, wall.normal);
    if (k.overlap > 0.0) {
      const ContactForce c = evaluate_contact(p, k, spring, dt);
      f += c.force_i;
      t += c.torque_i;
      touch = 1;
      return;
    }
  }
  if (touch) {
    spring.setZero();
    touch = 0;
  }
}

// The body of a wall contact (SI).
struct WallBody {
  const Vec3& x;
  double radius, mass;
  const Vec3& v;
  const Vec3& w;
};

// The same with the law law.model (not the paper's: the call above is its
// own), out of line (wall_forces.cpp). `max_overlap`: ξ_m of the contact,
// null unless the law keeps it.
void add_wall_contact(const ContactParams& paper, const LawSelection& law, const FlatWall& wall, const WallBody& b,
                      double dt, Vec3& spring, double* max_overlap, std::uint8_t& touch, Vec3& f, Vec3& t);

}  // namespace impactdem::bed
