#include "fewbody/arkode_events.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "physics/contact_laws.hpp"
#include "physics/tangential_law.hpp"

namespace impactdem {

const char* to_string(ArkodeEventKind kind) {
  switch (kind) {
    case ArkodeEventKind::touch: return "touch";
    case ArkodeEventKind::separation: return "separation";
    case ArkodeEventKind::loading_to_unloading: return "loading_to_unloading";
    case ArkodeEventKind::unloading_to_loading: return "unloading_to_loading";
    case ArkodeEventKind::enter_stuck: return "enter_stuck";
    case ArkodeEventKind::stuck_to_loading: return "stuck_to_loading";
    case ArkodeEventKind::stuck_to_unloading: return "stuck_to_unloading";
    case ArkodeEventKind::stick_to_slip: return "stick_to_slip";
    case ArkodeEventKind::slip_to_stick: return "slip_to_stick";
    case ArkodeEventKind::spring_cut: return "spring_cut";
    case ArkodeEventKind::overlap_guard: return "overlap_guard";
    case ArkodeEventKind::force_separation: return "force_separation";
    case ArkodeEventKind::force_touch: return "force_touch";
  }
  return "unknown";
}

}  // namespace impactdem

namespace impactdem::arkode {
namespace {

void log_event(EventSink sink, double t, const Contact& c, const ContactEval& ce,
               ArkodeEventKind kind) {
  sink.log->push_back(ArkodeEvent{t, c.id, kind, ce.kin.overlap, ce.kin.overlap_rate});
}

RunFailure guard_failure(const Contact& c, const ContactEval& ce, double t) {
  std::ostringstream msg;
  msg << "overlap guard: contact (i=" << c.id.i << ", "
      << (c.id.j >= 0 ? "j=" + std::to_string(c.id.j) : "wall=" + std::to_string(c.id.wall))
      << ") reached xi_n = " << ce.kin.overlap << " m, the limit " << kMaxOverlapFraction
      << " x smaller radius = " << c.guard_overlap << " m, at t = " << t
      << " s; the linear law is meaningless that deep (lower the impact speed or raise k_n)";
  return RunFailure{msg.str(), t};
}

void open_episode(EventSink sink, double t, Contact& c, const ContactEval& ce) {
  ContactEpisode ep;
  ep.id = c.id;
  ep.t_start = t;
  ep.approach_speed = ce.kin.overlap_rate;
  ep.max_overlap = std::max(0.0, ce.kin.overlap);
  c.episode = static_cast<int>(sink.episodes->size());
  sink.episodes->push_back(ep);
  log_event(sink, t, c, ce, ArkodeEventKind::touch);
}

// Releases stuck contacts whose solved s is outside [−1, 1] (the one with
// the largest violation first, then re-solves) until the stuck set is
// consistent. A released contact listed in `fallback` (the branch roots of
// this event) takes that mode; any other goes to loading if s > 1, to
// unloading if s < −1. Returns the released contacts in order.
std::vector<int> resolve_stuck(Model& model, Evaluation& e,
                               const std::vector<std::pair<int, NormalMode>>& fallback) {
  std::vector<int> released;
  auto& contacts = model.contacts();
  for (std::size_t iter = 0; iter <= contacts.size(); ++iter) {
    model.evaluate(e);
    int worst = -1;
    double violation = 0.0;
    for (std::size_t k = 0; k < contacts.size(); ++k) {
      if (contacts[k].normal != NormalMode::stuck) continue;
      // distance of s outside [−1, 1]; an unsolvable set releases everything in turn
      const double v = e.stuck_solved ? std::abs(e.c[k].s) - 1.0 : 1.0;
      if (v > violation) {
        violation = v;
        worst = static_cast<int>(k);
      }
    }
    if (worst < 0) break;
    NormalMode mode = e.c[worst].s > 0.0 ? NormalMode::loading : NormalMode::unloading;
    for (const auto& [k, m] : fallback)
      if (k == worst) mode = m;
    contacts[worst].normal = mode;
    released.push_back(worst);
  }
  model.evaluate(e);
  return released;
}

}  // namespace

std::vector<Root> build_roots(const Model& model) {
  std::vector<Root> roots;
  const auto& contacts = model.contacts();
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    const Contact& c = contacts[k];
    const int ki = static_cast<int>(k);
    if (!c.active()) {
      roots.push_back({ki, RootKind::touch, +1});
      continue;
    }
    roots.push_back({ki, RootKind::separation, -1});
    roots.push_back({ki, RootKind::overlap_guard, -1});
    const bool walton_braun = model.system().law.model == ContactModel::walton_braun;
    switch (c.normal) {
      case NormalMode::loading: roots.push_back({ki, walton_braun ? RootKind::turnaround : RootKind::branch, -1}); break;
      case NormalMode::unloading:
        if (walton_braun) {
          roots.push_back({ki, RootKind::force_separation, -1});
          roots.push_back({ki, RootKind::reload, +1});
        } else {
          roots.push_back({ki, RootKind::branch, +1});
        }
        break;
      case NormalMode::detached: roots.push_back({ki, RootKind::force_touch, +1}); break;
      case NormalMode::smooth: roots.push_back({ki, RootKind::peak, -1}); break;
      case NormalMode::stuck:
        roots.push_back({ki, RootKind::stuck_high, -1});
        roots.push_back({ki, RootKind::stuck_low, -1});
        break;
      case NormalMode::open: break;
    }
    if (c.tangential == TangentialMode::stick) roots.push_back({ki, RootKind::cap_reached, -1});
    if (c.tangential == TangentialMode::slip) roots.push_back({ki, RootKind::slip_ends, -1});
    // the laws whose damping can pull (F_n < 0 near the end of a contact):
    // their cap μ|F_n| has a kink at F_n = 0, which a step must not straddle
    if (c.tangential != TangentialMode::none && !model.paper() && !walton_braun)
      roots.push_back({ki, RootKind::force_zero, 0});
  }
  return roots;
}

void evaluate_roots(const Model& model, const std::vector<Root>& roots, const Evaluation& e,
                    double* g) {
  const ContactParams& p = model.system().contact;
  for (std::size_t r = 0; r < roots.size(); ++r) {
    const Contact& c = model.contacts()[roots[r].contact];
    const ContactEval& ce = e.c[roots[r].contact];
    switch (roots[r].kind) {
      case RootKind::touch:
      case RootKind::separation: g[r] = ce.kin.overlap; break;  // ξ_n
      case RootKind::overlap_guard: g[r] = c.guard_overlap - ce.kin.overlap; break;
      case RootKind::branch: g[r] = ce.kin.overlap_rate; break;  // ξ̇_n
      case RootKind::stuck_high: g[r] = 1.0 - ce.s; break;
      case RootKind::stuck_low: g[r] = 1.0 + ce.s; break;
      // μ F_n − k_s|ξ_s| (F_n signed, as in the slip force)
      case RootKind::cap_reached:
        g[r] = model.paper() ? coulomb_cap(p, ce.fn) - p.ks * ce.spring.norm()
                             : law_friction(p, model.system().law) * std::abs(ce.fn) - ce.kt * ce.spring.norm();
        break;
      case RootKind::slip_ends: g[r] = Model::slip_indicator(ce); break;  // λ
      case RootKind::force_zero: g[r] = ce.fn; break;                     // F_n
      case RootKind::turnaround:
      case RootKind::peak: g[r] = ce.kin.overlap_rate; break;  // ξ̇_n
      case RootKind::reload: g[r] = ce.kin.overlap - c.max_overlap; break;  // ξ_n − ξ_m
      case RootKind::force_separation:
      case RootKind::force_touch:  // ξ_n − ξ₀
        g[r] = ce.kin.overlap - WaltonBraunLaw::plastic_overlap(model.system().law.walton_braun, c.max_overlap);
        break;
    }
  }
}

void track_max_overlap(const Model& model, const Evaluation& e,
                       std::vector<ContactEpisode>& episodes) {
  const auto& contacts = model.contacts();
  for (std::size_t k = 0; k < contacts.size(); ++k)
    if (contacts[k].active() && contacts[k].episode >= 0) {
      double& m = episodes[contacts[k].episode].max_overlap;
      m = std::max(m, e.c[k].kin.overlap);
    }
}

namespace {

// The mode of a contact active at t = 0 (ξ_n > 0, no history): the paper
// law by the sign of ξ̇_n (stuck at 0, if the stuck solve allows it); the
// smooth laws' one mode; Walton–Braun on its virgin curve, loading while
// ξ̇_n > 0, else unloading from ξ_m = ξ_n.
NormalMode initial_normal_mode(const Model& model, double rate) {
  switch (model.system().law.model) {
    case ContactModel::spring_dashpot:
    case ContactModel::hertz_mindlin: return NormalMode::smooth;
    case ContactModel::walton_braun: return rate > 0.0 ? NormalMode::loading : NormalMode::unloading;
    case ContactModel::paper: break;
  }
  return rate > 0.0 ? NormalMode::loading : rate < 0.0 ? NormalMode::unloading : NormalMode::stuck;
}

}  // namespace

std::optional<RunFailure> initialise_modes(Model& model, double t, Evaluation& e, EventSink sink) {
  auto& contacts = model.contacts();
  model.evaluate(e);  // every contact open: kinematics only
  for (std::size_t k = 0; k < contacts.size(); ++k) {
    Contact& c = contacts[k];
    const ContactEval& ce = e.c[k];
    if (ce.kin.overlap <= 0.0) continue;
    if (ce.kin.overlap >= c.guard_overlap) return guard_failure(c, ce, t);
    const double rate = ce.kin.overlap_rate;
    c.normal = initial_normal_mode(model, rate);
    // Walton–Braun: no history, so the contact is on its virgin curve, ξ_m = ξ_n
    c.max_overlap = c.normal == NormalMode::unloading && !model.paper() ? ce.kin.overlap : 0.0;
    c.tangential = model.friction() ? TangentialMode::stick : TangentialMode::none;
    e.c[k].spring.setZero();
    open_episode(sink, t, c, ce);
  }
  resolve_stuck(model, e, {});
  for (std::size_t k = 0; k < contacts.size(); ++k)
    if (contacts[k].normal == NormalMode::stuck)
      log_event(sink, t, contacts[k], e.c[k], ArkodeEventKind::enter_stuck);
  model.assign_springs();
  model.evaluate(e);
  return std::nullopt;
}

namespace {

// What the roots at one time did to each contact (handle_events' bookkeeping).
struct FiredRoots {
  explicit FiredRoots(std::size_t nc)
      : touched(nc, 0), normal_changed(nc, 0), cap_root(nc, 0), slip_end_root(nc, 0), force_zero(nc, 0) {}
  std::vector<char> touched, normal_changed, cap_root, slip_end_root, force_zero;
  std::vector<std::pair<int, NormalMode>> branch;  // contact, mode if it cannot stick
};

// touch → loading; slipping from the start iff d(k_s|ξ_s|)/dt = k_s|v_s|
// exceeds d(μ F_n)/dt = μ k_n (1+γ_n) ξ̇_n at ξ_n = ξ_s = 0.
void apply_touch(const Model& model, EventSink sink, double t, Contact& c, ContactEval& ce) {
  const ContactModel law = model.system().law.model;
  c.normal = law == ContactModel::spring_dashpot || law == ContactModel::hertz_mindlin ? NormalMode::smooth
                                                                                        : NormalMode::loading;
  c.max_overlap = 0.0;
  ce.spring.setZero();
  open_episode(sink, t, c, ce);
  if (model.friction()) {
    const bool slip = model.slips_at_touch(c, ce);
    c.tangential = slip ? TangentialMode::slip : TangentialMode::stick;
    if (slip) log_event(sink, t, c, ce, ArkodeEventKind::stick_to_slip);
  }
}

// separation → open: the episode ends, the spring is deleted.
void apply_separation(EventSink sink, double t, Contact& c, ContactEval& ce) {
  ContactEpisode& ep = (*sink.episodes)[c.episode];
  ep.t_end = t;
  ep.separation_speed = ce.kin.overlap_rate;
  log_event(sink, t, c, ce, ArkodeEventKind::separation);
  c.normal = NormalMode::open;
  c.tangential = TangentialMode::none;
  c.episode = -1;
  c.max_overlap = 0.0;
  ce.spring.setZero();
}

// Walton–Braun: force separation at ξ₀ → detached (no force, no spring);
// force touch at ξ₀ → back on the unloading line with a new spring.
void apply_force_separation(EventSink sink, double t, Contact& c, ContactEval& ce) {
  log_event(sink, t, c, ce, ArkodeEventKind::force_separation);
  c.normal = NormalMode::detached;
  c.tangential = TangentialMode::none;
  ce.spring.setZero();
}
void apply_force_touch(const Model& model, EventSink sink, double t, Contact& c, ContactEval& ce) {
  log_event(sink, t, c, ce, ArkodeEventKind::force_touch);
  c.normal = NormalMode::unloading;
  ce.spring.setZero();
  if (model.friction()) {
    const bool slip = model.slips_at_touch(c, ce);
    c.tangential = slip ? TangentialMode::slip : TangentialMode::stick;
    if (slip) log_event(sink, t, c, ce, ArkodeEventKind::stick_to_slip);
  }
}

// One fired root's immediate mode change (the stuck solve and the
// tangential modes follow for all roots together).
void apply_root(const Model& model, EventSink sink, double t, const Root& root, Contact& c, ContactEval& ce,
                FiredRoots& f) {
  const int k = root.contact;
  switch (root.kind) {
    case RootKind::touch:
      apply_touch(model, sink, t, c, ce);
      f.touched[k] = 1;
      break;
    case RootKind::separation: apply_separation(sink, t, c, ce); break;
    case RootKind::overlap_guard: break;  // handled before any change
    case RootKind::branch:
      f.branch.emplace_back(k, c.normal == NormalMode::loading ? NormalMode::unloading : NormalMode::loading);
      c.normal = NormalMode::stuck;  // tentative: kept if the stuck solve allows it
      break;
    case RootKind::stuck_high:
      c.normal = NormalMode::loading;
      log_event(sink, t, c, ce, ArkodeEventKind::stuck_to_loading);
      f.normal_changed[k] = 1;
      break;
    case RootKind::stuck_low:
      c.normal = NormalMode::unloading;
      log_event(sink, t, c, ce, ArkodeEventKind::stuck_to_unloading);
      f.normal_changed[k] = 1;
      break;
    case RootKind::cap_reached: f.cap_root[k] = 1; break;
    case RootKind::slip_ends: f.slip_end_root[k] = 1; break;
    case RootKind::force_zero: f.force_zero[k] = 1; break;  // the cap is 0: see update_tangential_mode
    case RootKind::peak: break;  // handle_events has recorded the largest overlap
    case RootKind::turnaround:
      c.normal = NormalMode::unloading;
      c.max_overlap = ce.kin.overlap;  // ξ_m = ξ_n at ξ̇_n = 0
      log_event(sink, t, c, ce, ArkodeEventKind::loading_to_unloading);
      f.normal_changed[k] = 1;
      break;
    case RootKind::reload:
      c.normal = NormalMode::loading;
      log_event(sink, t, c, ce, ArkodeEventKind::unloading_to_loading);
      f.normal_changed[k] = 1;
      break;
    case RootKind::force_separation:
      apply_force_separation(sink, t, c, ce);
      f.touched[k] = 1;
      break;
    case RootKind::force_touch:
      apply_force_touch(model, sink, t, c, ce);
      f.touched[k] = 1;
      break;
  }
}

// The stuck set made consistent; logs where each branch root ended up and
// each stuck contact the solve released.
void settle_normal_modes(Model& model, EventSink sink, double t, Evaluation& e, FiredRoots& f) {
  auto& contacts = model.contacts();
  const std::vector<int> released = resolve_stuck(model, e, f.branch);
  for (const auto& [k, other] : f.branch) {
    const Contact& c = contacts[k];
    const ArkodeEventKind kind =
        c.normal == NormalMode::stuck ? ArkodeEventKind::enter_stuck
        : c.normal == NormalMode::unloading ? ArkodeEventKind::loading_to_unloading
                                            : ArkodeEventKind::unloading_to_loading;
    log_event(sink, t, c, e.c[k], kind);
    f.normal_changed[k] = 1;
  }
  for (const int k : released) {
    if (std::any_of(f.branch.begin(), f.branch.end(), [k](const auto& b) { return b.first == k; })) continue;
    log_event(sink, t, contacts[k], e.c[k],
              contacts[k].normal == NormalMode::loading ? ArkodeEventKind::stuck_to_loading
                                                        : ArkodeEventKind::stuck_to_unloading);
    f.normal_changed[k] = 1;
  }
}

// The tangential mode of one active contact after the events (μ > 0; see
// the header: cut to a dropped cap, stick inside a raised one, back on the
// cap while slipping). `cap_before`: the spring cap μ|F_n|/k_s before the events.
void update_tangential_mode(const Model& model, EventSink sink, double t, Contact& c, ContactEval& ce,
                            const FiredRoots& f, int k, double cap_before) {
  // cap on the spring length: c = μ|F_n|/k_s (with the new modes; the other laws μ|F_n|/k_t)
  const double cap = model.spring_cap(ce);
  const double len = ce.spring.norm();
  const double lambda = Model::slip_indicator(ce);
  const TangentialMode before = c.tangential;
  if (f.force_zero[k]) {
    // F_n = 0: the cap is 0, so is the spring; as at a touch, it slips iff
    // the trial spring grows faster than the cap, |v_s| > |ċ| = μ|Ḟ_n|/k_t
    ce.spring.setZero();
    c.tangential = ce.kin.v_slip.norm() > std::abs(ce.cap_rate) ? TangentialMode::slip
                                                                 : TangentialMode::stick;
  } else if (c.tangential == TangentialMode::stick) {
    if (f.cap_root[k] || len > cap) {
      // on the cap (its root fired) or past a cap that dropped: cut to
      // the cap; it slips while the trial spring would grow, λ > 0
      if (len > cap) {
        ce.spring *= cap / len;
        if (f.normal_changed[k]) log_event(sink, t, c, ce, ArkodeEventKind::spring_cut);
      }
      if (lambda > 0.0) c.tangential = TangentialMode::slip;
    }
  } else if (f.slip_end_root[k] || (f.normal_changed[k] && cap > cap_before)) {
    // λ reached 0, or the cap rose past the spring: stick
    c.tangential = TangentialMode::stick;
    if (f.slip_end_root[k] && len > 0.0) ce.spring *= cap / len;
  } else if (len > 0.0) {
    // still slipping: back on the (possibly dropped) cap
    if (f.normal_changed[k] && len > cap) log_event(sink, t, c, ce, ArkodeEventKind::spring_cut);
    ce.spring *= cap / len;
  }
  if (before != c.tangential)
    log_event(sink, t, c, ce,
              c.tangential == TangentialMode::slip ? ArkodeEventKind::stick_to_slip
                                                   : ArkodeEventKind::slip_to_stick);
  // keep ξ_s in the tangent plane (removes the integration drift)
  rotate_spring_into_plane(ce.spring, ce.kin.normal);
}

}  // namespace

std::optional<RunFailure> handle_events(Model& model, const std::vector<Root>& roots, const std::vector<int>& fired,
                                        double t, Evaluation& e, EventSink sink) {
  auto& contacts = model.contacts();
  const std::size_t nc = contacts.size();
  model.evaluate(e);
  track_max_overlap(model, e, *sink.episodes);
  // the guard first: the run stops in the state the roots found, modes untouched
  for (std::size_t r = 0; r < roots.size(); ++r)
    if (fired[r] != 0 && roots[r].kind == RootKind::overlap_guard) {
      const Contact& c = contacts[roots[r].contact];
      log_event(sink, t, c, e.c[roots[r].contact], ArkodeEventKind::overlap_guard);
      return guard_failure(c, e.c[roots[r].contact], t);
    }
  // caps before any change, to tell a dropped cap from a raised one
  std::vector<double> cap_before(nc, 0.0);
  for (std::size_t k = 0; k < nc; ++k) cap_before[k] = model.spring_cap(e.c[k]);

  FiredRoots f(nc);
  for (std::size_t r = 0; r < roots.size(); ++r)
    if (fired[r] != 0) apply_root(model, sink, t, roots[r], contacts[roots[r].contact], e.c[roots[r].contact], f);
  settle_normal_modes(model, sink, t, e, f);
  if (model.friction())
    for (std::size_t k = 0; k < nc; ++k)
      if (contacts[k].active() && !f.touched[k] && contacts[k].tangential != TangentialMode::none)
        update_tangential_mode(model, sink, t, contacts[k], e.c[k], f, static_cast<int>(k), cap_before[k]);
  model.assign_springs();
  model.evaluate(e);
  return std::nullopt;
}

}  // namespace impactdem::arkode
