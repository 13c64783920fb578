// integrate_fixed_step: any fixed-step scheme of src/schemes/ on an explicit
// few-particle scene (docs/integrators.md). The run loop is that of
// verlet_integrator.cpp — contact episodes from the sign of ξ_n after every
// step (fewbody/contact_tracker.hpp), samples at the output interval, and
// the same run guards (non-finite state, overlap past kMaxOverlapFraction,
// energy growth in a dissipative scene) — with the step delegated to the
// scheme through FewBodyDynamics.
#include <chrono>
#include <cmath>
#include <sstream>

#include "fewbody/contact_tracker.hpp"
#include "fewbody/few_body_dynamics.hpp"
#include "fewbody/integrate.hpp"
#include "physics/run_guards.hpp"
#include "physics/stability.hpp"
#include "schemes/integrator_names.hpp"
#include "schemes/scheme.hpp"

namespace impactdem {

void check_scheme_time_step(const FewBodySystem& sys, const IntegratorSettings& settings) {
  if (settings.method == IntegratorMethod::arkode || settings.allow_unstable_dt) return;
  if (settings.method == IntegratorMethod::verlet) return check_time_step(sys, settings);
  const schemes::SchemeInfo& info = schemes::scheme_info(settings.method);
  const StabilityLimit lim = stability_limit(sys.contact, sys.lightest_effective_mass(), info.k_runtime);
  if (settings.dt <= lim.dt_critical) return;
  std::ostringstream s;
  if (info.k_runtime <= 0.0) {
    s << "[integrator] method = \"" << info.name << "\" is unstable at every Δt on an undamped contact "
      << "(K_crit = 0, docs/integrators.md); set [integrator] allow_unstable_dt = true to run it anyway";
  } else {
    s << "[integrator] dt = " << settings.dt << " s is above the " << info.name << " stability limit "
      << "Δt_crit = K/ω_max = " << lim.dt_critical << " s (K = " << info.k_runtime << ", docs/integrators.md; "
      << "stiffest mode: " << lim.mode << ", ω_max = " << lim.omega_max << " 1/s); use dt ≤ " << lim.dt_safe
      << " s (Δt_crit/10), or set [integrator] allow_unstable_dt = true";
  }
  throw StabilityError(s.str());
}

namespace {

bool finite_phase(const schemes::Phase& p) {
  for (const auto* v : {&p.q, &p.u, &p.s})
    for (double x : *v)
      if (!std::isfinite(x)) return false;
  return true;
}

// The energy guard of verlet_integrator.cpp: between contacts E may not rise
// above its last contact-free value by more than 1e-9 of the energy scale
// (free flight is exact for every scheme with exact_free_flight; the Euler
// schemes are not and skip this part), inside contacts not by more than 10%.
struct EnergyGuard {
  bool exact_free_flight;
  double e_free = 0.0, e_scale = 0.0;
  std::string check(double e, double kinetic_max, bool any_contact, double dt) {
    e_scale = std::max(e_scale, kinetic_max);
    std::string failure;
    const double tol = (any_contact ? 0.1 : 1e-9) * e_scale;
    if ((any_contact || exact_free_flight) && e > e_free + tol) {
      std::ostringstream m;
      m << "energy grew in a dissipative scene: E = " << e << " J > " << e_free << " J (+" << tol
        << " J tolerance) " << (any_contact ? "during a contact" : "between contacts") << "; Δt = " << dt
        << " s is too large for this scene";
      failure = m.str();
    }
    if (!any_contact) e_free = e;
    return failure;
  }
};

}  // namespace

FewBodyResult integrate_fixed_step(const FewBodySystem& sys, const FewBodyState& initial,
                                   const IntegratorSettings& settings, const IntegrateOptions& options) {
  check_scheme_time_step(sys, settings);
  return integrate_with_scheme(sys, initial, schemes::make_scheme(settings.method), settings, options);
}

// One function for the run loop, as integrate_verlet: guards and sampling
// read the same locals.
FewBodyResult integrate_with_scheme(const FewBodySystem& sys, const FewBodyState& initial,
                                    std::unique_ptr<schemes::Scheme> scheme, const IntegratorSettings& settings,
                                    const IntegrateOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  const double dt = settings.dt;
  FewBodyDynamics dyn(sys);
  const bool dissipative = sys.contact.gamma_n > 0.0 || sys.contact.mu > 0.0;
  double min_radius = sys.radius.empty() ? 0.0 : sys.radius[0];
  for (double r : sys.radius) min_radius = std::min(min_radius, r);

  FewBodyResult result;
  schemes::Phase p = dyn.to_phase(initial);
  ContactTracker tracker;
  auto observe = [&](double t, bool& any_contact, double& deepest) {
    any_contact = false;
    deepest = 0.0;
    for (std::size_t c = 0; c < dyn.candidates().size(); ++c) {
      const ContactKinematics k = dyn.kinematics(p.q, p.u, c);
      tracker.observe(c, dyn.candidates()[c], t, k.overlap, k.overlap_rate);
      any_contact = any_contact || k.overlap > 0.0;
      deepest = std::max(deepest, k.overlap);
    }
  };
  auto kinetic_max = [&](const FewBodyState& st) {
    double k = 0.0;
    for (std::size_t i = 0; i < sys.size(); ++i)
      k = std::max(k, 0.5 * sys.mass[i] * st.v[i].squaredNorm() + 0.5 * sys.inertia[i] * st.w[i].squaredNorm());
    return k;
  };

  bool any_contact = false;
  double deepest = 0.0;
  observe(0.0, any_contact, deepest);
  scheme->start(dyn, p, dt);
  result.energy_initial = mechanical_energy(sys, initial, dyn.springs(p));
  EnergyGuard guard{scheme->info().exact_free_flight, result.energy_initial,
                    std::max(std::abs(result.energy_initial), kinetic_max(initial))};
  result.samples.push_back({0.0, initial});
  double next_output = options.output_interval;

  const std::int64_t steps = static_cast<std::int64_t>(std::ceil(options.duration / dt - 1e-9));
  schemes::Phase last_good = p;
  double t = 0.0;
  std::int64_t step = 0;
  for (step = 1; step <= steps; ++step) {
    scheme->step(dyn, p, dt);
    t = static_cast<double>(step) * dt;
    observe(t, any_contact, deepest);
    std::string failure;
    if (!finite_phase(p)) {
      failure = "state became NaN/Inf";
    } else if (deepest > kMaxOverlapFraction * min_radius) {
      std::ostringstream m;
      m << "overlap " << deepest << " m exceeds " << kMaxOverlapFraction << " of the smallest radius ("
        << min_radius << " m)";
      failure = m.str();
    } else if (dissipative && options.energy_guard) {
      const FewBodyState st = dyn.to_state(p);
      failure = guard.check(mechanical_energy(sys, st, dyn.springs(p)), kinetic_max(st), any_contact, dt);
    }
    if (!failure.empty()) {
      std::ostringstream m;
      m << scheme->info().name << " stopped at t = " << t << " s (step " << step << "): " << failure;
      result.failure = RunFailure{m.str(), t};
      p = last_good;
      t -= dt;
      --step;
      break;
    }
    last_good = p;
    if (options.record_samples && t >= next_output - 1e-9 * dt) {
      result.samples.push_back({t, dyn.to_state(p)});
      next_output = options.output_interval > 0.0
                        ? options.output_interval * std::floor(t / options.output_interval + 1.0 + 1e-9)
                        : 0.0;
    }
  }
  if (step > steps) step = steps;
  result.final_state = dyn.to_state(p);
  if (result.samples.back().t != t) result.samples.push_back({t, result.final_state});
  result.steps = step;
  result.force_evals = scheme->force_evals();
  result.contacts = tracker.episodes();
  result.energy_final = mechanical_energy(sys, result.final_state, dyn.springs(p));
  result.final_time = t;
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace impactdem
