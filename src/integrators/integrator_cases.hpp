#pragma once
// The cases of `impactdem integrators` (docs/integrators.md §3): the
// single-contact cases of validation/contact_cases.cpp under short names,
// and two multi-contact scenes with simultaneous contacts. Each observable
// has a key of integrators.json ("restitution", "duration", "max_overlap",
// "velocities", "energy_drift", ...) and a closed form where one exists;
// the others are judged against a tight ARKODE run.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fewbody/system.hpp"

namespace impactdem {

struct StudyObservable {
  std::string key;
  std::optional<std::vector<double>> closed_form;
  // A finished run's values (one or more numbers; NaN where the run does not show them).
  std::function<std::vector<double>(const FewBodyResult&)> measure;
  // error = max_k |x_k − ref_k| / |ref_k| when scale = 0 (relative),
  //         max_k |x_k − ref_k| / scale otherwise (relative to a scale of the case)
  double scale = 0.0;
};

struct StudyCase {
  std::string name;
  std::string title;
  FewBodySystem system;
  FewBodyState initial;
  double duration = 0.0;
  double contact_time = 0.0;  // T of the stiffest contact (closed form): the Δt ladder is T/k
  std::vector<StudyObservable> observables;
  std::string order_key;      // the observable whose error the convergence order is fitted on
};

// binary, wall, projectile_grain, oblique_sliding, oblique_sticking,
// bounce_to_rest, elastic, newton_cradle, column, and the roll-off test at
// the size ratios 1, 3, 7.5, 20, 100 (roll_off_ratio1 … roll_off_ratio100)
// and from the groove of two fixed spheres (groove_ratio1 … groove_ratio100).
std::vector<StudyCase> integrator_cases();

}  // namespace impactdem
