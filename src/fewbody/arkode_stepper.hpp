#pragma once
// The SUNDIALS objects of one ARKODE run behind a small RAII class: the
// SUNContext, the state and tolerance vectors, the ERKStep or ARKStep memory
// and (implicit) the dense matrix and linear solver. Every return code goes
// through sundials_check.
//
// restart() is called at t₀ and after every event: ERKStepReInit /
// ARKStepReInit when the state keeps its length, a fresh integrator when
// the length changed (a tangential spring was added or deleted); then the
// error weights, the root functions with their directions, the step bound
// and the stop time are set again.
#include <functional>
#include <string>
#include <vector>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>

namespace impactdem::arkode {

enum class Scheme { explicit_rk, implicit_dirk };

class Stepper {
 public:
  // rhs: false = not finite (the step fails); roots: g_i(t, y).
  using RhsFn = std::function<bool(double t, const double* y, double* ydot)>;
  using RootFn = std::function<void(double t, const double* y, double* g)>;

  Stepper(Scheme scheme, double rtol, RhsFn rhs, RootFn roots);
  ~Stepper();
  Stepper(const Stepper&) = delete;
  Stepper& operator=(const Stepper&) = delete;

  // atol/relative per component: the error weight of y_i is
  // 1/(rtol|y_i| + atol_i) where relative_i, else 1/(atol_i + 16 ε|y_i|)
  // (ERKStepWFtolerances: SVtolerances cannot leave rtol off a component).
  void restart(double t, const std::vector<double>& y, const std::vector<double>& atol,
               const std::vector<char>& relative, const std::vector<int>& root_directions,
               double t_stop, double h_max);
  // Bound on |h| (0 = none); may change between evolve() calls.
  void set_max_step(double h_max);

  // ERKStepEvolve/ARKStepEvolve to tout (ARK_NORMAL) or one internal step
  // (ARK_ONE_STEP). Returns ARK_SUCCESS, ARK_TSTOP_RETURN or ARK_ROOT_RETURN;
  // throws SundialsError (with ARKODE's own message) on failure.
  int evolve(double tout, bool one_step, std::vector<double>& y, double& t_ret);
  // ARKODE's rootsfound of the last ARK_ROOT_RETURN (±1 fired, 0 not).
  std::vector<int> roots_found();
  // Internal steps over all restarts.
  long steps();
  // Right-hand-side evaluations over all restarts (difference-quotient
  // Jacobian evaluations of the implicit scheme included).
  long rhs_evals() const { return rhs_evals_; }
  // A SUNDIALS Butcher table by name (schemes/integrator_names.hpp) instead of
  // the default of the scheme; call before the first restart().
  void use_table(std::string name) { table_ = std::move(name); }

  const std::string& last_error() const { return last_error_; }

 private:
  void create(double t, int n);
  long raw_steps();  // ARKODE's count since the last (Re)Init
  void destroy();
  static int rhs_callback(double t, N_Vector y, N_Vector ydot, void* self);
  static int root_callback(double t, N_Vector y, double* g, void* self);
  static int weight_callback(N_Vector y, N_Vector ewt, void* self);
  static void error_handler(int code, const char* module, const char* function, char* msg,
                            void* self);

  Scheme scheme_;
  double rtol_;
  RhsFn rhs_;
  RootFn roots_;
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  SUNMatrix jac_ = nullptr;
  SUNLinearSolver ls_ = nullptr;
  void* mem_ = nullptr;
  std::vector<double> atol_;
  std::vector<char> relative_;
  int n_ = 0;
  int nroots_ = 0;
  long steps_done_ = 0;        // steps before the last restart
  long steps_at_restart_ = 0;  // ARKODE's count right after it
  std::string last_error_;
  std::string table_;          // empty: the scheme's default table
  long rhs_evals_ = 0;
};

}  // namespace impactdem::arkode
