// Setups and closed forms of the contact validation cases. Conventions as in
// physics/: n̂ from j to i, SI units, Table 1 contact parameters unless said.
#include "validation/contact_cases.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "physics/closed_forms.hpp"
#include "io/number_format.hpp"
#include "physics/sphere.hpp"

namespace impactdem {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void add_particle(ContactCase& c, double r, double rho, Vec3 x, Vec3 v, Vec3 w = Vec3::Zero()) {
  const double m = sphere_mass(r, rho);
  c.system.radius.push_back(r);
  c.system.mass.push_back(m);
  c.system.inertia.push_back(sphere_inertia(m, r));
  c.initial.x.push_back(x);
  c.initial.v.push_back(v);
  c.initial.w.push_back(w);
}

const ContactEpisode* first_contact(const FewBodyResult& r) {
  return r.contacts.empty() ? nullptr : &r.contacts.front();
}

// Restitution, duration and maximum overlap of the first (and only) episode.
void add_binary_observables(ContactCase& c, double v0, double m_eff) {
  const ContactParams& p = c.system.contact;
  c.observables.push_back({"restitution", "", closed_form::restitution(p), [](const FewBodyResult& r) {
                             const auto* e = first_contact(r);
                             return e && e->ended() ? e->restitution() : nan;
                           }});
  c.observables.push_back({"contact duration", "s", closed_form::contact_duration(p, m_eff),
                           [](const FewBodyResult& r) {
                             const auto* e = first_contact(r);
                             return e && e->ended() ? e->t_end - e->t_start : nan;
                           }});
  c.observables.push_back({"max overlap", "m", closed_form::max_overlap(p, v0, m_eff),
                           [](const FewBodyResult& r) {
                             const auto* e = first_contact(r);
                             return e ? e->max_overlap : nan;
                           }});
}

ContactCase binary_equal() {
  ContactCase c;
  c.name = "binary_equal";
  c.arkode_tolerance = 1e-6;
  c.title = "Binary normal impact, equal grains";
  c.description =
      "Two paper grains (R = 1 mm, ρ = 200 kg/m³) approach head-on at 0.5 m/s relative speed, gravity off. "
      "Closed forms with m* = m/2: e = sqrt((1−γ)/(1+γ)), T = (π/2)[sqrt(m*/((1+γ)k)) + sqrt(m*/((1−γ)k))], "
      "ξ_max = v₀ sqrt(m*/((1+γ)k)).";
  c.system.gravity = Vec3::Zero();
  const double v0 = 0.5;
  add_particle(c, grain_radius, grain_density, Vec3(-1.0005e-3, 0, 0), Vec3(0.5 * v0, 0, 0));
  add_particle(c, grain_radius, grain_density, Vec3(1.0005e-3, 0, 0), Vec3(-0.5 * v0, 0, 0));
  const double m = c.system.mass[0];
  c.duration = 2e-6 / v0 + 2.0 * closed_form::contact_duration(c.system.contact, 0.5 * m);
  add_binary_observables(c, v0, 0.5 * m);
  return c;
}

ContactCase binary_unequal() {
  ContactCase c;
  c.name = "binary_unequal";
  c.arkode_tolerance = 1e-6;
  c.title = "Binary normal impact, grain vs 11.3 g projectile";
  c.description =
      "A paper grain hit by the paper's projectile (D = 1.5 cm, ρ = 6394 kg/m³, 11.3 g) at 1 m/s, gravity off; "
      "mass ratio ≈ 1.3×10⁴, m* ≈ m_grain. Same closed forms with m* = m_i m_j/(m_i + m_j).";
  c.system.gravity = Vec3::Zero();
  const double v0 = 1.0;
  add_particle(c, grain_radius, grain_density, Vec3(0, 0, 0), Vec3::Zero());
  add_particle(c, projectile_radius, projectile_density, Vec3(0, 0, grain_radius + projectile_radius + 1e-6),
               Vec3(0, 0, -v0));
  const double m_eff = closed_form::effective_mass(c.system.mass[0], c.system.mass[1]);
  c.duration = 1e-6 / v0 + 2.0 * closed_form::contact_duration(c.system.contact, m_eff);
  add_binary_observables(c, v0, m_eff);
  return c;
}

ContactCase wall_impact() {
  ContactCase c;
  c.name = "wall_impact";
  c.arkode_tolerance = 1e-6;
  c.title = "Sphere–wall normal impact";
  c.description =
      "A paper grain strikes a flat wall (z = 0) at 0.5 m/s, gravity off; the wall has infinite mass, so m* = m.";
  c.system.gravity = Vec3::Zero();
  c.system.walls.push_back({Vec3::Zero(), Vec3::UnitZ()});
  const double v0 = 0.5;
  add_particle(c, grain_radius, grain_density, Vec3(0, 0, grain_radius + 1e-6), Vec3(0, 0, -v0));
  const double m = c.system.mass[0];
  c.duration = 1e-6 / v0 + 2.0 * closed_form::contact_duration(c.system.contact, m);
  add_binary_observables(c, v0, m);
  return c;
}

ContactCase bounce_to_rest() {
  ContactCase c;
  c.name = "bounce_to_rest";
  c.title = "Sphere dropped on a floor bounces to rest";
  c.description =
      "A paper grain released 0.2 mm above the floor under gravity. Each bounce has e = 0.5, so the flights "
      "shrink geometrically and the grain comes to rest in finite time (the first bounce's restitution is "
      "e_W = v_sep/v₀ of closed_form::restitution_under_load, slightly below e because gravity presses the "
      "contact: loading about W/((1+γ)k), unloading about W/((1−γ)k)); the rest overlap is a Filippov "
      "equilibrium anywhere in [W/((1+γ)k), W/((1−γ)k)] with W = m g, not at W/k. Judged on the first "
      "bounce's restitution (closed form), and on the final overlap (against the tightest ARKODE run; its "
      "band membership is checked separately).";
  c.system.walls.push_back({Vec3::Zero(), Vec3::UnitZ()});
  const double drop = 2e-4, g = c.system.gravity.norm();
  add_particle(c, grain_radius, grain_density, Vec3(0, 0, grain_radius + drop), Vec3::Zero());
  c.duration = 0.05;
  const double m = c.system.mass[0];
  const double e_w = closed_form::restitution_under_load(c.system.contact, m, m * g, std::sqrt(2.0 * g * drop));
  c.observables.push_back({"first-bounce restitution", "", e_w,
                           [](const FewBodyResult& r) {
                             const auto* e = first_contact(r);
                             return e && e->ended() ? e->restitution() : nan;
                           }});
  const double band_width = closed_form::rest_band(c.system.contact, c.system.mass[0] * g).hi;
  c.observables.push_back({"rest overlap", "m", std::nullopt,
                           [](const FewBodyResult& r) { return grain_radius - r.final_state.x[0].z(); },
                           band_width});
  return c;
}

ContactCase oblique(bool sliding) {
  ContactCase c;
  c.system.gravity = Vec3::Zero();
  c.system.walls.push_back({Vec3::Zero(), Vec3::UnitZ()});
  const double vn = 0.5;
  const ContactParams& p = c.system.contact;
  if (sliding) {
    c.name = "oblique_sliding";
    c.title = "Oblique wall impact, gross sliding";
    c.description =
        "A paper grain hits the floor at v_n = 0.5 m/s, v_t = 1.0 m/s (v_t/v_n = 2, above the gross-sliding "
        "threshold (7/2)μ(1+e) = 0.525), no spin, gravity off. Friction stays at its Coulomb cap, so the "
        "rigid-body result is exact for this model: v_t' = v_t − μ(1+e)v_n, ω'R = (5/2)μ(1+e)v_n.";
  } else {
    c.name = "oblique_sticking";
    c.title = "Oblique wall impact, sticking regime (μ = 10)";
    c.description =
        "v_n = 0.5 m/s, v_t = 0.1 m/s, μ = 10: far below gross sliding. The rigid-body Coulomb results that "
        "hold for any tangential compliance are checked: normal restitution e, and ω'R = (5/2)(v_t − v_t') "
        "(angular and linear impulse come from one force at lever arm R); the tangential outcome itself "
        "depends on the spring and is judged against the tightest ARKODE run.";
    c.system.contact.mu = 10.0;
  }
  const double vt = sliding ? 1.0 : 0.1;
  add_particle(c, grain_radius, grain_density, Vec3(0, 0, grain_radius + 1e-6), Vec3(vt, 0, -vn));
  c.duration = 1e-6 / vn + 2.0 * closed_form::contact_duration(p, c.system.mass[0]);
  c.observables.push_back({"normal restitution", "", closed_form::restitution(c.system.contact),
                           [vn](const FewBodyResult& r) { return r.final_state.v[0].z() / vn; }});
  if (sliding) {
    c.observables.push_back({"tangential speed after", "m/s",
                             closed_form::sliding_impact_tangential_speed(p, vt, vn),
                             [](const FewBodyResult& r) { return r.final_state.v[0].x(); }});
    // Friction −x at the contact r_c = −R ẑ gives τ = r_c × F along +ŷ: ω_y > 0, and rolling is ω_y R = v_x
    c.observables.push_back({"spin × radius after", "m/s", closed_form::sliding_impact_spin_times_radius(p, vn),
                             [](const FewBodyResult& r) { return r.final_state.w[0].y() * grain_radius; }});
  } else {
    const std::vector<Observable> sticking = oblique_sticking_observables(0.0, vn, vt);
    c.observables.insert(c.observables.end(), sticking.begin() + 1, sticking.end());
  }
  return c;
}

ContactCase sliding_to_rolling() {
  ContactCase c;
  c.name = "sliding_to_rolling";
  c.title = "Sliding → rolling on a floor";
  c.description =
      "A paper grain resting on the floor (overlap m g/k_n) is launched at v₀ = 0.1 m/s without spin. "
      "Friction μ m g decelerates it and spins it up: v = v₀ − μ g t until t* = 2v₀/(7μg) ≈ 29 ms, then it "
      "rolls at 5v₀/7.";
  c.system.walls.push_back({Vec3::Zero(), Vec3::UnitZ()});
  const double v0 = 0.1, g = c.system.gravity.norm(), mu = c.system.contact.mu;
  const double m = sphere_mass(grain_radius, grain_density);
  add_particle(c, grain_radius, grain_density, Vec3(0, 0, grain_radius - m * g / c.system.contact.kn),
               Vec3(v0, 0, 0));
  const double t_star = closed_form::rolling_onset_time(v0, mu, g);
  c.duration = 1.5 * t_star;
  c.output_interval = t_star / 200.0;  // t*/2 is a sample time
  c.observables.push_back({"speed at t*/2", "m/s", v0 - mu * g * 0.5 * t_star, [t_star](const FewBodyResult& r) {
                             for (const auto& s : r.samples)
                               if (s.t >= 0.5 * t_star) return s.state.v[0].x();
                             return nan;
                           }});
  c.observables.push_back({"final speed", "m/s", closed_form::rolling_speed(v0),
                           [](const FewBodyResult& r) { return r.final_state.v[0].x(); }});
  c.observables.push_back({"final spin × radius", "m/s", closed_form::rolling_speed(v0),
                           [](const FewBodyResult& r) { return r.final_state.w[0].y() * grain_radius; }});
  return c;
}

ContactCase spinning_pair(bool opposite) {
  ContactCase c;
  c.system.gravity = Vec3::Zero();
  const double v0 = 0.5, w0 = 500.0;
  const double m = sphere_mass(grain_radius, grain_density);
  const ContactParams& p = c.system.contact;
  if (opposite) {
    c.name = "opposite_spin";
    c.title = "Two spheres with equal and opposite spin";
    c.description =
        "Two grains collide head-on along x at 0.5 m/s with spins ±500 rad/s about z. Their surface velocities "
        "match at the contact (v_c = 0), so no tangential force acts: spins are unchanged, e is the normal one.";
  } else {
    c.name = "same_spin";
    c.title = "Two spheres with equal spin (gross sliding)";
    c.description =
        "As opposite_spin but both spin +500 rad/s about z: the surfaces slip at 2ωR = 1 m/s, far above the "
        "slip the friction impulse can remove ((7/2)μ(1+e)v₀ ≈ 0.26 m/s), so friction stays at μ|F_n|: each spin "
        "drops by R μ J_n / I with J_n = m*(1+e)v₀.";
  }
  add_particle(c, grain_radius, grain_density, Vec3(-1.0005e-3, 0, 0), Vec3(0.5 * v0, 0, 0), Vec3(0, 0, w0));
  add_particle(c, grain_radius, grain_density, Vec3(1.0005e-3, 0, 0), Vec3(-0.5 * v0, 0, 0),
               Vec3(0, 0, opposite ? -w0 : w0));
  c.duration = 2e-6 / v0 + 2.0 * closed_form::contact_duration(p, 0.5 * m);
  const double e = closed_form::restitution(p);
  // Normal restitution of the episode (along the normal at touch and at
  // separation). With friction the normal turns slightly during the contact
  // (the tangential impulse moves the spheres apart sideways), which the
  // fixed-normal rigid-body forms ignore: an O(10⁻⁴) effect here.
  c.observables.push_back({"restitution", "", e, [](const FewBodyResult& r) {
                             const auto* ep = first_contact(r);
                             return ep && ep->ended() ? ep->restitution() : nan;
                           }});
  const double inertia = sphere_inertia(m, grain_radius);
  const double jn = 0.5 * m * (1.0 + e) * v0;
  const double w_after = opposite ? w0 : w0 - grain_radius * p.mu * jn / inertia;
  c.observables.push_back({"spin of sphere 0 after", "1/s", w_after,
                           [](const FewBodyResult& r) { return r.final_state.w[0].z(); }});
  c.observables.push_back({"spin of sphere 1 after", "1/s", opposite ? -w0 : w_after,
                           [](const FewBodyResult& r) { return r.final_state.w[1].z(); }});
  return c;
}

ContactCase elastic() {
  ContactCase c;
  c.name = "elastic";
  c.title = "Elastic contact (γ_n = 0, μ = 0)";
  c.description =
      "binary_equal with γ_n = 0 and μ = 0: the contact is a linear spring, e = 1 and energy is conserved to "
      "the integrator's accuracy; T = π sqrt(m*/k).";
  c.system.gravity = Vec3::Zero();
  c.system.contact.gamma_n = 0.0;
  c.system.contact.mu = 0.0;
  const double v0 = 0.5;
  add_particle(c, grain_radius, grain_density, Vec3(-1.0005e-3, 0, 0), Vec3(0.5 * v0, 0, 0));
  add_particle(c, grain_radius, grain_density, Vec3(1.0005e-3, 0, 0), Vec3(-0.5 * v0, 0, 0));
  const double m = c.system.mass[0];
  c.duration = 2e-6 / v0 + 2.0 * closed_form::contact_duration(c.system.contact, 0.5 * m);
  add_binary_observables(c, v0, 0.5 * m);
  c.observables.push_back({"energy final/initial", "", 1.0, [](const FewBodyResult& r) {
                             return r.energy_final / r.energy_initial;
                           }});
  return c;
}

}  // namespace

// The roll-off test of Vyas et al. (Comput. Phys. Commun. 310, 109524, 2025)
// for static friction at a size ratio: a grain released from rest at
// θ₀ = 0.3 rad from the top of a fixed sphere of R = ratio × r, μ = 10,
// gravity on, starting at the static overlap m g cos θ₀/k_n. Rolling
// without slip gives cos θ_s = 2 cos θ₀/(3 + K) at any ratio
// (physics/closed_forms.hpp). Just before N → 0 the needed friction
// K sin θ/((3 + K) cos θ − 2 cos θ₀) · N exceeds μN and the grain slips
// (from θ ≈ 0.962 rad at μ = 10, against θ_s = 0.974): the closed form
// leaves that out, so it is judged at the 1 % of such forms; the tightest
// ARKODE run is there for the integrators. θ is measured at the end of the
// last contact episode, from the grain's state after it (free flight, back
// to t_end exactly).
ContactCase roll_off(double ratio, const std::string& name) {
  ContactCase c;
  c.name = name;
  c.title = "Roll-off from a fixed sphere, size ratio " + format_number(ratio, "%g");
  c.system.contact.mu = 10.0;
  const double r = grain_radius, big = ratio * grain_radius, theta0 = 0.3, g = c.system.gravity.norm();
  const double m = sphere_mass(r, grain_density);
  c.description = "A paper grain (r = 1 mm) released from rest at θ₀ = 0.3 rad from the top of a fixed sphere of "
                  "R = " + format_number(ratio, "%g") + " r, μ = 10, gravity on: it rolls, then leaves the sphere "
                  "at θ_s, cos θ_s = 2 cos θ₀/(3 + 2/5) for rolling without slip at any R/r (it slips just before "
                  "N → 0, which the closed form leaves out). The roll-off test of static friction at a size "
                  "ratio (Vyas et al. 2025).";
  const double d = big + r - m * g * std::cos(theta0) / c.system.contact.kn;
  add_particle(c, r, grain_density, Vec3(d * std::sin(theta0), 0, d * std::cos(theta0)), Vec3::Zero());
  add_particle(c, big, grain_density, Vec3::Zero(), Vec3::Zero());
  c.system.fixed = {0, 1};
  c.both_tangential_updates = true;
  c.duration = 3.0 * std::sqrt((big + r) / g);  // separation by ≈ 2.3 √((R + r)/g)
  const Vec3 gravity = c.system.gravity;
  c.observables.push_back({"separation angle", "rad", closed_form::roll_off_separation_angle(theta0),
                           [gravity](const FewBodyResult& res) {
                             const ContactEpisode* last = nullptr;
                             for (const auto& e : res.contacts)
                               if (e.id.i == 0 && e.id.j == 1) last = &e;
                             if (!last || !last->ended()) return nan;
                             // x(t_end) = x_f − v_f Δ + ½ g Δ², Δ = t_f − t_end (free flight since)
                             const double dt = res.final_time - last->t_end;
                             const Vec3 x = res.final_state.x[0] - dt * res.final_state.v[0] + 0.5 * dt * dt * gravity;
                             return std::atan2(x.x(), x.z());
                           }});
  return c;
}

// Where the grain (particle 0) leaves the groove: the end of its last
// contact episode and its position then (free flight since, traced back to
// t_end exactly), or the run's end and the final position if a contact is
// still open (the grain wedged).
namespace {
struct GrooveExit {
  double t;
  Vec3 x;
};
GrooveExit groove_exit(const FewBodyResult& res, const Vec3& gravity) {
  double t_end = 0.0;
  for (const auto& e : res.contacts) {
    if (e.id.i != 0) continue;
    if (!e.ended()) return {res.final_time, res.final_state.x[0]};
    t_end = std::max(t_end, e.t_end);
  }
  const double dt = res.final_time - t_end;
  return {t_end, res.final_state.x[0] - dt * res.final_state.v[0] + 0.5 * dt * dt * gravity};
}
}  // namespace

// The groove roll-off of Vyas et al. (2025): the grain released from rest at
// θ₀ = 0.3 rad from the top of the groove of two fixed touching spheres of
// R = ratio × r (centres at y = ±R, the groove's axis along y), μ = 10,
// γ_n = 0, gravity on, at the static overlap of each contact. θ is the angle about
// the axis from the vertical, θ = atan2(x, z) in [−π/2, 3π/2). Rigid
// mechanics has no answer here: the two frictions can pull the grain into
// the groove with cancelling torques (a wedge), and the springs decide the
// split of the load between normal and friction forces
// (docs/integrators.md, "The groove"). Judged against the tightest ARKODE
// run of the same compliant contacts: the time the grain leaves and its
// angle then (at the run's end, 5 √(ρ_c/g), if it never leaves).
ContactCase groove(double ratio, const std::string& name) {
  ContactCase c;
  c.name = name;
  c.title = "Roll-off from a groove of two fixed spheres, size ratio " + format_number(ratio, "%g");
  c.system.contact.mu = 10.0;
  // Elastic normal contacts: rolling in the groove holds the overlap nearly
  // constant, ξ̇_n ≈ 0, where the hysteretic law's sgn ξ̇_n makes the normal
  // force set-valued (anywhere in (1 ± γ_n) k_n ξ_n, a Filippov sliding
  // mode) and the outcome ill-posed: with γ_n = 0.6 ARKODE lets the grain go
  // at 1.07, 1.13, 1.39 or 1.60 rad as its tolerance changes by ulps
  // (docs/integrators.md, "The groove").
  c.system.contact.gamma_n = 0.0;
  const double r = grain_radius, big = ratio * grain_radius, theta0 = 0.3, g = c.system.gravity.norm();
  const double m = sphere_mass(r, grain_density);
  // ρ_c: the grain centre's distance from the axis when it touches both
  // spheres; each contact carries N = m g cos θ₀ (R + r)/(2 ρ_c) at rest
  const double rho_c = std::sqrt((big + r) * (big + r) - big * big);
  const double overlap = m * g * std::cos(theta0) * (big + r) / (2.0 * rho_c * c.system.contact.kn);
  const double d = std::sqrt((big + r - overlap) * (big + r - overlap) - big * big);
  const double k_eff = 0.4 * (big + r) * (big + r) / (rho_c * rho_c);
  c.description = "A paper grain (r = 1 mm) released from rest at θ₀ = 0.3 rad in the groove of two fixed touching "
                  "spheres of R = " + format_number(ratio, "%g") + " r, μ = 10, γ_n = 0, gravity on. If the contacts "
                  "pushed "
                  "only along their normals, rolling without slip on both would give cos θ_s = 2 cos θ₀/(3 + K), "
                  "K = (2/5)(R + r)²/ρ_c² (θ_s = " +
                  format_number(std::acos(2.0 * std::cos(theta0) / (3.0 + k_eff)), "%.4f") +
                  " rad), but the two frictions can wedge the grain in the groove: no rigid answer, judged against "
                  "the tightest ARKODE run (Vyas et al. 2025's second geometry).";
  add_particle(c, r, grain_density, Vec3(d * std::sin(theta0), 0, d * std::cos(theta0)), Vec3::Zero());
  add_particle(c, big, grain_density, Vec3(0, big, 0), Vec3::Zero());
  add_particle(c, big, grain_density, Vec3(0, -big, 0), Vec3::Zero());
  c.system.fixed = {0, 1, 1};
  c.both_tangential_updates = true;
  c.contacts_at_once = 2;
  c.duration = 5.0 * std::sqrt(rho_c / g);
  const Vec3 gravity = c.system.gravity;
  c.observables.push_back({"time in the groove", "s", std::nullopt, [gravity](const FewBodyResult& res) {
                             return groove_exit(res, gravity).t;
                           }});
  c.observables.push_back({"angle on leaving", "rad", std::nullopt, [gravity](const FewBodyResult& res) {
                             const Vec3 x = groove_exit(res, gravity).x;
                             const double theta = std::atan2(x.x(), x.z());
                             return theta < -0.5 * std::numbers::pi ? theta + 2.0 * std::numbers::pi : theta;
                           }});
  return c;
}

std::vector<Observable> oblique_sticking_observables(double e, double vn, double vt) {
  return {{"normal restitution", "", e, [vn](const FewBodyResult& r) { return r.final_state.v[0].z() / vn; }},
          {"tangential speed after", "m/s", std::nullopt,
           [](const FewBodyResult& r) { return r.final_state.v[0].x(); }, vt},
          {"ω'R − (5/2)(v_t − v_t')", "m/s", 0.0,
           [vt](const FewBodyResult& r) {
             return r.final_state.w[0].y() * grain_radius - 2.5 * (vt - r.final_state.v[0].x());
           },
           vt}};
}

ContactCase contact_case(const std::string& name) {
  for (ContactCase& c : contact_cases())
    if (c.name == name) return c;
  throw std::out_of_range("no contact case named " + name);
}

std::vector<ContactCase> contact_cases() {
  return {binary_equal(),       binary_unequal(),     wall_impact(),        bounce_to_rest(),
          oblique(true),        oblique(false),       sliding_to_rolling(), spinning_pair(true),
          spinning_pair(false), elastic(),
          roll_off(1.0, "roll_off_ratio1"), roll_off(3.0, "roll_off_ratio3"), roll_off(7.5, "roll_off_ratio7p5"),
          roll_off(20.0, "roll_off_ratio20"), roll_off(100.0, "roll_off_ratio100"),
          groove(1.0, "groove_ratio1"), groove(3.0, "groove_ratio3"), groove(7.5, "groove_ratio7p5"),
          groove(20.0, "groove_ratio20"), groove(100.0, "groove_ratio100")};
}

}  // namespace impactdem
