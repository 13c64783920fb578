#pragma once
// The integrator study for a contact law other than the paper's
// (`impactdem integrators --laws`, docs/integrators.md "Per contact law"):
// the law's single-contact validation cases (validation/law_contact_cases.cpp)
// as study cases, and the stability limit measured on the law's own contact.
#include <string>
#include <vector>

#include "integrators/integrator_cases.hpp"
#include "schemes/integrator_method.hpp"

namespace impactdem {

// The law's cases under their short names (binary, wall, oblique_sliding,
// sliding_to_rolling, elastic): each observable of the validation case
// (restitution, contact duration, largest overlap, speeds after) with its
// closed form where it has one (else the tight ARKODE run judges it);
// T = the contact duration of the tight ARKODE run (`reference_duration`
// runs it), the Δt ladder T/k; the order is fitted on the first observable.
std::vector<StudyCase> law_study_cases(ContactModel model);

// The contact duration of the case's first contact in an ARKODE run at
// rtol = atol = 1e-12 [s].
double reference_duration(const StudyCase& c);

// The stability limit of `method` measured on the case's contact:
// Δt_predicted = K/ω_max of the law's stiffest mode (physics/contact_laws.hpp,
// law_stability_limit, with the scheme's run-time K), and Δt_measured the
// largest Δt (up in factors of 1.25 from Δt_predicted/8, then bisection to
// 1 %; at most 8 Δt_predicted) at which one run of the case ends without a
// guard stop and with an energy at most 5 % above its start (the contact
// dissipates or keeps energy: a run that gains more is no longer the
// contact's physics). Δt_measured = 0: not even Δt_predicted/8 passes.
struct LawStability {
  double dt_predicted = 0.0;  // [s]
  double dt_measured = 0.0;   // [s]
};
LawStability measure_law_stability(const StudyCase& c, IntegratorMethod method);

}  // namespace impactdem
