// Velocity Verlet on single contacts against the closed forms of
// physics/closed_forms.hpp and the discretisation band of
// validation/verlet_band.hpp (derived in docs/verlet.md).
#include <gtest/gtest.h>
#include <gsl/gsl_fit.h>

#include <cmath>

#include "bed/bed_protocol.hpp"
#include "fewbody/integrate.hpp"
#include "physics/closed_forms.hpp"
#include "validation/contact_cases.hpp"
#include "validation/verlet_band.hpp"

using namespace impactdem;

namespace {


FewBodyResult run_verlet(const ContactCase& c, double dt, const FewBodyState* init = nullptr) {
  IntegratorSettings s;
  s.dt = dt;
  IntegrateOptions io;
  io.duration = c.duration;
  io.output_interval = c.output_interval;
  io.record_samples = c.output_interval > 0.0;
  return integrate_verlet(c.system, init ? *init : c.initial, s, io);
}

double observable(const ContactCase& c, const FewBodyResult& r, const std::string& name) {
  for (const auto& o : c.observables)
    if (o.name == name) return o.measure(r);
  throw std::runtime_error("no observable " + name);
}

}  // namespace

// At the paper's 5 µs every impact phase (where the first contact step falls
// within a step) gives a restitution inside the derived band, and energy
// never increases across a dissipative contact.
class VerletBandTest : public ::testing::TestWithParam<const char*> {};

TEST_P(VerletBandTest, RestitutionInBandAndEnergyNeverIncreases) {
  const ContactCase c = contact_case(GetParam());
  const double dt = 5e-6;
  const VerletBand band = verlet_restitution_band(c.system.contact, c.system.lightest_effective_mass(), dt);
  const std::size_t mover = c.initial.v[0].squaredNorm() > 0.0 ? 0 : 1;
  for (int k = 0; k < 40; ++k) {
    FewBodyState init = c.initial;
    // Start the mover earlier along its path by a fraction of one step's travel.
    init.x[mover] -= init.v[mover] * dt * (k / 40.0);
    const FewBodyResult r = run_verlet(c, dt, &init);
    ASSERT_FALSE(r.failure) << r.failure->message;
    ASSERT_EQ(r.contacts.size(), 1u);
    const double e = r.contacts[0].restitution();
    EXPECT_GE(e, band.lo) << "phase " << k;
    EXPECT_LE(e, band.hi) << "phase " << k;
    EXPECT_LE(r.energy_final, r.energy_initial) << "phase " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Verlet, VerletBandTest,
                         ::testing::Values("binary_equal", "binary_unequal", "wall_impact"));

TEST(Verlet, GrainGrainBandIsTheIssuesBand) {
  // The issue quotes "about 0.49–0.56" for grain–grain at 5 µs; the derived
  // band must contain that and stay within ±0.03 of it.
  const ContactCase c = contact_case("binary_equal");
  const VerletBand band = verlet_restitution_band(c.system.contact, c.system.lightest_effective_mass(), 5e-6);
  EXPECT_LT(band.lo, 0.495);
  EXPECT_GT(band.lo, 0.46);
  EXPECT_GT(band.hi, 0.56);
  EXPECT_LT(band.hi, 0.59);
}

// Second order away from the switches: the elastic contact has no damping
// switch and no friction; its restitution, maximum overlap and energy errors
// fall as Δt² (GSL fit of log error against log Δt, slope 2 ± 0.5: the
// contact start and end fall at arbitrary phases within a step, which
// scatters single points by a factor ~2).
TEST(Verlet, SecondOrderOnTheElasticContact) {
  const ContactCase c = contact_case("elastic");
  std::vector<double> ldt, lerr;
  for (double dt : {2e-6, 1e-6, 5e-7, 2.5e-7, 1.25e-7}) {
    const FewBodyResult r = run_verlet(c, dt);
    ASSERT_FALSE(r.failure);
    const double err = std::abs(r.energy_final / r.energy_initial - 1.0);
    ldt.push_back(std::log(dt));
    lerr.push_back(std::log(err));
  }
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(ldt.data(), 1, lerr.data(), 1, ldt.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  EXPECT_NEAR(c1, 2.0, 0.5);
}

// Second order for the restitution of the dissipative contact (the switch
// delay δ ∈ (0, Δt] enters the energy as δ², docs/verlet.md): the error at
// Δt = 0.1 µs is below (ω+Δt)² — the band's own width at that step.
TEST(Verlet, DissipativeRestitutionErrorIsSecondOrder) {
  const ContactCase c = contact_case("binary_equal");
  const double e0 = closed_form::restitution(c.system.contact);
  for (double dt : {4e-7, 1e-7}) {
    const FewBodyResult r = run_verlet(c, dt);
    const double w = closed_form::loading_frequency(c.system.contact, c.system.lightest_effective_mass());
    EXPECT_LT(std::abs(r.contacts.at(0).restitution() - e0), (w * dt) * (w * dt)) << dt;
  }
}

// Sliding → rolling at 5 µs: within 0.1% of 5v₀/7 and v₀ − μ g t (the
// residual is the tangential spring's small oscillation about rolling and the
// normal chatter within the rest band, both O(μ g/ω_t) ≈ 1e-5 m/s).
TEST(Verlet, SlidingToRollingAtPaperStep) {
  const ContactCase c = contact_case("sliding_to_rolling");
  const FewBodyResult r = run_verlet(c, 5e-6);
  ASSERT_FALSE(r.failure);
  for (const auto& o : c.observables) EXPECT_NEAR(o.measure(r), *o.closed_form, 1e-3 * *o.closed_form) << o.name;
}

// Oblique gross sliding at 5 µs: the tangential outcome within 2% of the
// rigid-body Coulomb result (the normal impulse carries the restitution's
// discretisation error of up to ~6%, scaled by (1+e)/... ≈ 2% on ω'R).
TEST(Verlet, ObliqueSlidingAtPaperStep) {
  const ContactCase c = contact_case("oblique_sliding");
  const FewBodyResult r = run_verlet(c, 5e-6);
  ASSERT_FALSE(r.failure);
  EXPECT_NEAR(observable(c, r, "tangential speed after"), *c.observables[1].closed_form,
              0.02 * *c.observables[1].closed_form);
  EXPECT_NEAR(observable(c, r, "spin × radius after"), *c.observables[2].closed_form,
              0.02 * *c.observables[2].closed_form);
}

// Bounce to rest: the final overlap is inside the Filippov band and the
// sphere is at rest to within the chatter Verlet leaves (|v| ≤ g Δt).
TEST(Verlet, BounceComesToRestInsideTheBand) {
  const ContactCase c = contact_case("bounce_to_rest");
  for (double dt : {5e-6, 1e-6}) {
    const FewBodyResult r = run_verlet(c, dt);
    ASSERT_FALSE(r.failure);
    const double xi = grain_radius - r.final_state.x[0].z();
    const auto band = closed_form::rest_band(c.system.contact, c.system.mass[0] * 9.8);
    EXPECT_GE(xi, band.lo);
    EXPECT_LE(xi, band.hi);
    EXPECT_LE(std::abs(r.final_state.v[0].z()), 9.8 * dt);
  }
}

TEST(Verlet, OppositeSpinsAreUntouched) {
  const ContactCase c = contact_case("opposite_spin");
  const FewBodyResult r = run_verlet(c, 5e-6);
  // v_c = 0 at the contact in exact arithmetic; rounding leaves ~1e-13 relative.
  EXPECT_NEAR(r.final_state.w[0].z(), 500.0, 1e-9);
  EXPECT_NEAR(r.final_state.w[1].z(), -500.0, 1e-9);
}

TEST(Verlet, RefusesAnUnstableStepUnlessOverridden) {
  const ContactCase c = contact_case("binary_equal");
  IntegratorSettings s;
  s.dt = 1e-4;  // Δt_crit ≈ 2.2e-5 s for grain–grain
  try {
    check_time_step(c.system, s);
    FAIL() << "accepted an unstable step";
  } catch (const StabilityError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("Δt_crit"), std::string::npos) << m;
    EXPECT_NE(m.find("use dt ≤"), std::string::npos) << m;
  }
  s.allow_unstable_dt = true;
  EXPECT_NO_THROW(check_time_step(c.system, s));
}

// The bed's refusal is the same type (one Δt refusal, physics/stability.hpp).
TEST(Verlet, BedRefusesAnUnstableStepWithTheSameErrorType) {
  BedSettings bed;  // paper grains: R = 1 mm, ρ = 200 kg/m³; Δt_crit ≈ 2.2e-5 s
  const ContactParams contact;
  EXPECT_THROW(bed::check_bed_time_step(bed, contact, 1e-4, false), StabilityError);
  EXPECT_NO_THROW(bed::check_bed_time_step(bed, contact, 1e-4, true));
  EXPECT_EQ(bed::check_bed_time_step(bed, contact, 1e-7, false), "");  // fine and stable: no note
}
