// Setups of the integrator study. The single-contact cases take their
// systems from contact_cases() (validation/contact_cases.cpp); their closed
// forms are those of physics/closed_forms.hpp. Conventions: n̂ from j to i,
// SI units, Table 1 contact parameters unless said.
#include "integrators/integrator_cases.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "physics/closed_forms.hpp"
#include "physics/sphere.hpp"
#include "validation/contact_cases.hpp"
#include "integrators/integrator_cases_detail.hpp"

namespace impactdem::study_cases {

const ContactEpisode* first_contact(const FewBodyResult& r) {
  return r.contacts.empty() ? nullptr : &r.contacts.front();
}

StudyCase setup_of(const ContactCase& v, const std::string& name) {
  StudyCase s;
  s.name = name;
  s.title = v.title;
  s.system = v.system;
  s.initial = v.initial;
  s.duration = v.duration;
  return s;
}

StudyCase from_contact_case(const std::string& contact_name, const std::string& name) {
  const ContactCase c = contact_case(contact_name);
  StudyCase s = setup_of(c, name);
  s.contact_time = closed_form::contact_duration(c.system.contact, c.ladder_mass());
  return s;
}

// Restitution, duration and maximum overlap of the first episode.
void add_episode_observables(StudyCase& c, std::optional<double> e, std::optional<double> duration,
                             std::optional<double> max_overlap) {
  auto one = [](std::optional<double> v) { return v ? std::optional<Values>(Values{*v}) : std::nullopt; };
  c.observables.push_back({"restitution", one(e), [](const FewBodyResult& r) {
                             const auto* ep = first_contact(r);
                             return Values{ep && ep->ended() ? ep->restitution() : nan};
                           }});
  c.observables.push_back({"duration", one(duration), [](const FewBodyResult& r) {
                             const auto* ep = first_contact(r);
                             return Values{ep && ep->ended() ? ep->t_end - ep->t_start : nan};
                           }});
  c.observables.push_back({"max_overlap", one(max_overlap), [](const FewBodyResult& r) {
                             const auto* ep = first_contact(r);
                             return Values{ep ? ep->max_overlap : nan};
                           }});
}

// Every particle's velocity and ω R after the run (all contacts over), in
// units of `v_scale`: the error is relative to the impact speed.
StudyObservable velocities_after(std::optional<Values> closed, double v_scale) {
  return {"velocities", std::move(closed),
          [](const FewBodyResult& r) {
            Values v;
            for (std::size_t p = 0; p < r.final_state.v.size(); ++p)
              for (int d = 0; d < 3; ++d) v.push_back(r.final_state.v[p][d]);
            for (std::size_t p = 0; p < r.final_state.w.size(); ++p)
              for (int d = 0; d < 3; ++d) v.push_back(r.final_state.w[p][d] * grain_radius);
            return v;
          },
          v_scale};
}

// Closed-form velocities after a head-on impact along the line of centres
// (no tangential motion, no spin): v_i' − v_cm = −e (v_i − v_cm).
namespace {

Values head_on_after(const StudyCase& c, double e) {
  const auto& m = c.system.mass;
  Vec3 p = Vec3::Zero();
  double mt = 0.0;
  for (std::size_t i = 0; i < m.size(); ++i) {
    p += m[i] * c.initial.v[i];
    mt += m[i];
  }
  const Vec3 vcm = c.system.walls.empty() ? Vec3(p / mt) : Vec3::Zero();  // a wall is infinitely heavy
  Values v;
  for (std::size_t i = 0; i < m.size(); ++i) {
    const Vec3 vi = vcm - e * (c.initial.v[i] - vcm);
    for (int d = 0; d < 3; ++d) v.push_back(vi[d]);
  }
  for (std::size_t i = 0; i < m.size() * 3; ++i) v.push_back(0.0);
  return v;
}

StudyCase head_on(const std::string& contact_name, const std::string& name, double v0, double m_eff) {
  StudyCase c = from_contact_case(contact_name, name);
  const ContactParams& p = c.system.contact;
  const double e = closed_form::restitution(p);
  add_episode_observables(c, e, closed_form::contact_duration(p, m_eff), closed_form::max_overlap(p, v0, m_eff));
  c.observables.push_back(velocities_after(head_on_after(c, e), v0));
  c.order_key = "velocities";
  return c;
}

}  // namespace
}  // namespace impactdem::study_cases

namespace impactdem {

std::vector<StudyCase> integrator_cases() {
  using namespace study_cases;
  std::vector<StudyCase> out;
  const double m = sphere_mass(grain_radius, grain_density);
  const double m_proj = sphere_mass(projectile_radius, projectile_density);
  out.push_back(head_on("binary_equal", "binary", 0.5, 0.5 * m));
  out.push_back(head_on("wall_impact", "wall", 0.5, m));
  out.push_back(head_on("binary_unequal", "projectile_grain", 1.0, closed_form::effective_mass(m, m_proj)));
  out.push_back(oblique_sliding());
  out.push_back(oblique_sticking());
  out.push_back(bounce_to_rest());
  {
    StudyCase c = head_on("elastic", "elastic", 0.5, 0.5 * m);
    c.observables.push_back({"energy_drift", Values{0.0},
                             [](const FewBodyResult& r) { return Values{r.energy_final / r.energy_initial - 1.0}; },
                             1.0});
    out.push_back(std::move(c));
  }
  out.push_back(newton_cradle());
  out.push_back(column());
  for (const char* ratio : {"1", "3", "7p5", "20", "100"}) out.push_back(roll_off(ratio));
  for (const char* ratio : {"1", "3", "7p5", "20", "100"}) out.push_back(groove(ratio));
  return out;
}

}  // namespace impactdem
