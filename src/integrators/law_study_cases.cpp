#include "integrators/law_study_cases.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fewbody/integrate.hpp"
#include "integrators/integrator_cases_detail.hpp"
#include "physics/contact_laws.hpp"
#include "schemes/scheme.hpp"
#include "validation/contact_cases.hpp"

namespace impactdem {
namespace {

// Validation case name suffix → study case name. sliding_to_rolling is left
// out: it lasts 1.5 t* ≈ 300 contact times, too long for a ladder down to T/1280.
const std::vector<std::pair<std::string, std::string>> kCaseNames = {
    {"binary_equal", "binary"}, {"wall_impact", "wall"}, {"oblique_sliding", "oblique_sliding"}, {"elastic", "elastic"}};

// The study form of a validation observable: one value, its closed form,
// the error relative to |reference| (scale 0) or to the observable's scale
// (a reference that may be near zero, e.g. a speed after the contact).
StudyObservable study_observable(const Observable& o) {
  StudyObservable s;
  s.key = o.name;
  if (o.closed_form) s.closed_form = std::vector<double>{*o.closed_form};
  s.measure = [m = o.measure](const FewBodyResult& r) { return std::vector<double>{m(r)}; };
  s.scale = o.scale;
  return s;
}

}  // namespace

double reference_duration(const StudyCase& c) {
  IntegratorSettings s;
  s.method = IntegratorMethod::arkode;
  s.rtol = s.atol = 1e-12;
  IntegrateOptions io;
  io.duration = c.duration;
  io.output_interval = 0.0;
  io.record_samples = false;
  const FewBodyResult r = integrate(c.system, c.initial, s, io);
  if (r.contacts.empty() || !r.contacts.front().ended()) return c.duration;
  return r.contacts.front().t_end - r.contacts.front().t_start;
}

std::vector<StudyCase> law_study_cases(ContactModel model) {
  std::vector<StudyCase> out;
  const std::string prefix = std::string(to_string(model)) + "-";
  for (const ContactCase& v : law_contact_cases(model))
    for (const auto& [suffix, name] : kCaseNames)
      if (v.name == prefix + suffix) {
        StudyCase c = study_cases::setup_of(v, name);
        for (const Observable& o : v.observables) c.observables.push_back(study_observable(o));
        c.order_key = c.observables.front().key;
        c.contact_time = reference_duration(c);
        out.push_back(std::move(c));
      }
  return out;
}

LawStability measure_law_stability(const StudyCase& c, IntegratorMethod method) {
  const auto& info = schemes::scheme_info(method);
  LawStability out;
  out.dt_predicted =
      law_stability_limit(c.system.contact, c.system.law, c.system.stiffest_contact(), info.k_runtime).dt_critical;
  auto stable_at = [&](double dt) {
    IntegratorSettings s;
    s.method = method;
    s.dt = dt;
    s.allow_unstable_dt = true;
    IntegrateOptions io;
    io.duration = c.duration;
    io.output_interval = 0.0;
    io.record_samples = false;
    io.energy_guard = false;
    const FewBodyResult r = integrate(c.system, c.initial, s, io);
    return !r.failure && std::isfinite(r.energy_final) && r.energy_final <= 1.05 * r.energy_initial;
  };
  // up in factors of 1.25 from Δt_pred/8 to the first unstable Δt, then bisection to 1 %
  double lo = out.dt_predicted / 8.0;
  if (!stable_at(lo)) return out;  // dt_measured = 0: unstable already there
  double hi = lo;
  while (hi < 8.0 * out.dt_predicted && stable_at(hi * 1.25)) hi *= 1.25;
  if (hi >= 8.0 * out.dt_predicted) {
    out.dt_measured = hi;
    return out;
  }
  lo = hi;
  hi = lo * 1.25;
  while (hi - lo > 0.01 * lo) {
    const double mid = 0.5 * (lo + hi);
    (stable_at(mid) ? lo : hi) = mid;
  }
  out.dt_measured = lo;
  return out;
}

}  // namespace impactdem
