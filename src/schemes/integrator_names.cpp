#include "schemes/integrator_names.hpp"

namespace impactdem {

const std::vector<std::pair<IntegratorMethod, std::string_view>>& integrator_method_table() {
  using M = IntegratorMethod;
  static const std::vector<std::pair<M, std::string_view>> t = {
      {M::verlet, "verlet"},
      {M::arkode, "arkode"},
      {M::euler, "euler"},
      {M::symplectic_euler, "symplectic_euler"},
      {M::position_verlet, "position_verlet"},
      {M::beeman, "beeman"},
      {M::gear3, "gear3"},
      {M::gear4, "gear4"},
      {M::gear5, "gear5"},
      {M::rk4, "rk4"},
      {M::forest_ruth, "forest_ruth"},
      {M::omelyan, "omelyan"}};
  return t;
}

std::string_view to_string(IntegratorMethod method) {
  for (const auto& [m, name] : integrator_method_table())
    if (m == method) return name;
  return "?";
}

std::optional<IntegratorMethod> parse_integrator_method(std::string_view name) {
  for (const auto& [m, n] : integrator_method_table())
    if (n == name) return m;
  return std::nullopt;
}

std::string integrator_method_list() {
  std::string s;
  for (const auto& [m, name] : integrator_method_table()) s += (s.empty() ? "" : ", ") + std::string(name);
  return s;
}

const std::vector<ArkodeTable>& arkode_tables() {
  static const std::vector<ArkodeTable> t = {
      // explicit (ERKStep), arkode_butcher_erk.h
      {"ARKODE_HEUN_EULER_2_1_2", false, 2},
      {"ARKODE_BOGACKI_SHAMPINE_4_2_3", false, 3},
      {"ARKODE_ARK324L2SA_ERK_4_2_3", false, 3},
      {"ARKODE_ZONNEVELD_5_3_4", false, 4},
      {"ARKODE_ARK436L2SA_ERK_6_3_4", false, 4},
      {"ARKODE_SAYFY_ABURUB_6_3_4", false, 4},
      {"ARKODE_ARK437L2SA_ERK_7_3_4", false, 4},
      {"ARKODE_CASH_KARP_6_4_5", false, 5},
      {"ARKODE_FEHLBERG_6_4_5", false, 5},
      {"ARKODE_DORMAND_PRINCE_7_4_5", false, 5},
      {"ARKODE_ARK548L2SA_ERK_8_4_5", false, 5},
      {"ARKODE_ARK548L2SAb_ERK_8_4_5", false, 5},
      {"ARKODE_VERNER_8_5_6", false, 6},
      {"ARKODE_FEHLBERG_13_7_8", false, 8},
      // implicit (ARKStep, fully implicit), arkode_butcher_dirk.h
      {"ARKODE_SDIRK_2_1_2", true, 2},
      {"ARKODE_BILLINGTON_3_3_2", true, 2},
      {"ARKODE_TRBDF2_3_3_2", true, 2},
      {"ARKODE_KVAERNO_4_2_3", true, 3},
      {"ARKODE_ARK324L2SA_DIRK_4_2_3", true, 3},
      {"ARKODE_ESDIRK324L2SA_4_2_3", true, 3},
      {"ARKODE_ESDIRK325L2SA_5_2_3", true, 3},
      {"ARKODE_ESDIRK32I5L2SA_5_2_3", true, 3},
      {"ARKODE_CASH_5_2_4", true, 4},
      {"ARKODE_CASH_5_3_4", true, 4},
      {"ARKODE_SDIRK_5_3_4", true, 4},
      {"ARKODE_KVAERNO_5_3_4", true, 4},
      {"ARKODE_ARK436L2SA_DIRK_6_3_4", true, 4},
      {"ARKODE_ARK437L2SA_DIRK_7_3_4", true, 4},
      {"ARKODE_ESDIRK436L2SA_6_3_4", true, 4},
      {"ARKODE_ESDIRK43I6L2SA_6_3_4", true, 4},
      {"ARKODE_QESDIRK436L2SA_6_3_4", true, 4},
      {"ARKODE_ESDIRK437L2SA_7_3_4", true, 4},
      {"ARKODE_KVAERNO_7_4_5", true, 5},
      {"ARKODE_ARK548L2SA_DIRK_8_4_5", true, 5},
      {"ARKODE_ARK548L2SAb_DIRK_8_4_5", true, 5},
      {"ARKODE_ESDIRK547L2SA_7_4_5", true, 5},
      {"ARKODE_ESDIRK547L2SA2_7_4_5", true, 5}};
  return t;
}

std::optional<ArkodeTable> find_arkode_table(std::string_view scheme) {
  if (scheme == "explicit") return ArkodeTable{"ARKODE_DORMAND_PRINCE_7_4_5", false, 5};
  if (scheme == "implicit") return ArkodeTable{"ARKODE_ARK548L2SA_DIRK_8_4_5", true, 5};
  for (const ArkodeTable& t : arkode_tables())
    if (t.name == scheme) return t;
  return std::nullopt;
}

std::string arkode_scheme_list() {
  std::string s = "explicit, implicit";
  for (const ArkodeTable& t : arkode_tables()) s += ", " + std::string(t.name);
  return s;
}

}  // namespace impactdem
