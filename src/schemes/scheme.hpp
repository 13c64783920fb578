#pragma once
// A fixed-step time integration scheme for a SecondOrderSystem
// (docs/integrators.md). Each scheme is one unit (one .cpp) holding its
// coefficients, its nominal order, its force evaluations per step and the
// doubles it keeps per particle; the registry (registry.cpp) makes one by
// its IntegratorMethod.
#include <memory>
#include <optional>
#include <string_view>

#include "schemes/integrator_method.hpp"
#include "schemes/second_order_system.hpp"

namespace impactdem::schemes {

struct SchemeInfo {
  IntegratorMethod method;
  std::string_view name;
  int order_nominal;               // global order on a smooth problem
  int force_evals_per_step;        // evaluate() calls per step (after start)
  int doubles_per_particle;        // kept between steps per particle: x, v, ω and the history
  std::optional<double> k_theory;  // linear stability limit ωΔt on x'' = −ω²x, where known
  double k_runtime;                // the limit the run-time Δt check uses: k_theory where known,
                                   // else the measured K_crit of docs/integrators.md, rounded down
  bool exact_free_flight;          // exact (to rounding) under a constant force
  std::string_view reference;      // where the coefficients come from
};

class Scheme {
 public:
  virtual ~Scheme() = default;
  virtual const SchemeInfo& info() const = 0;
  // Before the first step at the initial phase (may evaluate the force and
  // set up the history); `p.s` may be projected.
  virtual void start(SecondOrderSystem& sys, Phase& p, double dt) = 0;
  // One step of size dt.
  virtual void step(SecondOrderSystem& sys, Phase& p, double dt) = 0;
  long force_evals() const { return evals_; }

 protected:
  void evaluate(SecondOrderSystem& sys, const Vector& q, const Vector& u, Vector& s, Vector& a, Vector& r) {
    ++evals_;
    sys.evaluate(q, u, s, a, r);
  }
  long evals_ = 0;
};

// Every fixed-step method except verlet's production path has one; verlet
// here is the same update (used on the model problems; few-body runs with
// method = "verlet" keep fewbody/verlet_integrator.cpp). Throws
// std::invalid_argument for arkode.
std::unique_ptr<Scheme> make_scheme(IntegratorMethod method);
const SchemeInfo& scheme_info(IntegratorMethod method);
// The fixed-step methods, in the order of the report.
const std::vector<IntegratorMethod>& fixed_step_methods();

// Study-only variant, not a method (docs/integrators.md §6): velocity Verlet
// whose spring moves with the start-of-step slip velocity,
// ξ_s(n+1) = ξ_s(n) + Δt v_s(t_n), an inconsistent time level (Xue et al. 2022).
std::unique_ptr<Scheme> make_velocity_verlet_lagged_spring();

}  // namespace impactdem::schemes
