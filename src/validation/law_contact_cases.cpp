// The contact cases of the laws other than the paper's (validation/<law>-<case>/):
// for each law the same setups as the paper's cases of the same name
// (contact_cases.cpp), judged on the law's own closed forms
// (physics/law_closed_forms.hpp) where they exist, else on the tightest
// ARKODE run. SI units; the laws' default parameters unless said.
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "physics/closed_forms.hpp"
#include "physics/law_closed_forms.hpp"
#include "physics/sphere.hpp"
#include "validation/contact_cases.hpp"

namespace impactdem {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void add_grain(ContactCase& c, Vec3 x, Vec3 v, Vec3 w = Vec3::Zero()) {
  const double m = sphere_mass(grain_radius, grain_density);
  c.system.radius.push_back(grain_radius);
  c.system.mass.push_back(m);
  c.system.inertia.push_back(sphere_inertia(m, grain_radius));
  c.initial.x.push_back(x);
  c.initial.v.push_back(v);
  c.initial.w.push_back(w);
}

const ContactEpisode* first_contact(const FewBodyResult& r) {
  return r.contacts.empty() ? nullptr : &r.contacts.front();
}

// The law's binary closed forms at approach speed v₀ (nullopt: none; the
// tightest ARKODE run is the reference).
struct LawForms {
  double restitution = nan;
  std::optional<double> duration, max_overlap;
  bool friction_impulse_exact = false;  // ∫|F_n|dt = m*(1+e)v₀ (no attraction)
};

LawForms law_forms(const LawSelection& law, double v0, double m_eff, double r_eff) {
  LawForms f;
  switch (law.model) {
    case ContactModel::spring_dashpot: {
      const SpringDashpotParams& p = law.spring_dashpot;
      f.restitution = closed_form::spring_dashpot::restitution(p, m_eff);
      f.duration = closed_form::spring_dashpot::contact_duration(p, m_eff);
      f.max_overlap = closed_form::spring_dashpot::max_overlap(p, v0, m_eff);
      f.friction_impulse_exact = p.restitution == 1.0;
      break;
    }
    case ContactModel::walton_braun: {
      const WaltonBraunParams& p = law.walton_braun;
      f.restitution = closed_form::walton_braun::restitution(p);
      f.duration = closed_form::walton_braun::contact_duration(p, v0, m_eff);
      f.max_overlap = closed_form::walton_braun::max_overlap(p, v0, m_eff);
      f.friction_impulse_exact = true;
      break;
    }
    case ContactModel::hertz_mindlin: {
      const HertzMindlinParams& p = law.hertz_mindlin;
      f.restitution = closed_form::hertz::tsuji_restitution(HertzMindlinLaw::tsuji_alpha(p.restitution));
      if (p.restitution == 1.0) {
        f.duration = closed_form::hertz::exact_elastic_contact_duration(p, v0, m_eff, r_eff);
        f.max_overlap = closed_form::hertz::max_overlap(p, v0, m_eff, r_eff);
      }
      f.friction_impulse_exact = p.restitution == 1.0;
      break;
    }
    case ContactModel::paper: throw std::logic_error("law_forms: the paper law's cases are contact_cases()");
  }
  return f;
}

// An upper bound of the contact time for the run's duration: the closed form,
// or the undamped linear spring's π√(m*/k) scaled ×3 for Hertz (whose
// stiffness at the impact's overlap is softer than its bound).
double duration_bound(const LawSelection& law, const LawForms& f, double v0, double m_eff, double r_eff) {
  if (f.duration) return *f.duration;
  const HertzMindlinParams elastic{law.hertz_mindlin.youngs_modulus, law.hertz_mindlin.poisson_ratio, 1.0, 0.0};
  return 2.0 * closed_form::hertz::exact_elastic_contact_duration(elastic, v0, m_eff, r_eff);
}

void add_episode_observables(ContactCase& c, const LawForms& f) {
  c.observables.push_back({"restitution", "", f.restitution, [](const FewBodyResult& r) {
                             const auto* e = first_contact(r);
                             return e && e->ended() ? e->restitution() : nan;
                           }});
  c.observables.push_back({"contact duration", "s", f.duration, [](const FewBodyResult& r) {
                             const auto* e = first_contact(r);
                             return e && e->ended() ? e->t_end - e->t_start : nan;
                           }});
  c.observables.push_back({"max overlap", "m", f.max_overlap, [](const FewBodyResult& r) {
                             const auto* e = first_contact(r);
                             return e ? e->max_overlap : nan;
                           }});
}

ContactCase base(const LawSelection& law, const std::string& name, const std::string& title) {
  ContactCase c;
  c.system.law = law;
  c.name = std::string(to_string(law.model)) + "-" + name;
  c.title = title + " (" + to_string(law.model) + ")";
  return c;
}

ContactCase binary_equal(const LawSelection& law) {
  ContactCase c = base(law, "binary_equal", "Binary normal impact, equal grains");
  c.arkode_tolerance = 1e-6;
  c.description = "Two paper grains approach head-on at 0.5 m/s, gravity off; m* = m/2, R* = R/2. "
                  "Judged on the law's closed forms (docs/model.md \"Contact laws\").";
  c.system.gravity = Vec3::Zero();
  const double v0 = 0.5;
  add_grain(c, Vec3(-1.0005e-3, 0, 0), Vec3(0.5 * v0, 0, 0));
  add_grain(c, Vec3(1.0005e-3, 0, 0), Vec3(-0.5 * v0, 0, 0));
  const double m_eff = 0.5 * c.system.mass[0], r_eff = 0.5 * grain_radius;
  const LawForms f = law_forms(law, v0, m_eff, r_eff);
  c.duration = 2e-6 / v0 + 2.0 * duration_bound(law, f, v0, m_eff, r_eff);
  add_episode_observables(c, f);
  return c;
}

ContactCase wall_impact(const LawSelection& law) {
  ContactCase c = base(law, "wall_impact", "Sphere–wall normal impact");
  c.arkode_tolerance = 1e-6;
  c.description = "A paper grain strikes the wall z = 0 at 0.5 m/s, gravity off; m* = m, R* = R.";
  c.system.gravity = Vec3::Zero();
  c.system.walls.push_back({Vec3::Zero(), Vec3::UnitZ()});
  const double v0 = 0.5;
  add_grain(c, Vec3(0, 0, grain_radius + 1e-6), Vec3(0, 0, -v0));
  const double m = c.system.mass[0];
  const LawForms f = law_forms(law, v0, m, grain_radius);
  c.duration = 1e-6 / v0 + 2.0 * duration_bound(law, f, v0, m, grain_radius);
  add_episode_observables(c, f);
  return c;
}

// v_n = 0.5, v_t = 1.0 on the wall: gross sliding throughout. The normal
// motion does not feel the friction (a wall's normal is fixed), so e is the
// law's. The rigid-body Coulomb results v_t' = v_t − μ(1+e)v_n,
// ω'R = (5/2)μ(1+e)v_n need ∫|F_n|dt = m(1+e)v_n: exact where F_n ≥ 0
// throughout (Walton–Braun; undamped laws); with the dashpot's attraction
// the friction impulse is larger, judged against ARKODE.
ContactCase oblique_sliding(const LawSelection& law) {
  ContactCase c = base(law, "oblique_sliding", "Oblique wall impact, gross sliding");
  c.system.gravity = Vec3::Zero();
  c.system.walls.push_back({Vec3::Zero(), Vec3::UnitZ()});
  const double vn = 0.5, vt = 1.0, mu = law_friction(c.system.contact, law);
  add_grain(c, Vec3(0, 0, grain_radius + 1e-6), Vec3(vt, 0, -vn));
  const double m = c.system.mass[0];
  const LawForms f = law_forms(law, vn, m, grain_radius);
  c.description = "A paper grain hits the floor at v_n = 0.5 m/s, v_t = 1.0 m/s, no spin, gravity off. Normal "
                  "restitution: the law's closed form. Tangential speed and spin after: the rigid-body Coulomb "
                  "result where F_n ≥ 0 throughout, else the tightest ARKODE run.";
  c.duration = 1e-6 / vn + 2.0 * duration_bound(law, f, vn, m, grain_radius);
  const double e = f.restitution;
  std::optional<double> vt_after, spin_after;
  if (f.friction_impulse_exact) {
    vt_after = vt - mu * (1.0 + e) * vn;
    spin_after = 2.5 * mu * (1.0 + e) * vn;
  }
  c.observables.push_back({"normal restitution", "", e,
                           [vn](const FewBodyResult& r) { return r.final_state.v[0].z() / vn; }});
  c.observables.push_back({"tangential speed after", "m/s", vt_after,
                           [](const FewBodyResult& r) { return r.final_state.v[0].x(); }, vt});
  c.observables.push_back({"spin × radius after", "m/s", spin_after,
                           [](const FewBodyResult& r) { return r.final_state.w[0].y() * grain_radius; }, vt});
  return c;
}

// A grain resting on the floor at the law's static overlap under m g,
// launched at 0.1 m/s without spin: v = v₀ − μ g t until t* = 2v₀/(7μg),
// then rolling at 5v₀/7 (closed forms of any Coulomb law).
ContactCase sliding_to_rolling(const LawSelection& law) {
  ContactCase c = base(law, "sliding_to_rolling", "Sliding → rolling on a floor");
  c.system.walls.push_back({Vec3::Zero(), Vec3::UnitZ()});
  const double v0 = 0.1, g = c.system.gravity.norm(), mu = law_friction(c.system.contact, law);
  const double m = sphere_mass(grain_radius, grain_density);
  double rest = 0.0;  // static overlap under W = m g
  switch (law.model) {
    case ContactModel::spring_dashpot: rest = m * g / law.spring_dashpot.kn; break;
    case ContactModel::walton_braun: rest = m * g / law.walton_braun.k_load; break;
    case ContactModel::hertz_mindlin: rest = closed_form::hertz::static_overlap(law.hertz_mindlin, m * g, grain_radius); break;
    case ContactModel::paper: break;
  }
  c.description = "A paper grain resting on the floor at the law's static overlap under m g is launched at "
                  "v₀ = 0.1 m/s without spin: v = v₀ − μ g t until t* = 2v₀/(7μg), then it rolls at 5v₀/7.";
  add_grain(c, Vec3(0, 0, grain_radius - rest), Vec3(v0, 0, 0));
  const double t_star = closed_form::rolling_onset_time(v0, mu, g);
  c.duration = 1.5 * t_star;
  c.output_interval = t_star / 200.0;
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

// The law with μ = mu (the oblique sticking case's μ = 10).
LawSelection with_friction(LawSelection law, double mu) {
  switch (law.model) {
    case ContactModel::spring_dashpot: law.spring_dashpot.mu = mu; break;
    case ContactModel::hertz_mindlin: law.hertz_mindlin.mu = mu; break;
    case ContactModel::walton_braun: law.walton_braun.mu = mu; break;
    case ContactModel::paper: break;
  }
  return law;
}

// v_n = 0.5, v_t = 0.1, μ = 10 on the wall: far below gross sliding. Exact
// for any law: the normal restitution (a wall's normal does not turn) and
// ω'R = (5/2)(v_t − v_t') (one force at the wall's lever R gives both
// impulses); the tangential outcome, which the spring decides, against ARKODE.
ContactCase oblique_sticking(const LawSelection& law) {
  ContactCase c = base(with_friction(law, 10.0), "oblique_sticking", "Oblique wall impact, sticking (μ = 10)");
  c.system.gravity = Vec3::Zero();
  c.system.walls.push_back({Vec3::Zero(), Vec3::UnitZ()});
  const double vn = 0.5, vt = 0.1;
  add_grain(c, Vec3(0, 0, grain_radius + 1e-6), Vec3(vt, 0, -vn));
  const double m = c.system.mass[0];
  const LawForms f = law_forms(c.system.law, vn, m, grain_radius);
  c.description = "A paper grain hits the floor at v_n = 0.5 m/s, v_t = 0.1 m/s with μ = 10, gravity off: the "
                  "contact sticks. Exact for any law: the law's normal restitution and ω'R = (5/2)(v_t − v_t'); "
                  "the tangential speed after against the tightest ARKODE run.";
  c.duration = 1e-6 / vn + 2.0 * duration_bound(c.system.law, f, vn, m, grain_radius);
  c.observables = oblique_sticking_observables(f.restitution, vn, vt);
  return c;
}

// L_z of two spheres about the origin: Σ m (x × v)_z + I ω_z [kg m²/s].
double angular_momentum_z(const FewBodySystem& s, const FewBodyState& x) {
  double l = 0.0;
  for (std::size_t k = 0; k < x.x.size(); ++k) l += s.mass[k] * x.x[k].cross(x.v[k]).z() + s.inertia[k] * x.w[k].z();
  return l;
}

// Two grains head-on along x at 0.5 m/s, spinning ±500 rad/s (opposite: no
// slip at the contact, no tangential force, spins unchanged exactly) or both
// +500 rad/s (same: gross sliding; the spins after against ARKODE, since
// the lever R − ξ/2 varies through the contact). Exact in both: the law's
// restitution, and L_z conserved, as the lever R − ξ/2 on both spheres
// makes the spins' torques −(2R − ξ) n̂ × F_s = −d n̂ × F_s cancel the force
// pair's moment (d = |x_i − x_j|; with the lever R they would not).
ContactCase spinning_pair(const LawSelection& law, bool opposite) {
  ContactCase c = base(law, opposite ? "opposite_spin" : "same_spin",
                       opposite ? "Two spheres with equal and opposite spin" : "Two spheres with equal spin (gross sliding)");
  c.system.gravity = Vec3::Zero();
  const double v0 = 0.5, w0 = 500.0;
  add_grain(c, Vec3(-1.0005e-3, 0, 0), Vec3(0.5 * v0, 0, 0), Vec3(0, 0, w0));
  add_grain(c, Vec3(1.0005e-3, 0, 0), Vec3(-0.5 * v0, 0, 0), Vec3(0, 0, opposite ? -w0 : w0));
  const double m_eff = 0.5 * c.system.mass[0], r_eff = 0.5 * grain_radius;
  const LawForms f = law_forms(law, v0, m_eff, r_eff);
  c.description = opposite ? "Two paper grains collide head-on along x at 0.5 m/s with spins ±500 rad/s about z: "
                             "their surfaces move together at the contact, no tangential force acts, the spins "
                             "stay 500 and −500 rad/s exactly; e is the law's closed form; L_z is conserved."
                           : "As opposite_spin but both spin +500 rad/s: the surfaces slip at 2ωR = 1 m/s and "
                             "friction stays at μ|F_n|. The spins after against the tightest ARKODE run (the "
                             "torque's lever R − ξ/2 changes through the contact); e is the law's closed form; "
                             "L_z is conserved exactly by the lever R − ξ/2 on both spheres.";
  c.duration = 2e-6 / v0 + 2.0 * duration_bound(law, f, v0, m_eff, r_eff);
  c.observables.push_back({"restitution", "", f.restitution, [](const FewBodyResult& r) {
                             const auto* e = first_contact(r);
                             return e && e->ended() ? e->restitution() : nan;
                           }});
  const std::optional<double> spin0 = opposite ? std::optional<double>(w0) : std::nullopt;
  const std::optional<double> spin1 = opposite ? std::optional<double>(-w0) : std::nullopt;
  c.observables.push_back({"spin of sphere 0 after", "1/s", spin0,
                           [](const FewBodyResult& r) { return r.final_state.w[0].z(); }, w0});
  c.observables.push_back({"spin of sphere 1 after", "1/s", spin1,
                           [](const FewBodyResult& r) { return r.final_state.w[1].z(); }, w0});
  // relative to the spins' own angular momentum 2 I ω₀
  const FewBodySystem sys = c.system;
  const FewBodyState start = c.initial;
  const double l0 = angular_momentum_z(sys, start), scale = 2.0 * sys.inertia[0] * w0;
  c.observables.push_back({"L_z change / (2 I ω₀)", "", 0.0,
                           [sys, l0, scale](const FewBodyResult& r) {
                             return (angular_momentum_z(sys, r.final_state) - l0) / scale;
                           },
                           1.0});
  return c;
}

// binary_equal with the law made undamped and frictionless: e = 1, energy kept.
ContactCase elastic(LawSelection law) {
  switch (law.model) {
    case ContactModel::spring_dashpot: law.spring_dashpot.restitution = 1.0, law.spring_dashpot.mu = 0.0; break;
    case ContactModel::hertz_mindlin: law.hertz_mindlin.restitution = 1.0, law.hertz_mindlin.mu = 0.0; break;
    case ContactModel::walton_braun:
      law.walton_braun.k_unload = law.walton_braun.k_load, law.walton_braun.mu = 0.0;
      break;
    case ContactModel::paper: break;
  }
  ContactCase c = binary_equal(law);
  c.name = std::string(to_string(law.model)) + "-elastic";
  c.title = std::string("Elastic contact (") + to_string(law.model) + ", undamped, μ = 0)";
  c.description = "binary_equal with the law undamped (spring_dashpot and hertz_mindlin: restitution = 1; "
                  "walton_braun: k_unload = k_load) and μ = 0: e = 1 and energy is conserved to the "
                  "integrator's accuracy. Hertz: T = 2.8683 (m*²/(R* E*² v₀))^{1/5}.";
  c.observables.push_back({"energy final/initial", "", 1.0, [](const FewBodyResult& r) {
                             return r.energy_final / r.energy_initial;
                           }});
  return c;
}

}  // namespace

std::vector<ContactCase> law_contact_cases(ContactModel model) {
  if (model == ContactModel::paper) return contact_cases();
  LawSelection law;
  law.model = model;
  return {binary_equal(law),       wall_impact(law),          oblique_sliding(law),
          oblique_sticking(law),   sliding_to_rolling(law),   spinning_pair(law, true),
          spinning_pair(law, false), elastic(law)};
}

}  // namespace impactdem
