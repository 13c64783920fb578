// With gravity and walls off, a periodic bed conserves total momentum to
// rounding: every contact puts exactly −F_i on j (pair_forces.cpp), so only
// the roundings of the kicks change Σ m v.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/bed_engine.hpp"
#include "bed/bed_random.hpp"

using namespace impactdem;
using namespace impactdem::bed;

TEST(BedMomentum, ConservedToRoundingWithGravityAndWallsOff) {
  constexpr double R = 1e-3, m = 8.377580409572781e-07;
  BedState s;
  const int per = 9, n = per * per * per;
  s.resize(n);
  BedRandom r(3);
  const double a = 1.99e-3;  // lattice spacing < 2R: every grain starts in contact
  for (int i = 0; i < n; ++i) {
    s.id[i] = i;
    s.x[i] = Vec3((i % per) * a, ((i / per) % per) * a, (i / (per * per)) * a + 0.01) +
             1e-5 * Vec3(r.uniform(), r.uniform(), r.uniform());
    s.v[i] = 0.2 * Vec3(r.uniform() - 0.5, r.uniform() - 0.5, r.uniform() - 0.5);
    s.w[i] = 50.0 * Vec3(r.uniform() - 0.5, r.uniform() - 0.5, r.uniform() - 0.5);
    s.radius[i] = R;
    s.mass[i] = m;
    s.inertia[i] = 0.4 * m * R * R;
  }
  s.x_ref = s.x;
  EngineConfig cfg;
  cfg.field.box = {per * a, per * a, 1.0};  // periodic in x and y, open in z
  cfg.field.floor_on = false;
  cfg.field.lid_on = false;
  cfg.field.gravity_on = false;
  cfg.dt = 5e-6;
  cfg.threads = 2;
  BedEngine e(s, cfg);
  auto momentum = [&](double& scale) {
    long double p[3] = {0, 0, 0};
    scale = 0.0;
    for (Index i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) p[c] += static_cast<long double>(e.state().mass[i]) * e.state().v[i][c];
      scale += e.state().mass[i] * e.state().v[i].norm();
    }
    return Vec3(static_cast<double>(p[0]), static_cast<double>(p[1]), static_cast<double>(p[2]));
  };
  double scale0 = 0.0;
  const Vec3 p0 = momentum(scale0);
  e.start_phase();
  const int steps = 600;
  e.advance(steps);
  double scale = 0.0;
  const Vec3 p1 = momentum(scale);
  // Rounding bound: each of the 2 kicks per step rounds every v component
  // once, |δv| ≤ 2⁻⁵³ |v|; summed over grains and steps (random-sign
  // errors would give far less; this is the worst case).
  const double bound = 2.0 * steps * std::ldexp(1.0, -53) * std::max(scale, scale0) * 4.0;
  EXPECT_GT(e.counters().builds, 1) << "the run should cross list rebuilds";
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(p1[c], p0[c], bound) << "component " << c;
  // and the grains did interact: the kinetic energy changed
  double ke0 = 0, ke1 = 0;
  for (Index i = 0; i < n; ++i) {
    ke0 += 0.5 * m * s.v[i].squaredNorm();
    ke1 += 0.5 * m * e.state().v[e.state().index_of_id[s.id[i]]].squaredNorm();
  }
  EXPECT_GT(std::abs(ke1 - ke0), 0.01 * ke0);
}
