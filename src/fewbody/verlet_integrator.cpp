// Fixed-step velocity Verlet for explicit few-particle scenes.
//
//   v(t+Δt/2) = v(t) + Δt/2 · F(t)/m          ω(t+Δt/2) = ω(t) + Δt/2 · τ(t)/I
//   x(t+Δt)   = x(t) + Δt · v(t+Δt/2)
//   F(t+Δt), τ(t+Δt) from x(t+Δt) and the half-step v, ω (the damping sign
//             and the slip v_s use v(t+Δt/2); ξ_s += v_s Δt is then the
//             midpoint rule for ∫ v_s dt)
//   v(t+Δt)   = v(t+Δt/2) + Δt/2 · F(t+Δt)/m  ω likewise
//
// Velocity-dependent forces from the half step are what LAMMPS and most DEM
// codes do; docs/verlet.md derives what it costs the restitution.
// All particle pairs and particle–wall pairs are candidates (brute force): a
// few-particle scene needs no neighbour grid.
#include <chrono>
#include <cmath>
#include <optional>
#include <sstream>

#include "fewbody/contact_tracker.hpp"
#include "fewbody/integrate.hpp"
#include "physics/contact_force.hpp"
#include "physics/stability.hpp"

namespace impactdem {

void check_time_step(const FewBodySystem& sys, const IntegratorSettings& settings) {
  const StabilityLimit lim = stability_limit(sys.contact, sys.lightest_effective_mass());
  if (settings.dt <= lim.dt_critical || settings.allow_unstable_dt) return;
  std::ostringstream s;
  s << "[integrator] dt = " << settings.dt << " s is above the velocity-Verlet stability limit "
    << "Δt_crit = 2/ω_max = " << lim.dt_critical << " s (stiffest mode: " << lim.mode
    << ", ω_max = " << lim.omega_max << " 1/s, lightest effective mass " << sys.lightest_effective_mass()
    << " kg); use dt ≤ " << lim.dt_safe << " s (Δt_crit/10), or set [integrator] allow_unstable_dt = true";
  throw StabilityError(s.str());
}

namespace {

// One candidate contact: particle pair (i, j) or particle i against wall w.
struct Candidate {
  ContactId id;
  Vec3 spring = Vec3::Zero();  // Cundall–Strack history ξ_s, zero when apart
};

std::vector<Candidate> enumerate_candidates(const FewBodySystem& sys) {
  std::vector<Candidate> c;
  const int n = static_cast<int>(sys.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) c.push_back({{i, j, -1}});
  for (int i = 0; i < n; ++i)
    for (int w = 0; w < static_cast<int>(sys.walls.size()); ++w) c.push_back({{i, -1, w}});
  return c;
}

ContactKinematics kinematics(const FewBodySystem& sys, const FewBodyState& s, const ContactId& id) {
  const int i = id.i;
  if (id.wall >= 0) {
    const WallSpec& w = sys.walls[id.wall];
    return sphere_wall_kinematics(s.x[i], sys.radius[i], s.v[i], s.w[i], w.point, w.normal);
  }
  const int j = id.j;
  return sphere_sphere_kinematics(s.x[i] - s.x[j], sys.radius[i], sys.radius[j], s.v[i], s.v[j],
                                  s.w[i], s.w[j]);
}

struct Forces {
  std::vector<Vec3> f, t;
};

// F_i = m_i g + Σ contact forces; τ_i = Σ r_c × F_s. Springs advance by v_s·dt
// (dt = 0 for the initial evaluation: no motion has happened yet).
void compute_forces(const FewBodySystem& sys, const FewBodyState& s, std::vector<Candidate>& cand,
                    double dt, Forces& out) {
  const std::size_t n = sys.size();
  out.f.assign(n, Vec3::Zero());
  out.t.assign(n, Vec3::Zero());
  for (std::size_t i = 0; i < n; ++i) out.f[i] = sys.mass[i] * sys.gravity;
  for (Candidate& c : cand) {
    const ContactKinematics k = kinematics(sys, s, c.id);
    if (k.overlap <= 0.0) {
      c.spring.setZero();  // the contact ended: its history is deleted
      continue;
    }
    const ContactForce cf = evaluate_contact(sys.contact, k, c.spring, dt);
    out.f[c.id.i] += cf.force_i;
    out.t[c.id.i] += cf.torque_i;
    if (c.id.j >= 0) {
      out.f[c.id.j] -= cf.force_i;
      out.t[c.id.j] += cf.torque_j;
    }
  }
}

std::vector<std::pair<ContactId, Vec3>> springs_of(const std::vector<Candidate>& cand) {
  std::vector<std::pair<ContactId, Vec3>> s;
  for (const auto& c : cand)
    if (c.spring.squaredNorm() > 0.0) s.emplace_back(c.id, c.spring);
  return s;
}

bool finite_state(const FewBodyState& s) {
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (!s.x[i].allFinite() || !s.v[i].allFinite() || !s.w[i].allFinite()) return false;
  return true;
}

// One velocity-Verlet step (the file comment's scheme); F holds F(t) on
// entry and F(t+Δt) on return.
void verlet_step(const FewBodySystem& sys, FewBodyState& s, std::vector<Candidate>& cand, Forces& F, double dt) {
  const std::size_t n = sys.size();
  for (std::size_t i = 0; i < n; ++i) {
    // v(t+Δt/2) = v(t) + Δt/2 F/m;  ω(t+Δt/2) = ω(t) + Δt/2 τ/I;  x += Δt v(t+Δt/2)
    s.v[i] += (0.5 * dt / sys.mass[i]) * F.f[i];
    s.w[i] += (0.5 * dt / sys.inertia[i]) * F.t[i];
    s.x[i] += dt * s.v[i];
  }
  compute_forces(sys, s, cand, dt, F);
  for (std::size_t i = 0; i < n; ++i) {
    s.v[i] += (0.5 * dt / sys.mass[i]) * F.f[i];
    s.w[i] += (0.5 * dt / sys.inertia[i]) * F.t[i];
  }
}

// Energy guard (dissipative scenes). Between contacts the energy may not
// rise above its value at the previous contact-free step by more than
// rounding (1e-9 of the energy scale: free flight under constant gravity
// is exact in Verlet); inside contacts it may not rise above the energy
// the contacts started with by more than 10% of the scale (Verlet's
// bounded O((ωΔt)²) oscillation of the discrete energy; an instability
// grows past that within a few steps). Scale: the largest kinetic energy
// seen and |E| itself.
class EnergyGuard {
 public:
  EnergyGuard(const FewBodySystem& sys, const FewBodyState& s, double e_initial)
      : e_free_(e_initial), e_scale_(std::abs(e_initial)) {
    for (std::size_t i = 0; i < sys.size(); ++i)
      e_scale_ = std::max(e_scale_, 0.5 * sys.mass[i] * s.v[i].squaredNorm() +
                                        0.5 * sys.inertia[i] * s.w[i].squaredNorm());
  }
  // The failure, if E = `e` (after a step) broke the guard.
  std::optional<std::string> check(const FewBodySystem& sys, const FewBodyState& s, double e, bool any_contact,
                                   double dt) {
    for (std::size_t i = 0; i < sys.size(); ++i) e_scale_ = std::max(e_scale_, 0.5 * sys.mass[i] * s.v[i].squaredNorm());
    const double tol = (any_contact ? 0.1 : 1e-9) * e_scale_;
    std::optional<std::string> failure;
    if (e > e_free_ + tol) {
      std::ostringstream m;
      m << "energy grew in a dissipative scene: E = " << e << " J > " << e_free_ << " J (+" << tol << " J tolerance) "
        << (any_contact ? "during a contact" : "between contacts") << "; Δt = " << dt
        << " s is too large for this scene";
      failure = m.str();
    }
    if (!any_contact) e_free_ = e;
    return failure;
  }

 private:
  double e_free_, e_scale_;
};

}  // namespace

// ~85 lines: one loop of step, observe, guards (finite, overlap, energy) and
// sample, kept together because a failed guard rolls the state, time and
// step count back to the last good step in one place.
FewBodyResult integrate_verlet(const FewBodySystem& sys, const FewBodyState& initial,
                               const IntegratorSettings& settings, const IntegrateOptions& options) {
  check_time_step(sys, settings);
  const auto wall_start = std::chrono::steady_clock::now();
  const double dt = settings.dt;
  const bool dissipative = sys.contact.gamma_n > 0.0 || sys.contact.mu > 0.0;
  double min_radius = sys.radius.empty() ? 0.0 : sys.radius[0];
  for (double r : sys.radius) min_radius = std::min(min_radius, r);

  FewBodyResult result;
  FewBodyState s = initial;
  std::vector<Candidate> cand = enumerate_candidates(sys);
  ContactTracker tracker;
  Forces F;
  compute_forces(sys, s, cand, 0.0, F);

  const std::int64_t steps = static_cast<std::int64_t>(std::ceil(options.duration / dt - 1e-9));
  double next_output = 0.0;

  auto observe = [&](double t, bool& any_contact, double& deepest) {
    any_contact = false;
    deepest = 0.0;
    for (std::size_t c = 0; c < cand.size(); ++c) {
      const ContactKinematics k = kinematics(sys, s, cand[c].id);
      tracker.observe(c, cand[c].id, t, k.overlap, k.overlap_rate);
      if (k.overlap > 0.0) any_contact = true;
      deepest = std::max(deepest, k.overlap);
    }
  };
  auto sample = [&](double t) { result.samples.push_back({t, s}); };

  bool any_contact = false;
  double deepest = 0.0;
  observe(0.0, any_contact, deepest);
  result.energy_initial = mechanical_energy(sys, s, springs_of(cand));
  EnergyGuard energy_guard(sys, s, result.energy_initial);
  sample(0.0);
  next_output = options.output_interval;

  FewBodyState last_good = s;
  double t = 0.0;
  std::int64_t step = 0;
  for (step = 1; step <= steps; ++step) {
    verlet_step(sys, s, cand, F, dt);
    t = static_cast<double>(step) * dt;
    observe(t, any_contact, deepest);

    // Run guards: stop with a message and keep the last good state.
    std::optional<std::string> failure;
    if (!finite_state(s)) {
      failure = "state became NaN/Inf";
    } else if (deepest > kMaxOverlapFraction * min_radius) {
      std::ostringstream m;
      m << "overlap " << deepest << " m exceeds " << kMaxOverlapFraction
        << " of the smallest radius (" << min_radius << " m): the contact is too soft for this "
        << "impact (raise kn or lower the speed)";
      failure = m.str();
    } else if (dissipative && options.energy_guard) {
      failure = energy_guard.check(sys, s, mechanical_energy(sys, s, springs_of(cand)), any_contact, dt);
    }
    if (failure) {
      std::ostringstream m;
      m << "Verlet stopped at t = " << t << " s (step " << step << "): " << *failure;
      result.failure = RunFailure{m.str(), t};
      s = last_good;
      t -= dt;
      --step;
      break;
    }
    last_good = s;
    if (options.record_samples && t >= next_output - 1e-9 * dt) {
      sample(t);
      next_output = options.output_interval > 0.0
                        ? options.output_interval * std::floor(t / options.output_interval + 1.0 + 1e-9)
                        : 0.0;
    }
  }
  if (step > steps) step = steps;
  if (result.samples.back().t != t) sample(t);
  result.steps = step;
  result.force_evals = step + 1;  // one per step and the initial one
  result.contacts = tracker.episodes();
  result.energy_final = mechanical_energy(sys, s, springs_of(cand));
  result.final_state = s;
  result.final_time = t;
  result.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return result;
}

}  // namespace impactdem
