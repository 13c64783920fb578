// Validation of the ARKODE reference path (docs/model.md, docs/arkode.md) against the closed
// forms of physics/closed_forms.hpp and against rigid-body identities that
// hold for any force law. Each tolerance says where it comes from.
//
// Scale of the numbers: grains R = 1 mm, ρ = 200 kg/m³ (m = 8.38e-7 kg),
// Table 1 law (k_n = k_s = 1000 N/m, γ_n = 0.6, μ = 0.1): a grain–grain
// contact lasts ≈ 82 µs, so each case below runs in milliseconds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "fewbody/arkode_integrator.hpp"
#include "fewbody/integrate.hpp"
#include "fewbody/system.hpp"
#include "physics/closed_forms.hpp"
#include "physics/sphere.hpp"
#include "scene/scene.hpp"
#include "validation/contact_cases.hpp"

namespace impactdem {
namespace {

constexpr double grain_radius = 1e-3;
constexpr double grain_density = 200.0;
constexpr double projectile_radius = 0.0075;  // diameter 1.5 cm
constexpr double projectile_density = 6394.0; // 11.3 g

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

std::string sci(double x) {
  std::ostringstream o;
  o << std::scientific << std::setprecision(3) << x;
  return o.str();
}

// A scene built directly from docs/scenes.md's structs (gravity off unless given).
struct Case {
  Scene scene;
  IntegratorSettings settings;
  IntegrateOptions options;

  Case() {
    scene.gravity = Vec3::Zero();
    settings.method = IntegratorMethod::arkode;
    options.record_samples = false;
    tol(1e-10);
  }
  // atol = rtol: the integrator scales atol per component by the scene's
  // overlap scale ℓ and contact time τ (arkode::Model::tolerances), so rtol
  // is then the relative accuracy per step of overlaps, velocities, springs.
  Case& tol(double rtol) {
    settings.rtol = rtol;
    settings.atol = rtol;
    return *this;
  }
  Case& particle(const Vec3& x, const Vec3& v, double r = grain_radius, double rho = grain_density,
                 const Vec3& w = Vec3::Zero()) {
    ParticleSpec p;
    p.position = x;
    p.velocity = v;
    p.angular_velocity = w;
    p.radius = r;
    p.density = rho;
    scene.particles.push_back(p);
    return *this;
  }
  Case& floor() {
    scene.walls.push_back(WallSpec{Vec3::Zero(), Vec3::UnitZ()});
    return *this;
  }
  ArkodeRun run(double duration) {
    options.duration = duration;
    return integrate_arkode_with_events(make_system(scene), make_initial_state(scene), settings,
                                        options);
  }
};

// Head-on pair along x: particle 0 at −x moving +x, particle 1 at +x moving
// −x, relative speed u, a gap of 1e-7 m between the surfaces.
Case head_on_pair(double u, double r0, double rho0, double r1, double rho1, double gap = 1e-7) {
  Case c;
  const double m0 = sphere_mass(r0, rho0), m1 = sphere_mass(r1, rho1);
  // centre-of-mass frame: v0 = u m1/(m0+m1), v1 = −u m0/(m0+m1)
  c.particle(Vec3(-(r0 + 0.5 * gap), 0, 0), Vec3(u * m1 / (m0 + m1), 0, 0), r0, rho0);
  c.particle(Vec3(r1 + 0.5 * gap, 0, 0), Vec3(-u * m0 / (m0 + m1), 0, 0), r1, rho1);
  return c;
}

// Sphere just above the floor z = 0, moving down at v_n and along x at v_t.
Case wall_impact(double vn, double vt = 0.0, double r = grain_radius) {
  Case c;
  c.floor();
  c.particle(Vec3(0, 0, r + 1e-7), Vec3(vt, 0, -vn), r);
  return c;
}

// One complete contact episode, with its closed-form checks.
void expect_binary_closed_forms(const ArkodeRun& run, const ContactParams& p, double m_eff,
                                double u, double tol) {
  ASSERT_FALSE(run.result.failure) << run.result.failure->message;
  ASSERT_EQ(run.result.contacts.size(), 1u);
  const ContactEpisode& ep = run.result.contacts[0];
  ASSERT_TRUE(ep.ended());
  EXPECT_LT(rel(ep.approach_speed, u), 1e-12);  // free flight before the touch is exact
  EXPECT_LT(rel(ep.restitution(), closed_form::restitution(p)), tol)
      << "e = " << ep.restitution();
  EXPECT_LT(rel(ep.t_end - ep.t_start, closed_form::contact_duration(p, m_eff)), tol)
      << "T = " << ep.t_end - ep.t_start;
  EXPECT_LT(rel(ep.max_overlap, closed_form::max_overlap(p, u, m_eff)), tol)
      << "xi_max = " << ep.max_overlap;
}

// ---------------------------------------------------------------------------
// 1. Binary impacts: restitution, duration and maximum overlap.
// With atol = rtol the error per step is ≈ rtol relative to the contact's
// scales, and it adds up over the ≈ 50–100 steps of a contact (measured:
// 1e-10 to 1e-9 at rtol 1e-10 with Dormand–Prince 5(4)); 1e-6 leaves three
// decades of margin above that sum.

TEST(arkodeBinary, EqualGrainsHeadOn) {
  const double u = 0.5;
  Case c = head_on_pair(u, grain_radius, grain_density, grain_radius, grain_density);
  const ArkodeRun run = c.run(2e-4);
  const double m = sphere_mass(grain_radius, grain_density);
  expect_binary_closed_forms(run, c.scene.contact, closed_form::effective_mass(m, m), u, 1e-6);
}

TEST(arkodeBinary, GrainAgainstProjectile) {
  // mass ratio ≈ 1.3e4: m* is within 1e-4 of the grain's mass
  const double u = 0.5;
  Case c = head_on_pair(u, grain_radius, grain_density, projectile_radius, projectile_density);
  const ArkodeRun run = c.run(2e-4);
  const double m_eff = closed_form::effective_mass(sphere_mass(grain_radius, grain_density),
                                                   sphere_mass(projectile_radius, projectile_density));
  expect_binary_closed_forms(run, c.scene.contact, m_eff, u, 1e-6);
}

TEST(arkodeBinary, SphereWall) {
  const double u = 0.5;
  Case c = wall_impact(u);
  const ArkodeRun run = c.run(2e-4);
  expect_binary_closed_forms(run, c.scene.contact, sphere_mass(grain_radius, grain_density), u, 1e-6);
}

TEST(arkodeBinary, LongFreeFlightDoesNotSkipTheContact) {
  // 10 cm of free flight first: free flight has no local error, so without
  // the step bound (a quarter of R_i + R_j at the relative speed) the steps
  // would grow until the pair passed through each other between two step ends.
  const double u = 0.5, gap = 0.1;
  Case c = head_on_pair(u, grain_radius, grain_density, grain_radius, grain_density, gap);
  const ArkodeRun run = c.run(gap / u + 2e-4);
  const double m = sphere_mass(grain_radius, grain_density);
  expect_binary_closed_forms(run, c.scene.contact, closed_form::effective_mass(m, m), u, 1e-6);
  // touch time = gap/u exactly in free flight, to the root-finder's resolution
  EXPECT_NEAR(run.result.contacts[0].t_start, gap / u, 1e-12);
}

TEST(arkodeBinary, EveryStepSampling) {
  // output interval 0: one sample per internal step (and per event restart)
  Case c = wall_impact(0.5);
  c.options.record_samples = true;
  c.options.output_interval = 0.0;
  const ArkodeRun run = c.run(2e-4);
  ASSERT_FALSE(run.result.failure);
  const auto& samples = run.result.samples;
  EXPECT_GE(static_cast<std::int64_t>(samples.size()), run.result.steps);
  EXPECT_EQ(samples.front().t, 0.0);
  EXPECT_EQ(samples.back().t, 2e-4);
  for (std::size_t k = 1; k < samples.size(); ++k) EXPECT_GT(samples[k].t, samples[k - 1].t);
}

TEST(arkodeBinary, SceneFileKeys) {
  // The same sphere–wall case written with the keys of docs/scenes.md.
  const Scene scene = load_scene_from_string(R"(
[contact]
kn = 1000.0
ks = 1000.0
gamma_n = 0.6
mu = 0.1
[gravity]
g = [0.0, 0.0, 0.0]
[integrator]
method = "arkode"
rtol = 1e-10
atol = 1e-10
[run]
duration = 2e-4
[output]
interval = 1e-5
[[wall]]
point = [0.0, 0.0, 0.0]
normal = [0.0, 0.0, 1.0]
[[particle]]
position = [0.0, 0.0, 0.0010001]
velocity = [0.0, 0.0, -0.5]
radius = 1e-3
density = 200.0
)", "arkode_wall.toml");
  IntegrateOptions opt;
  opt.duration = scene.run.duration;
  opt.output_interval = scene.output.interval;
  const FewBodySystem sys = make_system(scene);
  const FewBodyResult r = integrate(sys, make_initial_state(scene), scene.integrator, opt);
  ASSERT_FALSE(r.failure);
  ASSERT_EQ(r.contacts.size(), 1u);
  EXPECT_LT(rel(r.contacts[0].restitution(), closed_form::restitution(scene.contact)), 1e-6);
  // samples: t = 0, 1e-5, ..., 2e-4 — 21 of them, first and last included
  ASSERT_EQ(r.samples.size(), 21u);
  EXPECT_EQ(r.samples.front().t, 0.0);
  EXPECT_NEAR(r.samples[7].t, 7e-5, 1e-18);
  EXPECT_EQ(r.samples.back().t, 2e-4);
  EXPECT_EQ(r.final_time, 2e-4);
  EXPECT_GT(r.steps, 0);
  EXPECT_LT(r.energy_final, r.energy_initial);  // dissipative
}

// ---------------------------------------------------------------------------
// 2. e = 0.5 at γ_n = 0.6, independent of the speed (over three decades).
// Tolerance as in 1.; the guard (ξ_max ≤ R/2) allows up to
// v = 0.5 R ω₊ = 21.9 m/s against the wall with Table 1's k_n.

TEST(arkodeRestitution, IndependentOfSpeed) {
  for (const double u : {0.01, 1.0, 10.0}) {
    Case c = wall_impact(u);
    const double m = sphere_mass(grain_radius, grain_density);
    // long enough for the flight to the wall and the whole contact
    const ArkodeRun run = c.run(1e-7 / u + 2.0 * closed_form::contact_duration(c.scene.contact, m));
    ASSERT_FALSE(run.result.failure) << "u = " << u << ": " << run.result.failure->message;
    ASSERT_EQ(run.result.contacts.size(), 1u);
    EXPECT_NEAR(run.result.contacts[0].restitution(), 0.5, 0.5e-6) << "u = " << u;
    EXPECT_LT(rel(run.result.contacts[0].max_overlap, closed_form::max_overlap(c.scene.contact, u, m)),
              1e-6);
  }
}

TEST(arkodeRestitution, OverlapGuardStopsDeepImpact) {
  // 40 m/s: ξ_max = 9.2e-4 m > R/2 — the run must stop at ξ_n = R/2 exactly
  // (a root), keeping that state as its last sample.
  Case c = wall_impact(40.0);
  c.options.record_samples = true;
  c.options.output_interval = 1e-6;
  const ArkodeRun run = c.run(1e-4);
  ASSERT_TRUE(run.result.failure);
  EXPECT_NE(run.result.failure->message.find("overlap guard"), std::string::npos)
      << run.result.failure->message;
  EXPECT_LT(run.result.final_time, 1e-4);
  EXPECT_EQ(run.result.samples.back().t, run.result.final_time);
  const double overlap = grain_radius - run.result.final_state.x[0].z();
  // located by a root: to the root-finder's resolution
  EXPECT_NEAR(overlap, 0.5 * grain_radius, 1e-9);
}

TEST(arkodeRestitution, InitialOverlapPastTheGuardIsRefused) {
  // starts 0.6 R deep in the floor: no crossing of the guard root could ever
  // be seen, so the run must stop at t = 0 with the guard's message
  Case c;
  c.floor();
  c.particle(Vec3(0, 0, 0.4 * grain_radius), Vec3::Zero());
  const ArkodeRun run = c.run(1e-4);
  ASSERT_TRUE(run.result.failure);
  EXPECT_NE(run.result.failure->message.find("overlap guard"), std::string::npos);
  EXPECT_EQ(run.result.final_time, 0.0);
  EXPECT_EQ(run.result.samples.size(), 1u);
}

// ---------------------------------------------------------------------------
// 3. Convergence: the restitution error falls as rtol is tightened.

TEST(arkodeConvergence, RestitutionErrorFallsWithTolerance) {
  std::vector<double> err;
  for (const double rtol : {1e-4, 1e-8, 1e-12}) {
    Case c = head_on_pair(0.5, grain_radius, grain_density, grain_radius, grain_density);
    c.tol(rtol);
    const ArkodeRun run = c.run(2e-4);
    ASSERT_EQ(run.result.contacts.size(), 1u);
    err.push_back(rel(run.result.contacts[0].restitution(), closed_form::restitution(c.scene.contact)));
  }
  EXPECT_LT(err[1], err[0]) << err[0] << " " << err[1];
  EXPECT_LT(err[2], err[1]) << err[1] << " " << err[2];
  // each tightening of 1e4 gains at least two decades (the error is O(rtol)
  // up to round-off, which is ≈ 1e-14 here)
  EXPECT_LT(err[1], std::max(1e-2 * err[0], 1e-13));
  EXPECT_LT(err[2], std::max(1e-2 * err[1], 1e-13));
  RecordProperty("err_1e-4", sci(err[0]));
  RecordProperty("err_1e-8", sci(err[1]));
  RecordProperty("err_1e-12", sci(err[2]));
}

// ---------------------------------------------------------------------------
// 4. Bounce to rest on a floor: finite-time rest through the stuck mode.

TEST(arkodeRest, BouncesToRestInFiniteTime) {
  Case c = wall_impact(0.1);
  c.scene.gravity = Vec3(0, 0, -9.8);
  c.tol(1e-9);
  c.options.record_samples = true;
  c.options.output_interval = 1e-3;
  const double duration = 0.1;
  const ArkodeRun run = c.run(duration);
  ASSERT_FALSE(run.result.failure) << run.result.failure->message;

  // The floor contact enters the stuck mode at a finite time and stays: it is
  // the last event of the run.
  ASSERT_FALSE(run.events.empty());
  const ArkodeEvent& last = run.events.back();
  EXPECT_EQ(last.kind, ArkodeEventKind::enter_stuck) << to_string(last.kind);
  EXPECT_LT(last.t, 0.05);
  // a finite number of bounces (e = 0.5: touch speed halves each bounce
  // until it is small enough to stick during a contact)
  EXPECT_LT(run.result.contacts.size(), 20u);
  EXPECT_FALSE(run.result.contacts.back().ended());

  // At rest: the overlap is in the Filippov band of W = m g, and constant.
  const double m = sphere_mass(grain_radius, grain_density);
  const closed_form::Band band = closed_form::rest_band(c.scene.contact, m * 9.8);
  const double rest_overlap = grain_radius - run.result.final_state.x[0].z();
  EXPECT_GE(rest_overlap, band.lo);
  EXPECT_LE(rest_overlap, band.hi);
  for (const auto& s : run.result.samples) {
    if (s.t <= last.t) continue;
    // ξ̇_n stays at its value at the stuck entry (0 to the root tolerance)
    EXPECT_LT(std::abs(s.state.v[0].z()), 1e-12) << "t = " << s.t;
    EXPECT_NEAR(grain_radius - s.state.x[0].z(), rest_overlap, 1e-15) << "t = " << s.t;
  }
  // the rest time is where it was reached, not the end of the run
  RecordProperty("time_to_rest", sci(last.t));
  RecordProperty("bounces", std::to_string(run.result.contacts.size()));
}

TEST(arkodeRest, StackOfTwoComesToRestWithBothContactsStuck) {
  // Two grains stacked on the floor: the floor and the pair contact are stuck
  // together, s solved from the 2×2 system B s = −a₀. Each rest overlap lies
  // in the band of its own load: W = 2 m g on the floor, m g between the grains.
  Case c;
  c.floor();
  c.scene.gravity = Vec3(0, 0, -9.8);
  c.tol(1e-9);
  c.particle(Vec3(0, 0, grain_radius + 1e-8), Vec3(0, 0, -0.01));
  c.particle(Vec3(0, 0, 3.0 * grain_radius + 3e-8), Vec3(0, 0, -0.01));
  const ArkodeRun run = c.run(0.05);
  ASSERT_FALSE(run.result.failure) << run.result.failure->message;
  ASSERT_FALSE(run.events.empty());
  // the last two events leave both contacts stuck (the last one is an entry)
  EXPECT_EQ(run.events.back().kind, ArkodeEventKind::enter_stuck);
  EXPECT_LT(run.events.back().t, 0.01);
  const double m = sphere_mass(grain_radius, grain_density);
  const FewBodyState& s = run.result.final_state;
  const closed_form::Band floor_band = closed_form::rest_band(c.scene.contact, 2.0 * m * 9.8);
  const closed_form::Band pair_band = closed_form::rest_band(c.scene.contact, m * 9.8);
  const double xi_floor = grain_radius - s.x[0].z();
  const double xi_pair = 2.0 * grain_radius - (s.x[1].z() - s.x[0].z());
  EXPECT_GE(xi_floor, floor_band.lo);
  EXPECT_LE(xi_floor, floor_band.hi);
  EXPECT_GE(xi_pair, pair_band.lo);
  EXPECT_LE(xi_pair, pair_band.hi);
  // at rest: both velocities at the stuck-entry drift level
  EXPECT_LT(std::abs(s.v[0].z()), 1e-12);
  EXPECT_LT(std::abs(s.v[1].z()), 1e-12);
  // both episodes are still open at the end
  int open = 0;
  for (const auto& ep : run.result.contacts) open += !ep.ended();
  EXPECT_EQ(open, 2);
}

// ---------------------------------------------------------------------------
// 5. Sliding → rolling on a floor.

TEST(arkodeFriction, SlidingThenRolling) {
  const double v0 = 0.1, mu = 0.1, g = 9.8;
  Case c;
  c.floor();
  c.scene.gravity = Vec3(0, 0, -g);
  c.scene.contact.mu = mu;
  c.tol(1e-8);
  const double m = sphere_mass(grain_radius, grain_density);
  // at rest overlap inside the band (ξ = m g/k_n, s = 0 of the stuck mode)
  const double xi0 = m * g / c.scene.contact.kn;
  c.particle(Vec3(0, 0, grain_radius - xi0), Vec3(v0, 0, 0));
  c.options.record_samples = true;
  c.options.output_interval = 5e-4;
  const double t_star = closed_form::rolling_onset_time(v0, mu, g);
  const ArkodeRun run = c.run(2.0 * t_star);
  ASSERT_FALSE(run.result.failure) << run.result.failure->message;

  // the slip → stick switch at t* = 2 v₀/(7 μ g), within 1%
  const auto stick = std::find_if(run.events.begin(), run.events.end(), [](const ArkodeEvent& e) {
    return e.kind == ArkodeEventKind::slip_to_stick;
  });
  ASSERT_NE(stick, run.events.end());
  EXPECT_LT(rel(stick->t, t_star), 0.01) << stick->t << " vs " << t_star;

  // v(t) = v₀ − μ g t before t*, 5 v₀/7 after, within 1% (the spring's
  // stick oscillation, amplitude μg/ω_t ≈ 1.5e-5 m/s, is 2e-4 of 5v₀/7)
  int before = 0, after = 0;
  for (const auto& s : run.result.samples) {
    const double v = s.state.v[0].x();
    if (s.t < 0.98 * t_star) {
      EXPECT_LT(rel(v, v0 - mu * g * s.t), 0.01) << "t = " << s.t;
      ++before;
    } else if (s.t > 1.02 * t_star) {
      EXPECT_LT(rel(v, closed_form::rolling_speed(v0)), 0.01) << "t = " << s.t;
      // rolling: ω_y R = v
      EXPECT_LT(rel(s.state.w[0].y() * grain_radius, v), 0.01) << "t = " << s.t;
      ++after;
    }
  }
  EXPECT_GT(before, 20);
  EXPECT_GT(after, 20);
}

// ---------------------------------------------------------------------------
// 6. Oblique impact on a wall.

TEST(arkodeFriction, ObliqueImpactGrossSliding) {
  const double vn = 0.5;
  Case probe;
  const double vt = 3.0 * closed_form::gross_sliding_threshold(probe.scene.contact) * vn;
  Case c = wall_impact(vn, vt);
  const ArkodeRun run = c.run(2e-4);
  ASSERT_FALSE(run.result.failure);
  ASSERT_EQ(run.result.contacts.size(), 1u);
  ASSERT_TRUE(run.result.contacts[0].ended());
  const FewBodyState& s = run.result.final_state;
  // rigid-body Coulomb closed form; slip throughout makes it exact for the
  // compliant law too, so 1% is a loose bound (the run gives ~1e-9)
  EXPECT_LT(rel(s.v[0].x(), closed_form::sliding_impact_tangential_speed(c.scene.contact, vt, vn)), 0.01);
  EXPECT_LT(rel(s.w[0].y() * grain_radius, closed_form::sliding_impact_spin_times_radius(c.scene.contact, vn)),
            0.01);
  EXPECT_LT(rel(s.v[0].x(), closed_form::sliding_impact_tangential_speed(c.scene.contact, vt, vn)), 1e-6);
}

TEST(arkodeFriction, ObliqueImpactSticking) {
  const double vn = 0.5, vt = 0.05;
  Case c = wall_impact(vn, vt);
  c.scene.contact.mu = 10.0;
  const ArkodeRun run = c.run(2e-4);
  ASSERT_FALSE(run.result.failure);
  ASSERT_EQ(run.result.contacts.size(), 1u);
  const ContactEpisode& ep = run.result.contacts[0];
  ASSERT_TRUE(ep.ended());
  const FewBodyState& s = run.result.final_state;
  const double m = sphere_mass(grain_radius, grain_density);
  // One force acts at the contact point: m Δv_t = J_t and I Δω = r_c × J_t,
  // so ω'R = (5/2)(v_t − v_t'). Both sides come from the same run; their
  // difference is integration error, O(rtol).
  EXPECT_NEAR(s.w[0].y() * grain_radius, 2.5 * (vt - s.v[0].x()), 1e-8 * vt);
  // Coulomb: |J_t| < μ J_n, J_n = m (v_n + v_n')
  const double jt = m * std::abs(vt - s.v[0].x());
  const double jn = m * (vn + s.v[0].z());
  EXPECT_LT(jt, c.scene.contact.mu * jn);
  EXPECT_GT(jt, 0.0);
  // the normal motion does not feel the tangential force: e is the normal law's closed form
  EXPECT_LT(rel(ep.restitution(), closed_form::restitution(c.scene.contact)), 1e-6);
}

// ---------------------------------------------------------------------------
// 7. Spinning pair, head-on along x, spins about z.

TEST(arkodeFriction, MatchedSpinsNoTangentialImpulse) {
  // ω₀ = −ω₁: the surface velocities at the contact point are equal, v_s = 0
  const double u = 0.5, spin = 500.0;
  Case c = head_on_pair(u, grain_radius, grain_density, grain_radius, grain_density);
  c.scene.particles[0].angular_velocity = Vec3(0, 0, spin);
  c.scene.particles[1].angular_velocity = Vec3(0, 0, -spin);
  const ArkodeRun run = c.run(2e-4);
  ASSERT_FALSE(run.result.failure);
  ASSERT_EQ(run.result.contacts.size(), 1u);
  const FewBodyState& s = run.result.final_state;
  // no slip velocity, so the spring never moves from zero: exact up to the
  // round-off of ARKODE's dense output at the final time
  EXPECT_NEAR(s.w[0].z(), spin, 1e-13 * spin);
  EXPECT_NEAR(s.w[1].z(), -spin, 1e-13 * spin);
  EXPECT_EQ(s.v[0].y(), 0.0);
  EXPECT_EQ(s.v[1].y(), 0.0);
}

TEST(arkodeFriction, SameSenseSpinsGrossSliding) {
  // ω₀ = ω₁ = Ω: v_s = 2RΩ; gross sliding while 2RΩ > 7 μ J_n/m
  // (= 3.5 μ (1+e) u for the pair); 2RΩ = 5u is above it.
  const double u = 0.5;
  const double spin = 2.5 * u / grain_radius;
  Case c = head_on_pair(u, grain_radius, grain_density, grain_radius, grain_density);
  c.scene.particles[0].angular_velocity = Vec3(0, 0, spin);
  c.scene.particles[1].angular_velocity = Vec3(0, 0, spin);
  const ArkodeRun run = c.run(2e-4);
  ASSERT_FALSE(run.result.failure);
  ASSERT_EQ(run.result.contacts.size(), 1u);
  const ContactParams& p = c.scene.contact;
  const double m = sphere_mass(grain_radius, grain_density);
  const double inertia = 0.4 * m * grain_radius * grain_radius;
  const double jn = (1.0 + closed_form::restitution(p)) * closed_form::effective_mass(m, m) * u;
  const double drop = grain_radius * p.mu * jn / inertia;  // R μ J_n / I
  const FewBodyState& s = run.result.final_state;
  // J_n differs from the head-on (1+e) m* u by the centripetal term |v_t|²/d
  // that the friction-driven sliding adds to ξ̈_n: (0.075 m/s)²/2 mm against
  // F_n/m* ≈ 3e4 m/s², ≈ 1e-4 (measured: the drop is 5.5e-5 below) — 2e-4.
  EXPECT_LT(rel(spin - s.w[0].z(), drop), 2e-4) << spin - s.w[0].z() << " vs " << drop;
  EXPECT_LT(rel(spin - s.w[1].z(), drop), 2e-4) << spin - s.w[1].z() << " vs " << drop;
  // Angular momentum L = Σ (m x × v + I ω) about the origin: with docs/model.md's
  // lever arms |r_c| = R (not the contact point at R − ξ_n/2), the two
  // torques and the couple of ±F_s sum to −ξ_n n̂ × F_s, so L is not exactly
  // conserved: |ΔL| ≤ ξ_max ∫|F_s| dt = ξ_max μ J_n in gross sliding. The
  // run must respect that bound (measured: 0.8 of it); 1e-3 of slack for J_n.
  auto lz = [&](const FewBodyState& st) {
    double l = 0.0;
    for (int i = 0; i < 2; ++i) l += m * st.x[i].cross(st.v[i]).z() + inertia * st.w[i].z();
    return l;
  };
  const double l0 = 2.0 * inertia * spin;
  const double bound = run.result.contacts[0].max_overlap * p.mu * jn;
  EXPECT_LT(std::abs(lz(s) - l0), (1.0 + 1e-3) * bound) << lz(s) - l0 << " vs " << bound;
}

// ---------------------------------------------------------------------------
// 8. Elastic, frictionless: energy is conserved.

TEST(arkodeEnergy, ElasticConservesEnergy) {
  // A pair collides obliquely, then the struck grain bounces off the floor:
  // two contacts, rotation-free (μ = 0), gravity on, 20 ms of flight.
  Case c;
  c.floor();
  c.scene.gravity = Vec3(0, 0, -9.8);
  c.scene.contact.gamma_n = 0.0;
  c.scene.contact.mu = 0.0;
  c.tol(1e-11);
  c.particle(Vec3(0, 0, 3.0 * grain_radius), Vec3(0, 0, 0));
  c.particle(Vec3(-0.5 * grain_radius, 0, 5.1 * grain_radius), Vec3(0, 0, -0.5));
  const ArkodeRun run = c.run(0.02);
  ASSERT_FALSE(run.result.failure);
  EXPECT_GE(run.result.contacts.size(), 2u);
  // rtol 1e-11 per step, ~1e3 steps, errors of either sign: ≤ 1e-8
  EXPECT_LT(rel(run.result.energy_final, run.result.energy_initial), 1e-8)
      << run.result.energy_final << " vs " << run.result.energy_initial;
}

// ---------------------------------------------------------------------------
// 9. Implicit DIRK against explicit RK on a stiff contact.

TEST(arkodeImplicit, MatchesExplicitOnStiffContact) {
  auto restitution = [](const std::string& scheme) {
    Case c = wall_impact(0.5);
    c.scene.contact.kn = 1e7;  // contact time ≈ 1.1 µs, after a 0.2 µs flight
    c.settings.scheme = scheme;
    const ArkodeRun run = c.run(5e-6);
    EXPECT_FALSE(run.result.failure) << scheme;
    EXPECT_EQ(run.result.contacts.size(), 1u) << scheme;
    return run.result.contacts.at(0).restitution();
  };
  const double e_explicit = restitution("explicit");
  const double e_implicit = restitution("implicit");
  // both at rtol 1e-10: each within 1e-6 of the closed form, so of each other
  ContactParams p;
  p.kn = 1e7;
  EXPECT_LT(rel(e_explicit, closed_form::restitution(p)), 1e-6);
  EXPECT_LT(std::abs(e_implicit - e_explicit), 1e-6) << e_implicit << " vs " << e_explicit;
}


// ---------------------------------------------------------------------------
// Hertz–Mindlin gross sliding on a wall: the sphere slides through the whole
// contact, so the friction impulse is μ ∫|F_n| dt — |F_n|, Tsuji's damping
// pulls near the end — and Δv_t = μ∫|F_n|dt/m, Δ(ωR) = (5/2) Δv_t. ∫|F_n|
// comes from an independent RK4 quadrature of the normal motion alone (the
// wall's normal motion does not depend on the tangential one). A missed
// stick→slip switch where F_n crosses 0 once left the spring stuck at 20×
// its cap at some tolerances (v_t 0.8905 instead of 0.9163); every rtol
// must now land on the quadrature's answer. (The 10⁻⁴ margin: the contact
// sticks for its first instants, as damped Hertz starts stuck.)
TEST(arkodeHertzMindlin, GrossSlidingTakesMuTimesTheImpulseOfAbsFnAtEveryTolerance) {
  const double E = 1e7, nu = 0.3, R = 1e-3, rho = 200.0, mu = 0.1, e = 0.5, vn = 0.5, vt = 1.0;
  const double m = rho * 4.0 / 3.0 * M_PI * R * R * R, Es = E / (2.0 * (1.0 - nu * nu));
  const double alpha = 1.2728 - 4.2783 * e + 11.087 * e * e - 22.348 * std::pow(e, 3) + 27.467 * std::pow(e, 4) -
                       18.022 * std::pow(e, 5) + 4.8218 * std::pow(e, 6);
  auto fn = [&](double x, double v) {  // F_n = (4/3)E*a ξ + α√(m (4/3)E*a) ξ̇, a = √(Rξ)
    if (x <= 0.0) return 0.0;
    const double kn = 4.0 / 3.0 * Es * std::sqrt(R * x);
    return kn * x + alpha * std::sqrt(m * kn) * v;
  };
  double x = 0.0, v = vn, impulse = 0.0;
  const double h = 1e-9;
  for (int k = 0; k < 1000000 && (k == 0 || x > 0.0); ++k) {
    auto a = [&](double xx, double vv) { return -fn(xx, vv) / m; };
    const double k1x = v, k1v = a(x, v), k2x = v + h / 2 * k1v, k2v = a(x + h / 2 * k1x, v + h / 2 * k1v);
    const double k3x = v + h / 2 * k2v, k3v = a(x + h / 2 * k2x, v + h / 2 * k2v);
    const double k4x = v + h * k3v, k4v = a(x + h * k3x, v + h * k3v);
    const double x1 = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x), v1 = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    impulse += h / 2 * (std::abs(fn(x, v)) + std::abs(fn(std::max(x1, 0.0), v1)));
    x = x1, v = v1;
  }
  const double dvt = mu * impulse / m;  // 0.0838 m/s
  ASSERT_GT(dvt, 0.08);
  for (const double rtol : {1e-4, 1e-6, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12}) {
    SCOPED_TRACE(rtol);
    std::ostringstream toml;
    toml << "[contact]\nmodel = \"hertz_mindlin\"\nyoungs_modulus = 1e7\npoisson_ratio = 0.3\nrestitution = 0.5\n"
         << "mu = 0.1\n[gravity]\ng = [0.0, 0.0, 0.0]\n[integrator]\nmethod = \"arkode\"\nrtol = " << rtol
         << "\natol = 1e-16\n[run]\nduration = 2.2e-4\n[output]\ninterval = 1e-5\n[[wall]]\npoint = [0.0, 0.0, 0.0]\n"
         << "normal = [0.0, 0.0, 1.0]\n[[particle]]\nposition = [0.0, 0.0, 0.001001]\nvelocity = [" << vt
         << ", 0.0, -" << vn << "]\nradius = 1e-3\ndensity = 200.0\n";
    const Scene scene = load_scene_from_string(toml.str(), "hertz_sliding.toml");
    IntegrateOptions opt;
    opt.duration = scene.run.duration;
    opt.output_interval = scene.run.duration;
    const FewBodyResult r = integrate(make_system(scene), make_initial_state(scene), scene.integrator, opt);
    ASSERT_FALSE(r.failure);
    const double vt_after = r.final_state.v[0].x(), spin_r = r.final_state.w[0].y() * R;
    EXPECT_LT(std::abs(vt_after - (vt - dvt)) / dvt, 2e-3) << vt_after << " against " << vt - dvt;
    EXPECT_LT(std::abs(spin_r - 2.5 * dvt) / dvt, 5e-3) << spin_r << " against " << 2.5 * dvt;
  }
}

// A Zeno chatter: the groove roll-off at R/r = 1 (validation/groove_ratio1)
// with the paper's hysteretic law (γ_n = 0.6) at rtol 1e-3, without the
// energy guard, reaches a contact that opens and closes again every
// 3.4e-16 s at t ≈ 0.03 s. The run must stop there with the event-loop
// message (docs/arkode.md), not spin for ever.
TEST(arkodeEvents, ChatteringContactStopsTheRun) {
  ContactCase groove = contact_case("groove_ratio1");
  groove.system.contact.gamma_n = 0.6;
  IntegrateOptions o;
  o.duration = groove.duration;
  o.output_interval = 0.0;
  o.record_samples = false;
  o.energy_guard = false;
  IntegratorSettings s;
  s.method = IntegratorMethod::arkode;
  s.rtol = s.atol = 1e-3;
  const FewBodyResult r = integrate(groove.system, groove.initial, s, o);
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_NE(r.failure->message.find("event loop"), std::string::npos) << r.failure->message;
  EXPECT_LT(r.final_time, 0.5 * groove.duration);
}

}  // namespace
}  // namespace impactdem
