#pragma once
// The single-contact validation cases of `impactdem contact` (validation/README.md).
// Each case is a few-particle scene plus the observables it is judged on,
// each with its closed form where one exists (physics/closed_forms.hpp);
// observables without one are judged against the tightest ARKODE run.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fewbody/system.hpp"

namespace impactdem {

struct Observable {
  std::string name;
  std::string unit;
  std::optional<double> closed_form;
  // Value from a finished run; NaN if the run does not show it.
  std::function<double(const FewBodyResult&)> measure;
  // Errors are |x − ref| / max(|ref|, scale): relative, with an absolute floor
  // for references that are (close to) zero.
  double scale = 0.0;
};

struct ContactCase {
  std::string name;         // file-name safe
  std::string title;
  std::string description;  // the setup and the closed form, in words
  FewBodySystem system;
  FewBodyState initial;
  double duration = 0.0;
  double output_interval = 0.0;  // > 0 when an observable reads a sample at a set time
  std::vector<Observable> observables;
  // Acceptance (validation/README.md): ARKODE at rtol 1e-10 must be within
  // this largest relative error of the reference. 1e-6 where the reference
  // is a closed form of the same model (one normal contact: the binary and
  // wall cases), 1e-2 elsewhere (closed forms that neglect part of the model,
  // e.g. the normal turning during an oblique contact).
  double arkode_tolerance = 1e-2;
  // Verlet is also run with the synchronized tangential update
  // (physics/tangential_update.hpp): the cases of static friction at a size ratio.
  bool both_tangential_updates = false;
  // Contacts that load the lightest particle at once (the groove: 2). Their
  // stiffnesses add, so the stability limit and the contact time of the
  // Δt ladders are those of m*/n.
  int contacts_at_once = 1;
  double ladder_mass() const { return system.lightest_effective_mass() / contacts_at_once; }
};

// The paper law's cases (validation/<case>/).
std::vector<ContactCase> contact_cases();
// The one of them named `name`; throws std::out_of_range for another name.
ContactCase contact_case(const std::string& name);
// The cases of one law, named "<law>-<case>" (validation/<law>-<case>/,
// validation/law_contact_cases.cpp); for the paper law, contact_cases().
std::vector<ContactCase> law_contact_cases(ContactModel model);

// Paper grain (R = 1 mm, ρ = 200 kg/m³) and projectile (D = 1.5 cm, 11.3 g).
inline constexpr double grain_radius = 1e-3;
inline constexpr double grain_density = 200.0;
inline constexpr double projectile_radius = 7.5e-3;
inline constexpr double projectile_density = 6394.0;

// The observables of a grain's oblique wall impact in the sticking regime
// (v_n toward the floor z = 0, v_t along x), whatever the law: the normal
// restitution (closed form e), the tangential speed after (the tightest
// ARKODE run) and ω'R − (5/2)(v_t − v_t') = 0 (one force at the wall's
// lever R gives the linear and the angular impulse).
std::vector<Observable> oblique_sticking_observables(double e, double vn, double vt);

}  // namespace impactdem
