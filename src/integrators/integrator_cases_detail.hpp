#pragma once
// Helpers shared by the two files of the integrator study's cases
// (integrator_cases.cpp: single contacts; integrator_cases_multi.cpp: the
// other scenes).
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "integrators/integrator_cases.hpp"
#include "validation/contact_cases.hpp"

namespace impactdem::study_cases {

inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();
using Values = std::vector<double>;

const ContactEpisode* first_contact(const FewBodyResult& r);
// The setup of validation case `v` (name, title, system, start, duration)
// under the study's `name`, without observables or T.
StudyCase setup_of(const ContactCase& v, const std::string& name);
// The setup of contact_cases()' case `contact_name`, renamed, with T.
StudyCase from_contact_case(const std::string& contact_name, const std::string& name);
// "restitution", "duration", "max_overlap" of the first episode.
void add_episode_observables(StudyCase& c, std::optional<double> e, std::optional<double> duration,
                             std::optional<double> max_overlap);
// "velocities": every v and ω R after the run, error relative to v_scale.
StudyObservable velocities_after(std::optional<Values> closed, double v_scale);

StudyCase oblique_sliding();
StudyCase oblique_sticking();
StudyCase bounce_to_rest();
StudyCase newton_cradle();
StudyCase column();
StudyCase roll_off(const std::string& ratio);  // "1", "3", "7p5", "20", "100"
StudyCase groove(const std::string& ratio);    // the same ratios

}  // namespace impactdem::study_cases
