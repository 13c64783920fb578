// The integrator study's cases beyond head-on impacts: oblique sliding and
// bounce to rest (from contact_cases()), and the two multi-contact scenes.
#include <cmath>

#include "physics/closed_forms.hpp"
#include "physics/sphere.hpp"
#include "validation/contact_cases.hpp"
#include "integrators/integrator_cases_detail.hpp"

namespace impactdem::study_cases {
namespace {

double grain_mass() { return sphere_mass(grain_radius, grain_density); }

void add_grain(StudyCase& c, Vec3 x, Vec3 v) {
  const double m = grain_mass();
  c.system.radius.push_back(grain_radius);
  c.system.mass.push_back(m);
  c.system.inertia.push_back(0.4 * m * grain_radius * grain_radius);
  c.initial.x.push_back(x);
  c.initial.v.push_back(v);
  c.initial.w.push_back(Vec3::Zero());
}

}  // namespace

// v_n = 0.5, v_t = 1 m/s on the floor, gravity off, gross sliding:
// v_t' = v_t − μ(1+e)v_n, ω'R = (5/2)μ(1+e)v_n, v_n' = e v_n (physics/closed_forms.hpp).
StudyCase oblique_sliding() {
  StudyCase c = from_contact_case("oblique_sliding", "oblique_sliding");
  const ContactParams& p = c.system.contact;
  const double vn = 0.5, vt = 1.0, m = c.system.mass[0], e = closed_form::restitution(p);
  add_episode_observables(c, e, closed_form::contact_duration(p, m), closed_form::max_overlap(p, vn, m));
  const double wr = closed_form::sliding_impact_spin_times_radius(p, vn);
  // v = (v_t', 0, e v_n), ω R = (0, ω'R, 0): friction −x at r_c = −R ẑ spins about +ŷ
  c.observables.push_back(velocities_after(
      Values{closed_form::sliding_impact_tangential_speed(p, vt, vn), 0.0, e * vn, 0.0, wr, 0.0}, vn));
  c.order_key = "velocities";
  return c;
}

// v_n = 0.5, v_t = 0.1 m/s, μ = 10, and γ_n = 0: the contact sticks for
// most of its duration (it slips only at the end, as the cap μ F_n goes to
// 0), and no branch switch moves the cap, so the outcome depends on the
// elastic tangential spring and on the time level at which ξ_s is advanced
// (docs/integrators.md §6). Normal outcome in closed form (e = 1), the
// tangential velocity and spin against ARKODE.
StudyCase oblique_sticking() {
  StudyCase c = from_contact_case("oblique_sticking", "oblique_sticking");
  c.title = "Oblique wall impact, sticking (μ = 10, γ_n = 0)";
  c.system.contact.gamma_n = 0.0;
  const ContactParams& p = c.system.contact;
  const double vn = 0.5, m = c.system.mass[0];
  c.contact_time = closed_form::contact_duration(p, c.system.lightest_effective_mass());
  c.duration = 1e-6 / vn + 2.0 * c.contact_time;
  add_episode_observables(c, closed_form::restitution(p), closed_form::contact_duration(p, m),
                          closed_form::max_overlap(p, vn, m));
  c.observables.push_back(velocities_after(std::nullopt, vn));
  c.order_key = "velocities";
  return c;
}

// Dropped 0.2 mm onto the floor under gravity. First bounce: e_W and
// ξ_max = c+ + sqrt(c+² + (v₀/ω+)²), c+ = W/((1+γ)k_n) (closed_forms.hpp);
// its duration and the rest overlap against ARKODE (the rest overlap is any
// point of the Filippov band, so its error is relative to the band's width).
// The roll-off test at a size ratio (validation/contact_cases.cpp
// roll_off_ratio*): the separation angle against the tight ARKODE run (the
// closed form leaves out the slip just before N → 0). The Δt ladder is that
// of the grain against the fixed sphere, m* = m.
StudyCase roll_off(const std::string& ratio) {
  StudyCase c = from_contact_case("roll_off_ratio" + ratio, "roll_off_ratio" + ratio);
  const auto angle = contact_case(c.name).observables.front().measure;
  c.observables.push_back(
      {"separation_angle", std::nullopt, [angle](const FewBodyResult& r) { return Values{angle(r)}; }});
  c.order_key = "separation_angle";
  return c;
}

// The groove roll-off (validation/contact_cases.cpp groove_ratio*): when
// the grain leaves and its angle then, against the tight ARKODE run (no
// rigid answer: the two frictions can wedge the grain).
StudyCase groove(const std::string& ratio) {
  StudyCase c = from_contact_case("groove_ratio" + ratio, "groove_ratio" + ratio);
  const ContactCase v = contact_case(c.name);
  const auto time = v.observables[0].measure, angle = v.observables[1].measure;
  c.observables.push_back({"leaving_time", std::nullopt, [time](const FewBodyResult& r) { return Values{time(r)}; }});
  c.observables.push_back({"leaving_angle", std::nullopt, [angle](const FewBodyResult& r) { return Values{angle(r)}; }});
  c.order_key = "leaving_angle";
  return c;
}

StudyCase bounce_to_rest() {
  StudyCase c = from_contact_case("bounce_to_rest", "bounce_to_rest");
  const ContactParams& p = c.system.contact;
  const double m = c.system.mass[0], g = c.system.gravity.norm(), w = m * g;
  const double v0 = std::sqrt(2.0 * g * 2e-4);
  const double c_plus = w / ((1.0 + p.gamma_n) * p.kn), a = v0 / closed_form::loading_frequency(p, m);
  add_episode_observables(c, closed_form::restitution_under_load(p, m, w, v0), std::nullopt,
                          c_plus + std::sqrt(c_plus * c_plus + a * a));
  const closed_form::Band band = closed_form::rest_band(p, w);
  c.observables.push_back({"rest_overlap", std::nullopt,
                           [](const FewBodyResult& r) { return Values{grain_radius - r.final_state.x[0].z()}; },
                           band.hi - band.lo});
  c.order_key = "restitution";
  return c;
}

// Five grains in a row along x, 1 nm apart ("just touching": 1e-4 of the
// impact's maximum overlap), gravity off; grain 0 strikes at 0.5 m/s. The
// pulse crosses the chain with up to two contacts open on a grain at once.
// No closed form for the dissipative chain: everything against ARKODE.
StudyCase newton_cradle() {
  StudyCase c;
  c.name = "newton_cradle";
  c.title = "Newton's cradle, five grains, one striking";
  c.system.gravity = Vec3::Zero();
  const double v0 = 0.5, gap = 1e-9;
  for (int k = 0; k < 5; ++k)
    add_grain(c, Vec3(k * (2.0 * grain_radius + gap), 0, 0), k == 0 ? Vec3(v0, 0, 0) : Vec3::Zero());
  c.initial.x[0].x() -= 1e-6;  // the striker starts 1 µm away
  c.contact_time = closed_form::contact_duration(c.system.contact, c.system.lightest_effective_mass());
  c.duration = 1e-6 / v0 + 40.0 * c.contact_time;
  add_episode_observables(c, std::nullopt, std::nullopt, std::nullopt);
  c.observables.push_back(velocities_after(std::nullopt, v0));
  c.order_key = "velocities";
  return c;
}

// Ten grains stacked above the floor, 20 µm gaps, released at rest under
// gravity: they land in a cascade and settle, with up to two contacts on a
// grain at once for most of the run. Judged against ARKODE on the largest
// overlap of any contact and on the final height of the top grain (relative
// to the width of the column's rest band, Σ over the ten contacts).
StudyCase column() {
  StudyCase c;
  c.name = "column";
  c.title = "Ten-grain column settling on the floor";
  c.system.walls.push_back({Vec3::Zero(), Vec3::UnitZ()});
  const double gap = 2e-5;
  for (int k = 0; k < 10; ++k) add_grain(c, Vec3(0, 0, grain_radius + gap + k * (2.0 * grain_radius + gap)), Vec3::Zero());
  c.contact_time = closed_form::contact_duration(c.system.contact, c.system.lightest_effective_mass());
  c.duration = 0.02;
  c.observables.push_back({"max_overlap", std::nullopt, [](const FewBodyResult& r) {
                             double m = 0.0;
                             for (const auto& e : r.contacts) m = std::max(m, e.max_overlap);
                             return Values{m};
                           }});
  const double w = grain_mass() * c.system.gravity.norm();
  double band = 0.0;  // contact k (from the top) carries k grains
  for (int k = 1; k <= 10; ++k) band += closed_form::rest_band(c.system.contact, k * w).hi -
                                         closed_form::rest_band(c.system.contact, k * w).lo;
  c.observables.push_back({"top_height", std::nullopt,
                           [](const FewBodyResult& r) { return Values{r.final_state.x.back().z()}; }, band});
  c.order_key = "max_overlap";
  return c;
}

}  // namespace impactdem::study_cases
