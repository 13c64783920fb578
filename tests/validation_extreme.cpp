// Stiff and extreme single contacts (docs/model.md, "Validity"): each either runs with a
// bounded error (restitution inside the band derived for its Δt) or stops
// with the guard's message. Verlet runs at the recommended Δt_safe.
#include <gtest/gtest.h>

#include <cmath>

#include "fewbody/integrate.hpp"
#include "guards/overlap_guard.hpp"
#include "physics/closed_forms.hpp"
#include "physics/sphere.hpp"
#include "physics/stability.hpp"
#include "validation/verlet_band.hpp"

using namespace impactdem;

namespace {

struct Extreme {
  const char* name;
  double kn, gamma_n, mu, speed, mass_ratio, tangential;  // tangential: v_t/v_n against a wall (0: binary)
};

FewBodySystem binary_system(const Extreme& x) {
  FewBodySystem sys;
  sys.contact.kn = x.kn;
  sys.contact.ks = x.kn;
  sys.contact.gamma_n = x.gamma_n;
  sys.contact.mu = x.mu;
  sys.gravity = Vec3::Zero();
  const double r = 1e-3, m = sphere_mass(r, 200.0);
  for (double mass : {m, m * x.mass_ratio}) {
    // the heavy partner keeps R = 1 mm (its density carries the ratio)
    sys.radius.push_back(r);
    sys.mass.push_back(mass);
    sys.inertia.push_back(sphere_inertia(mass, r));
  }
  if (x.tangential > 0.0) {  // one grain against a wall instead
    sys.radius.pop_back();
    sys.mass.pop_back();
    sys.inertia.pop_back();
    sys.walls.push_back({Vec3::Zero(), Vec3::UnitZ()});
  }
  return sys;
}

FewBodyState binary_state(const Extreme& x, const FewBodySystem& sys) {
  FewBodyState s;
  const double gap = 1e-7;
  if (x.tangential > 0.0) {
    s.x = {Vec3(0, 0, sys.radius[0] + gap)};
    s.v = {Vec3(x.tangential * x.speed, 0, -x.speed)};
    s.w = {Vec3::Zero()};
  } else {
    s.x = {Vec3(0, 0, 0), Vec3(0, 0, 2e-3 + gap)};
    s.v = {Vec3::Zero(), Vec3(0, 0, -x.speed)};
    s.w = {Vec3::Zero(), Vec3::Zero()};
  }
  return s;
}

}  // namespace

class ExtremeCase : public ::testing::TestWithParam<Extreme> {};

TEST_P(ExtremeCase, RunsWithBoundedErrorOrStopsWithAMessage) {
  const Extreme& x = GetParam();
  const FewBodySystem sys = binary_system(x);
  const FewBodyState init = binary_state(x, sys);
  const double m_eff = sys.lightest_effective_mass();
  const StabilityLimit lim = stability_limit(sys.contact, m_eff);
  IntegratorSettings s;
  s.dt = lim.dt_safe;
  IntegrateOptions io;
  io.duration = 1e-7 / x.speed + 1.5 * closed_form::contact_duration(sys.contact, m_eff);
  io.record_samples = false;
  const FewBodyResult r = integrate_verlet(sys, init, s, io);
  const double xi_max = closed_form::max_overlap(sys.contact, x.speed, m_eff);
  if (overlap_too_deep(xi_max, 1e-3)) {
    // Too deep for the linear law: the guard must stop it, naming the overlap.
    ASSERT_TRUE(r.failure) << x.name;
    EXPECT_NE(r.failure->message.find("overlap"), std::string::npos) << r.failure->message;
    return;
  }
  ASSERT_FALSE(r.failure) << x.name << ": " << r.failure->message;
  ASSERT_EQ(r.contacts.size(), 1u);
  ASSERT_TRUE(r.contacts[0].ended());
  const VerletBand band = verlet_restitution_band(sys.contact, m_eff, s.dt);
  EXPECT_GE(r.contacts[0].restitution(), band.lo) << x.name;
  EXPECT_LE(r.contacts[0].restitution(), band.hi) << x.name;
  EXPECT_LE(r.energy_final, r.energy_initial * (1.0 + 1e-12)) << x.name;
  if (x.tangential > 0.0) {
    // Coulomb: the tangential impulse never exceeds μ times the normal one.
    const double jt = std::abs(init.v[0].x() - r.final_state.v[0].x());
    const double jn = std::abs(r.final_state.v[0].z() - init.v[0].z());
    EXPECT_LE(jt, x.mu * jn * (1.0 + 1e-9) + 1e-15) << x.name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Verlet, ExtremeCase,
    ::testing::Values(Extreme{"stiff_kn_1e7", 1e7, 0.6, 0.1, 0.5, 1.0, 0.0},
                      Extreme{"speed_100_soft", 1e3, 0.6, 0.1, 100.0, 1.0, 0.0},
                      Extreme{"speed_100_stiff", 1e7, 0.6, 0.1, 100.0, 1.0, 0.0},
                      Extreme{"mass_ratio_1e6", 1e3, 0.6, 0.1, 0.5, 1e6, 0.0},
                      Extreme{"gamma_0_99", 1e3, 0.99, 0.1, 0.5, 1.0, 0.0},
                      Extreme{"mu_0_oblique", 1e3, 0.6, 0.0, 0.5, 1.0, 1.0},
                      Extreme{"mu_10_oblique", 1e3, 0.6, 10.0, 0.5, 1.0, 0.3}),
    [](const auto& info) { return std::string(info.param.name); });
