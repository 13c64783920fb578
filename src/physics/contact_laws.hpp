#pragma once
// The contact-law family (docs/model.md "Contact laws"; scene key [contact]
// model). A law is one unit, a struct in physics/law_<name>.hpp on one
// interface (after HOOMD-blue's pair evaluators, docs/architecture.md
// "A contact law"):
//   Params                                the scene's keys, SI
//   evaluate<T>(params, kinematics, pair scale, history, Δt) → ContactForceT<T>
//                                          branch-free on the lane type T
//   normal_energy, tangential_energy       stored energy [J]
//   stability(params, pair scale, ξ_b)     the stiffest mode, Δt_crit
//   dissipative, friction
//   keeps_max_overlap                      the history carries ξ_m (the bed
//                                          stores it per slot only then)
// plus the continuous-time forms its ARKODE switches need
// (fewbody/arkode_model.cpp, arkode_events.cpp). The paper law keeps its
// own headers (normal_law, tangential_law, contact_force, contact_energy,
// stability, closed_forms) and is wrapped as PaperLaw, which calls them
// unchanged: every path evaluates it with the same operations and bits.
#include <string>
#include <type_traits>

#include "physics/contact_energy.hpp"
#include "physics/law_hertz_mindlin.hpp"
#include "physics/law_spring_dashpot.hpp"
#include "physics/law_params.hpp"
#include "physics/law_walton_braun.hpp"

namespace impactdem {

// The paper's hysteretic law (physics/normal_law.hpp, tangential_law.hpp,
// contact_force.hpp) on the family's interface; R* and m* unused.
struct PaperLaw {
  using Params = ContactParams;
  static constexpr const char* name = "paper";
  static constexpr bool keeps_max_overlap = false;
  template <class T>
  IMPACTDEM_LANES_INLINE static ContactForceT<T> evaluate(const Params& p, const Kinematics<T>& k,
                                                          const PairScaleT<T>&, ContactHistoryT<T>& h,
                                                          const T& dt) {
    return evaluate_contact(p, k, h.spring, dt);
  }
  static double normal_energy(const Params& p, const PairScale&, double overlap, const ContactHistory&) {
    return normal_elastic_energy(p, overlap);
  }
  static double tangential_energy(const Params& p, const PairScale&, double, const Vec3& spring) {
    return tangential_elastic_energy(p, spring);
  }
  static bool dissipative(const Params& p) { return p.gamma_n > 0.0 || p.mu > 0.0; }
  static double friction(const Params& p) { return p.mu; }
  static StabilityLimit stability(const Params& p, const PairScale& s, double) { return stability_limit(p, s.m_eff); }
};

// f(Law{}, params) for the selected law: the one switch on the model.
template <class F>
decltype(auto) visit_law(const ContactParams& paper, const LawSelection& law, F&& f) {
  switch (law.model) {
    case ContactModel::spring_dashpot: return f(SpringDashpotLaw{}, law.spring_dashpot);
    case ContactModel::hertz_mindlin: return f(HertzMindlinLaw{}, law.hertz_mindlin);
    case ContactModel::walton_braun: return f(WaltonBraunLaw{}, law.walton_braun);
    case ContactModel::paper: break;
  }
  return f(PaperLaw{}, paper);
}

// The parameters of `Law` in a selection (the paper's are ContactParams).
template <class Law>
const typename Law::Params& law_params(const ContactParams& paper, const LawSelection& law) {
  if constexpr (std::is_same_v<Law, SpringDashpotLaw>) return law.spring_dashpot;
  else if constexpr (std::is_same_v<Law, HertzMindlinLaw>) return law.hertz_mindlin;
  else if constexpr (std::is_same_v<Law, WaltonBraunLaw>) return law.walton_braun;
  else return paper;
}

// Whether the selected law's history carries ξ_m besides the spring.
inline bool law_keeps_max_overlap(const LawSelection& law) {
  return visit_law(ContactParams{}, law, [](auto l, const auto&) { return decltype(l)::keeps_max_overlap; });
}

// The contact of a scene that is stiffest for the stability limit: the
// lightest m*, the largest R* and the deepest overlap ξ_b any contact may
// reach (the overlap guard's limit, fewbody/system.cpp).
struct StiffestContact {
  double m_eff = 0.0;
  double r_eff = 0.0;
  double deepest_overlap = 0.0;
};

inline StabilityLimit law_stability_limit(const ContactParams& paper, const LawSelection& law,
                                          const StiffestContact& c) {
  return visit_law(paper, law, [&](auto l, const auto& p) {
    return decltype(l)::stability(p, PairScale{c.m_eff, c.r_eff}, c.deepest_overlap);
  });
}
// The same for a scheme stable for ω Δt < K: Δt_crit = K/ω_max.
inline StabilityLimit law_stability_limit(const ContactParams& paper, const LawSelection& law,
                                          const StiffestContact& c, double k_critical) {
  StabilityLimit s = law_stability_limit(paper, law, c);
  s.dt_critical = k_critical / s.omega_max;
  s.dt_safe = 0.1 * s.dt_critical;
  return s;
}

inline bool law_is_dissipative(const ContactParams& paper, const LawSelection& law) {
  return visit_law(paper, law, [](auto l, const auto& p) { return decltype(l)::dissipative(p); });
}
inline double law_friction(const ContactParams& paper, const LawSelection& law) {
  return visit_law(paper, law, [](auto l, const auto& p) { return decltype(l)::friction(p); });
}

}  // namespace impactdem
