#pragma once
// The one home of the names `[integrator] method` and `scheme` accept
// (docs/integrators.md, docs/arkode.md §3).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "schemes/integrator_method.hpp"

namespace impactdem {

// "verlet", "arkode", "euler", ... in the order of the enum.
const std::vector<std::pair<IntegratorMethod, std::string_view>>& integrator_method_table();
std::string_view to_string(IntegratorMethod method);
std::optional<IntegratorMethod> parse_integrator_method(std::string_view name);
// "a, b, c" of every method name (for error messages).
std::string integrator_method_list();

// SUNDIALS 6.4 Butcher tables `scheme` accepts with method = "arkode" (the
// names of ARKODE_ERKTableID / ARKODE_DIRKTableID in arkode_butcher_*.h):
// every embedded explicit table (orders 2–8) and every DIRK table, the
// DIRK and ERK halves of the ARK pairs included. Left out: the fixed-step
// ARKODE_KNOTH_WOLKE_3_3 (no embedding, so no error control).
struct ArkodeTable {
  std::string_view name;
  bool implicit;  // DIRK (ARKStep, fully implicit) or ERK (ERKStep)
  int order;      // order of the method (the q of its name X_s_p_q)
};
const std::vector<ArkodeTable>& arkode_tables();
// "explicit" and "implicit" resolve to the default tables (docs/arkode.md §3).
std::optional<ArkodeTable> find_arkode_table(std::string_view scheme);
std::string arkode_scheme_list();

}  // namespace impactdem
