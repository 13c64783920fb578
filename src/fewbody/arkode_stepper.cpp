#include "fewbody/arkode_stepper.hpp"

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>

#include "fewbody/sundials_check.hpp"

namespace impactdem::arkode {
namespace {

// ARKODE's default of 500 internal steps per output is hit quickly at tight
// tolerances (docs/arkode.md "3. Schemes"); this bound only stops a runaway.
constexpr long max_steps_per_output = 5'000'000;

}  // namespace

Stepper::Stepper(Scheme scheme, double rtol, RhsFn rhs, RootFn roots)
    : scheme_(scheme), rtol_(rtol), rhs_(std::move(rhs)), roots_(std::move(roots)) {
  sundials_check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
}

Stepper::~Stepper() {
  // A destructor must not throw: a failing free is reported by the check
  // and then dropped (the run's results are already out).
  try {
    destroy();
    if (ctx_ != nullptr) sundials_check(SUNContext_Free(&ctx_), "SUNContext_Free");
  } catch (const SundialsError&) {
  }
}

void Stepper::destroy() {
  if (mem_ != nullptr) {
    if (scheme_ == Scheme::explicit_rk) ERKStepFree(&mem_);
    else ARKStepFree(&mem_);
  }
  if (ls_ != nullptr) {
    SUNLinearSolver ls = ls_;
    ls_ = nullptr;
    sundials_check(SUNLinSolFree(ls), "SUNLinSolFree");
  }
  if (jac_ != nullptr) SUNMatDestroy(jac_);
  if (y_ != nullptr) N_VDestroy(y_);
  mem_ = nullptr;
  ls_ = nullptr;
  jac_ = nullptr;
  y_ = nullptr;
  n_ = 0;
}

void Stepper::create(double t, int n) {
  n_ = n;
  // y_ already holds the initial state (restart copied it)
  if (scheme_ == Scheme::explicit_rk) {
    mem_ = sundials_check_ptr(ERKStepCreate(rhs_callback, t, y_, ctx_), "ERKStepCreate");
    // Dormand–Prince 5(4): on the binary contacts of
    // tests/validation_arkode.cpp, a global error of about rtol with the
    // fewest RHS evaluations of ARKODE 6.4's tables that stay accurate in
    // gross sliding and on the spinning pair, where the slip direction is
    // stiff (the comparison: docs/arkode.md, "3. Schemes"). Its degree-4
    // Hermite dense output (ARKODE caps the degree at q−1) locates the
    // events.
    if (table_.empty())
      sundials_check(ERKStepSetTableNum(mem_, ARKODE_DORMAND_PRINCE_7_4_5), "ERKStepSetTableNum");
    else
      sundials_check(ERKStepSetTableName(mem_, table_.c_str()), "ERKStepSetTableName");
    sundials_check(ERKStepSetUserData(mem_, this), "ERKStepSetUserData");
    sundials_check(ERKStepSetErrHandlerFn(mem_, error_handler, this), "ERKStepSetErrHandlerFn");
    sundials_check(ERKStepSetMaxNumSteps(mem_, max_steps_per_output), "ERKStepSetMaxNumSteps");
  } else {
    // fully implicit: fe = NULL, fi = f
    mem_ = sundials_check_ptr(ARKStepCreate(nullptr, rhs_callback, t, y_, ctx_), "ARKStepCreate");
    // order 5: ARK548L2SA_DIRK_8_4_5 (L-stable, stiffly accurate)
    // Pin the table (not just the order): ARK5(4)8L[2]SA, the DIRK half of ARK548L2SA.
    if (table_.empty())
      sundials_check(ARKStepSetTableNum(mem_, ARKODE_ARK548L2SA_DIRK_8_4_5, ARKODE_ERK_NONE), "ARKStepSetTableNum");
    else
      sundials_check(ARKStepSetTableName(mem_, table_.c_str(), "ARKODE_ERK_NONE"), "ARKStepSetTableName");
    jac_ = sundials_check_ptr(SUNDenseMatrix(n, n, ctx_), "SUNDenseMatrix");
    ls_ = sundials_check_ptr(SUNLinSol_Dense(y_, jac_, ctx_), "SUNLinSol_Dense");
    // no Jacobian function: ARKODE's difference-quotient dense Jacobian
    sundials_check(ARKStepSetLinearSolver(mem_, ls_, jac_), "ARKStepSetLinearSolver");
    sundials_check(ARKStepSetUserData(mem_, this), "ARKStepSetUserData");
    sundials_check(ARKStepSetErrHandlerFn(mem_, error_handler, this), "ARKStepSetErrHandlerFn");
    sundials_check(ARKStepSetMaxNumSteps(mem_, max_steps_per_output), "ARKStepSetMaxNumSteps");
    // A Newton matrix I − γhJ rebuilt every step and a tight Newton test
    // (0.01 of the error test instead of ARKODE's 0.1): with the defaults
    // (matrix kept up to 20 steps), a sliding-free wall impact with μ > 0
    // converged to a state 4e-5 off at rtol 1e-10 (1e-8 with these). The
    // systems are tiny (9 per particle + 3 per spring), so this is cheap.
    sundials_check(ARKStepSetLSetupFrequency(mem_, 1), "ARKStepSetLSetupFrequency");
    sundials_check(ARKStepSetNonlinConvCoef(mem_, 0.01), "ARKStepSetNonlinConvCoef");
  }
}

void Stepper::restart(double t, const std::vector<double>& y, const std::vector<double>& atol,
                      const std::vector<char>& relative, const std::vector<int>& root_directions,
                      double t_stop, double h_max) {
  const int n = static_cast<int>(y.size());
  steps_done_ = steps();
  const bool explicit_rk = scheme_ == Scheme::explicit_rk;
  if (mem_ == nullptr || n != n_) {
    destroy();
    y_ = sundials_check_ptr(N_VNew_Serial(n, ctx_), "N_VNew_Serial");
    std::copy(y.begin(), y.end(), N_VGetArrayPointer(y_));
    create(t, n);
  } else {
    std::copy(y.begin(), y.end(), N_VGetArrayPointer(y_));
    if (explicit_rk) sundials_check(ERKStepReInit(mem_, rhs_callback, t, y_), "ERKStepReInit");
    else sundials_check(ARKStepReInit(mem_, nullptr, rhs_callback, t, y_), "ARKStepReInit");
  }
  steps_at_restart_ = raw_steps();  // 0 after (Re)Init; kept in case a version does not reset it
  atol_ = atol;
  relative_ = relative;
  nroots_ = static_cast<int>(root_directions.size());
  std::vector<int> dirs = root_directions;
  if (explicit_rk) {
    sundials_check(ERKStepWFtolerances(mem_, weight_callback), "ERKStepWFtolerances");
    sundials_check(ERKStepRootInit(mem_, nroots_, root_callback), "ERKStepRootInit");
    if (nroots_ > 0) {
      sundials_check(ERKStepSetRootDirection(mem_, dirs.data()), "ERKStepSetRootDirection");
      sundials_check(ERKStepSetNoInactiveRootWarn(mem_), "ERKStepSetNoInactiveRootWarn");
    }
    sundials_check(ERKStepSetStopTime(mem_, t_stop), "ERKStepSetStopTime");
  } else {
    sundials_check(ARKStepWFtolerances(mem_, weight_callback), "ARKStepWFtolerances");
    sundials_check(ARKStepRootInit(mem_, nroots_, root_callback), "ARKStepRootInit");
    if (nroots_ > 0) {
      sundials_check(ARKStepSetRootDirection(mem_, dirs.data()), "ARKStepSetRootDirection");
      sundials_check(ARKStepSetNoInactiveRootWarn(mem_), "ARKStepSetNoInactiveRootWarn");
    }
    sundials_check(ARKStepSetStopTime(mem_, t_stop), "ARKStepSetStopTime");
  }
  set_max_step(h_max);
}

void Stepper::set_max_step(double h_max) {
  if (scheme_ == Scheme::explicit_rk)
    sundials_check(ERKStepSetMaxStep(mem_, h_max), "ERKStepSetMaxStep");
  else
    sundials_check(ARKStepSetMaxStep(mem_, h_max), "ARKStepSetMaxStep");
}

int Stepper::evolve(double tout, bool one_step, std::vector<double>& y, double& t_ret) {
  last_error_.clear();
  const int task = one_step ? ARK_ONE_STEP : ARK_NORMAL;
  int flag;
  if (scheme_ == Scheme::explicit_rk) {
    flag = ERKStepEvolve(mem_, tout, y_, &t_ret, task);
    sundials_check(flag, "ERKStepEvolve", last_error_);
  } else {
    flag = ARKStepEvolve(mem_, tout, y_, &t_ret, task);
    sundials_check(flag, "ARKStepEvolve", last_error_);
  }
  const double* p = N_VGetArrayPointer(y_);
  y.assign(p, p + n_);
  return flag;
}

std::vector<int> Stepper::roots_found() {
  std::vector<int> found(nroots_, 0);
  if (nroots_ == 0) return found;
  if (scheme_ == Scheme::explicit_rk)
    sundials_check(ERKStepGetRootInfo(mem_, found.data()), "ERKStepGetRootInfo");
  else
    sundials_check(ARKStepGetRootInfo(mem_, found.data()), "ARKStepGetRootInfo");
  return found;
}

long Stepper::raw_steps() {
  long nst = 0;
  if (mem_ == nullptr) return nst;
  if (scheme_ == Scheme::explicit_rk)
    sundials_check(ERKStepGetNumSteps(mem_, &nst), "ERKStepGetNumSteps");
  else
    sundials_check(ARKStepGetNumSteps(mem_, &nst), "ARKStepGetNumSteps");
  return nst;
}

long Stepper::steps() {
  if (mem_ == nullptr) return steps_done_;
  return steps_done_ + raw_steps() - steps_at_restart_;
}

int Stepper::rhs_callback(double t, N_Vector y, N_Vector ydot, void* self) {
  auto* s = static_cast<Stepper*>(self);
  ++s->rhs_evals_;
  try {
    if (s->rhs_(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot))) return 0;
    s->last_error_ = "the right-hand side is not finite at t = " + std::to_string(t);
  } catch (const std::exception& ex) {
    s->last_error_ = ex.what();
  }
  return -1;  // unrecoverable
}

int Stepper::root_callback(double t, N_Vector y, double* g, void* self) {
  auto* s = static_cast<Stepper*>(self);
  try {
    s->roots_(t, N_VGetArrayPointer(y), g);
    return 0;
  } catch (const std::exception& ex) {
    s->last_error_ = ex.what();
  }
  return -1;
}

int Stepper::weight_callback(N_Vector y, N_Vector ewt, void* self) {
  const auto* s = static_cast<const Stepper*>(self);
  const double* yy = N_VGetArrayPointer(y);
  double* w = N_VGetArrayPointer(ewt);
  constexpr double floor = 16.0 * std::numeric_limits<double>::epsilon();
  for (int i = 0; i < s->n_; ++i) {
    // w_i = 1/(rtol|y_i| + atol_i), or 1/(atol_i + 16ε|y_i|) for absolute-only components
    const double scale = s->relative_[i] ? s->rtol_ * std::abs(yy[i]) + s->atol_[i]
                                         : s->atol_[i] + floor * std::abs(yy[i]);
    if (!(scale > 0.0)) return -1;
    w[i] = 1.0 / scale;
  }
  return 0;
}

void Stepper::error_handler(int code, const char* module, const char* function, char* msg,
                            void* self) {
  if (code >= 0) return;  // warnings (ARK_WARNING) are not failures
  auto* s = static_cast<Stepper*>(self);
  const std::string text = std::string(module) + "::" + function + ": " + msg;
  s->last_error_ = s->last_error_.empty() ? text : s->last_error_ + "; " + text;
}

}  // namespace impactdem::arkode
