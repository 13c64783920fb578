#pragma once
// The contact laws' names and scene keys (docs/model.md "Contact laws";
// docs/scenes.md "[contact]"): which law a scene selects, and the
// parameters of each law other than the paper's (those are ContactParams,
// physics/contact_params.hpp). The laws themselves are their units,
// physics/law_<name>.hpp, gathered in physics/contact_laws.hpp; this header
// holds no equation, so the engine's headers can carry a selection
// without the law units.
#include <optional>
#include <string>
#include <string_view>

namespace impactdem {

enum class ContactModel { paper, spring_dashpot, hertz_mindlin, walton_braun };

inline constexpr ContactModel kContactModels[] = {ContactModel::paper, ContactModel::spring_dashpot,
                                                  ContactModel::hertz_mindlin, ContactModel::walton_braun};

inline const char* to_string(ContactModel m) {
  switch (m) {
    case ContactModel::paper: return "paper";
    case ContactModel::spring_dashpot: return "spring_dashpot";
    case ContactModel::hertz_mindlin: return "hertz_mindlin";
    case ContactModel::walton_braun: return "walton_braun";
  }
  return "unknown";
}

inline std::optional<ContactModel> parse_contact_model(std::string_view name) {
  for (ContactModel m : kContactModels)
    if (name == to_string(m)) return m;
  return std::nullopt;
}

// "\"paper\", \"spring_dashpot\", …" for messages.
inline std::string contact_model_list() {
  std::string s;
  for (ContactModel m : kContactModels) s += (s.empty() ? "\"" : ", \"") + std::string(to_string(m)) + "\"";
  return s;
}

// Linear spring–dashpot (physics/law_spring_dashpot.hpp).
struct SpringDashpotParams {
  double kn = 1000.0;              // k_n [N/m]
  double kt = 1000.0;              // k_t [N/m]
  double restitution = 0.5;        // binary normal e, 0 < e ≤ 1
  double mu = 0.1;                 // μ ≥ 0
  double tangential_damping = 0.0; // x_γt ≥ 0: η_t = x_γt c
};

// Hertz–Mindlin (physics/law_hertz_mindlin.hpp).
struct HertzMindlinParams {
  double youngs_modulus = 1e7;   // E [Pa]
  double poisson_ratio = 0.3;    // ν, −1 < ν ≤ 1/2
  double restitution = 0.5;      // e of Tsuji's damping, 0 < e ≤ 1
  double mu = 0.1;               // μ ≥ 0
};

// Walton–Braun (physics/law_walton_braun.hpp).
struct WaltonBraunParams {
  double k_load = 1000.0;    // k₁ [N/m]
  double k_unload = 4000.0;  // k₂ ≥ k₁ [N/m] (e = √(k₁/k₂) = 0.5)
  double kt = 1000.0;        // k_t [N/m]
  double mu = 0.1;           // μ ≥ 0
};

// Which law a scene uses, with the parameters of the three laws beside the
// paper's (the paper's stay in ContactParams, where every path reads them).
struct LawSelection {
  ContactModel model = ContactModel::paper;
  SpringDashpotParams spring_dashpot;
  HertzMindlinParams hertz_mindlin;
  WaltonBraunParams walton_braun;
};

}  // namespace impactdem
