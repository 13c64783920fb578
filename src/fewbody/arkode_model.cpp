#include "fewbody/arkode_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "guards/overlap_guard.hpp"
#include "physics/normal_law.hpp"
#include "physics/contact_laws.hpp"
#include "physics/stability.hpp"
#include "physics/tangential_law.hpp"

namespace impactdem::arkode {

Model::Model(const FewBodySystem& sys) : sys_(sys), friction_(law_friction(sys.contact, sys.law) > 0.0) {
  const int n = static_cast<int>(sys.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      if (!sys.acts({i, j, -1})) continue;
      Contact c;
      c.id = ContactId{i, j, -1};
      c.guard_overlap = overlap_limit(std::min(sys.radius[i], sys.radius[j]));
      c.scale = sys.pair_scale(c.id);
      contacts_.push_back(c);
    }
  for (int i = 0; i < n; ++i)
    for (int w = 0; w < static_cast<int>(sys.walls.size()); ++w) {
      if (!sys.acts({i, -1, w})) continue;
      Contact c;
      c.id = ContactId{i, -1, w};
      c.guard_overlap = overlap_limit(sys.radius[i]);
      c.scale = sys.pair_scale(c.id);
      contacts_.push_back(c);
    }
  // τ = 1/ω_max of the stiffest mode (normal loading or tangential spring).
  tau_ = 1.0 / law_stability_limit(sys.contact, sys.law, sys.stiffest_contact()).omega_max;
  assign_springs();
}

int Model::assign_springs() {
  int offset = 9 * static_cast<int>(sys_.size());
  for (auto& c : contacts_) {
    c.spring = -1;
    if (c.active() && friction_ && c.normal != NormalMode::detached) {
      c.spring = offset;
      offset += 3;
    }
  }
  size_ = offset;
  return size_;
}

void Model::decode(const double* y, Evaluation& e) const {
  const std::size_t n = sys_.size();
  e.x.resize(n);
  e.v.resize(n);
  e.w.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    const double* q = y + 9 * p;
    e.x[p] = Vec3(q[0], q[1], q[2]);
    e.v[p] = Vec3(q[3], q[4], q[5]);
    e.w[p] = Vec3(q[6], q[7], q[8]);
  }
  e.c.resize(contacts_.size());
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const int o = contacts_[k].spring;
    e.c[k].spring = o >= 0 ? Vec3(y[o], y[o + 1], y[o + 2]) : Vec3(Vec3::Zero());
  }
}

void Model::encode(const Evaluation& e, std::vector<double>& y) const {
  y.assign(size_, 0.0);
  for (std::size_t p = 0; p < sys_.size(); ++p) {
    double* q = y.data() + 9 * p;
    for (int d = 0; d < 3; ++d) {
      q[d] = e.x[p][d];
      q[3 + d] = e.v[p][d];
      q[6 + d] = e.w[p][d];
    }
  }
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const int o = contacts_[k].spring;
    if (o >= 0)
      for (int d = 0; d < 3; ++d) y[o + d] = e.c[k].spring[d];
  }
}

void Model::load(const FewBodyState& s, Evaluation& e) const {
  e.x = s.x;
  e.v = s.v;
  e.w = s.w;
  e.c.assign(contacts_.size(), ContactEval{});
}

FewBodyState Model::particles(const Evaluation& e) const { return FewBodyState{e.x, e.v, e.w}; }

// F_n of a law other than the paper's in the contact's mode (the file comment).
double Model::law_normal_force(const Contact& c, const ContactEval& ce) const {
  const LawSelection& law = sys_.law;
  const double xi = ce.kin.overlap, rate = ce.kin.overlap_rate;
  switch (law.model) {
    case ContactModel::spring_dashpot:
      return SpringDashpotLaw::normal_force(law.spring_dashpot, c.scale.m_eff, xi, rate);
    case ContactModel::hertz_mindlin: return HertzMindlinLaw::normal_force(law.hertz_mindlin, c.scale, xi, rate);
    case ContactModel::walton_braun: {
      const WaltonBraunParams& p = law.walton_braun;
      // loading k₁ξ; unloading k₂(ξ − ξ₀), continued linearly below ξ₀ (the force_separation root stops there)
      if (c.normal == NormalMode::loading) return p.k_load * xi;
      if (c.normal == NormalMode::unloading)
        return p.k_unload * (xi - WaltonBraunLaw::plastic_overlap(p, c.max_overlap));
      return 0.0;
    }
    case ContactModel::paper: break;
  }
  return 0.0;
}

double Model::law_tangential_stiffness(const Contact& c, const ContactEval& ce) const {
  switch (sys_.law.model) {
    case ContactModel::spring_dashpot: return sys_.law.spring_dashpot.kt;
    case ContactModel::hertz_mindlin:
      return HertzMindlinLaw::tangential_stiffness(sys_.law.hertz_mindlin, c.scale, ce.kin.overlap);
    case ContactModel::walton_braun: return sys_.law.walton_braun.kt;
    case ContactModel::paper: break;
  }
  return sys_.contact.ks;
}

// ċ = μ (d|F_n|/dt − |F_n| k̇_t/k_t)/k_t, d|F_n|/dt = sgn(F_n) dF_n/dt (needs ce.xi_ddot)
double Model::law_cap_rate(const Contact& c, const ContactEval& ce) const {
  const LawSelection& law = sys_.law;
  const double xi = ce.kin.overlap, rate = ce.kin.overlap_rate;
  double fn_rate = 0.0, kt_rate = 0.0, mu = 0.0;
  switch (law.model) {
    case ContactModel::spring_dashpot:
      fn_rate = SpringDashpotLaw::normal_force_rate(law.spring_dashpot, c.scale, xi, rate, ce.xi_ddot);
      mu = law.spring_dashpot.mu;
      break;
    case ContactModel::hertz_mindlin:
      fn_rate = HertzMindlinLaw::normal_force_rate(law.hertz_mindlin, c.scale, xi, rate, ce.xi_ddot);
      kt_rate = HertzMindlinLaw::tangential_stiffness_rate(law.hertz_mindlin, c.scale, xi, rate);
      mu = law.hertz_mindlin.mu;
      break;
    case ContactModel::walton_braun:
      // dF_n/dt = k₁ξ̇ (loading), k₂ξ̇ (unloading), 0 (detached)
      fn_rate = c.normal == NormalMode::loading     ? law.walton_braun.k_load * rate
                : c.normal == NormalMode::unloading ? law.walton_braun.k_unload * rate
                                                    : 0.0;
      mu = law.walton_braun.mu;
      break;
    case ContactModel::paper: break;
  }
  if (!(ce.kt > 0.0)) return 0.0;  // Hertz at ξ_n = 0: no spring yet
  const double abs_rate = ce.fn >= 0.0 ? fn_rate : -fn_rate;
  return mu * (abs_rate - std::abs(ce.fn) * kt_rate / ce.kt) / ce.kt;
}

double Model::spring_cap(const ContactEval& ce) const {
  if (paper()) return coulomb_cap(sys_.contact, std::max(ce.fn, 0.0)) / sys_.contact.ks;
  return ce.kt > 0.0 ? law_friction(sys_.contact, sys_.law) * std::abs(ce.fn) / ce.kt : 0.0;
}

bool Model::slips_at_touch(const Contact& c, const ContactEval& ce) const {
  const double vs = ce.kin.v_slip.norm(), rate = ce.kin.overlap_rate;
  const LawSelection& law = sys_.law;
  switch (law.model) {
    case ContactModel::spring_dashpot: return SpringDashpotLaw::slips_at_touch(law.spring_dashpot, vs, rate);
    case ContactModel::hertz_mindlin: return HertzMindlinLaw::slips_at_touch(law.hertz_mindlin, vs, rate);
    case ContactModel::walton_braun: {
      const WaltonBraunParams& p = law.walton_braun;
      return WaltonBraunLaw::slips_at_touch(p, c.normal == NormalMode::loading ? p.k_load : p.k_unload, vs, rate);
    }
    case ContactModel::paper: break;
  }
  const ContactParams& p = sys_.contact;
  return p.ks * vs > p.mu * p.kn * (1.0 + p.gamma_n) * rate;
}

Model::Wrench Model::wrench(const Contact& c, const ContactEval& ce, double s) const {
  const ContactParams& p = sys_.contact;
  Wrench w;
  if (!paper()) {
    w.fn = law_normal_force(c, ce);
    // stick: F_s = −k_t ξ_s;  slip: F_s = −μ|F_n| ξ̂_s
    if (c.tangential == TangentialMode::stick) w.fs = -ce.kt * ce.spring;
    else if (c.tangential == TangentialMode::slip)
      w.fs = -(law_friction(p, sys_.law) * std::abs(w.fn)) * ce.slip_dir;
    else w.fs.setZero();
    w.f = w.fn * ce.kin.normal + w.fs;
    // τ = −(R − ξ/2) n̂ × F_s on either sphere of a pair, −R_i n̂ × F_s at a
    // wall (physics/law_common.hpp)
    const LeverShares<double> share = lever_shares(ce.kin.overlap, ce.kin.radius_i, ce.kin.radius_j);
    w.ti = share.i * ce.kin.lever_i.cross(w.fs);
    w.tj = share.j * ce.kin.lever_j.cross(-w.fs);
    return w;
  }
  // F_n = k_n ξ_n (1 + γ_n s)
  w.fn = normal_force_on_branch(p, ce.kin.overlap, s);
  if (c.tangential == TangentialMode::stick) {
    // F_s = −k_s ξ_s
    w.fs = -p.ks * ce.spring;
  } else if (c.tangential == TangentialMode::slip) {
    // F_s = −μ|F_n| ξ̂_s. F_n ≥ 0 wherever the contact is active; the signed
    // F_n continues the law smoothly to the ξ_n < 0 side that a step probes
    // around the touch and separation roots (|F_n| would put a kink there).
    w.fs = -coulomb_cap(p, w.fn) * ce.slip_dir;
  } else {
    w.fs.setZero();
  }
  // F_i = F_n n̂ + F_s
  w.f = w.fn * ce.kin.normal + w.fs;
  // τ_i = r_c,i × F_s,  τ_j = r_c,j × (−F_s)
  w.ti = ce.kin.lever_i.cross(w.fs);
  w.tj = ce.kin.lever_j.cross(-w.fs);
  return w;
}

void Model::add(const Contact& c, const Wrench& w, double scale, Evaluation& e) const {
  e.force[c.id.i] += scale * w.f;
  e.torque[c.id.i] += scale * w.ti;
  if (c.id.j >= 0) {
    e.force[c.id.j] -= scale * w.f;
    e.torque[c.id.j] += scale * w.tj;
  }
}

Vec3 Model::acceleration(const Evaluation& e, int p) const {
  // a = F/m + g; a fixed particle has none
  if (sys_.is_fixed(p)) return Vec3::Zero();
  return e.force[p] / sys_.mass[p] + sys_.gravity;
}

double Model::xi_ddot(const Contact& c, const ContactEval& ce, const Evaluation& e) const {
  const Vec3 ai = acceleration(e, c.id.i);
  if (c.id.j < 0) {
    // wall: ξ̈_n = −a_i·n̂
    return -ai.dot(ce.kin.normal);
  }
  const Vec3 aj = acceleration(e, c.id.j);
  // ξ̈_n = −(a_i − a_j)·n̂ − (v_i − v_j)·dn̂/dt
  return -(ai - aj).dot(ce.kin.normal) - (e.v[c.id.i] - e.v[c.id.j]).dot(ce.kin.normal_rate);
}

void Model::solve_stuck(Evaluation& e, const std::vector<int>& stuck) const {
  const int n = static_cast<int>(stuck.size());
  Eigen::VectorXd a0(n);
  Eigen::MatrixXd b(n, n);
  std::vector<Wrench> dw(n);
  for (int m = 0; m < n; ++m) {
    const Contact& c = contacts_[stuck[m]];
    a0[m] = xi_ddot(c, e.c[stuck[m]], e);  // the totals hold s = 0 for every stuck contact
  }
  for (int k = 0; k < n; ++k) {
    const Contact& ck = contacts_[stuck[k]];
    const ContactEval& cek = e.c[stuck[k]];
    // dW/ds: the wrench is affine in s, so W(1) − W(0) is its slope.
    const Wrench w1 = wrench(ck, cek, 1.0), w0 = wrench(ck, cek, 0.0);
    dw[k] = Wrench{w1.fn - w0.fn, w1.fs - w0.fs, w1.f - w0.f, w1.ti - w0.ti, w1.tj - w0.tj};
    for (int m = 0; m < n; ++m) {
      const Contact& cm = contacts_[stuck[m]];
      // Δa_p = ±dF/m_p on the two particles of contact k; column k of B is
      // −(Δa_i − Δa_j)·n̂_m for each stuck contact m (the ṅ term has no s).
      auto da = [&](int p) -> Vec3 {
        if (p < 0 || sys_.is_fixed(p)) return Vec3::Zero();
        Vec3 f = Vec3::Zero();
        if (p == ck.id.i) f += dw[k].f;
        if (p == ck.id.j) f -= dw[k].f;
        return f / sys_.mass[p];
      };
      b(m, k) = -(da(cm.id.i) - da(cm.id.j)).dot(e.c[stuck[m]].kin.normal);
    }
  }
  // B s = −a₀
  const Eigen::VectorXd s = n == 1 ? Eigen::VectorXd::Constant(1, -a0[0] / b(0, 0))
                                   : Eigen::VectorXd(b.partialPivLu().solve(-a0));
  e.stuck_solved = s.allFinite();
  for (int k = 0; k < n; ++k) {
    const double sk = e.stuck_solved ? s[k] : 0.0;
    ContactEval& ce = e.c[stuck[k]];
    ce.s = sk;
    ce.fn += sk * dw[k].fn;
    ce.fs += sk * dw[k].fs;
    add(contacts_[stuck[k]], dw[k], sk, e);
  }
}

void Model::evaluate(Evaluation& e) const {
  const ContactParams& p = sys_.contact;
  const std::size_t n = sys_.size();
  e.force.assign(n, Vec3::Zero());
  e.torque.assign(n, Vec3::Zero());
  e.c.resize(contacts_.size());
  e.stuck_solved = true;
  std::vector<int> stuck;
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const Contact& c = contacts_[k];
    ContactEval& ce = e.c[k];
    const int i = c.id.i;
    if (c.id.j >= 0) {
      const int j = c.id.j;
      ce.kin = sphere_sphere_kinematics(e.x[i] - e.x[j], sys_.radius[i], sys_.radius[j], e.v[i],
                                        e.v[j], e.w[i], e.w[j]);
    } else {
      const WallSpec& wall = sys_.walls[c.id.wall];
      ce.kin = sphere_wall_kinematics(e.x[i], sys_.radius[i], e.v[i], e.w[i], wall.point,
                                      wall.normal);
    }
    if (!c.active()) {
      ce.s = ce.fn = ce.cap_rate = ce.xi_ddot = 0.0;
      ce.fs.setZero();
      continue;
    }
    // Slip direction: ξ̂_s, or v̂_s at a slipping contact whose spring is
    // still zero (it has just started).
    const double len = ce.spring.norm();
    const double vs = ce.kin.v_slip.norm();
    ce.slip_dir = len > 0.0 ? Vec3(ce.spring / len)
                            : (vs > 0.0 ? Vec3(ce.kin.v_slip / vs) : Vec3(Vec3::Zero()));
    ce.s = c.normal == NormalMode::loading ? 1.0 : c.normal == NormalMode::unloading ? -1.0 : 0.0;
    ce.kt = paper() ? p.ks : law_tangential_stiffness(c, ce);
    const Wrench w = wrench(c, ce, ce.s);
    ce.fn = w.fn;
    ce.fs = w.fs;
    add(c, w, 1.0, e);
    if (c.normal == NormalMode::stuck) stuck.push_back(static_cast<int>(k));
  }
  if (!stuck.empty()) solve_stuck(e, stuck);
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const Contact& c = contacts_[k];
    if (!c.active()) continue;
    ContactEval& ce = e.c[k];
    // ċ = d(μ|F_n|/k_s)/dt = μ k_n ξ̇_n (1 + γ_n s)/k_s on the current branch
    // (F_n ≥ 0; continued smoothly to ξ_n < 0 like the slip force)
    if (!paper()) {
      ce.xi_ddot = xi_ddot(c, ce, e);
      ce.cap_rate = friction_ ? law_cap_rate(c, ce) : 0.0;
      continue;
    }
    ce.cap_rate = friction_ ? p.mu * p.kn * ce.kin.overlap_rate * (1.0 + p.gamma_n * ce.s) / p.ks : 0.0;
    ce.xi_ddot = xi_ddot(c, ce, e);
  }
}

double Model::slip_indicator(const ContactEval& ce) {
  // λ = ξ̂_s·v_s − ċ
  return ce.slip_dir.dot(ce.kin.v_slip) - ce.cap_rate;
}

bool Model::rhs(const double* y, double* ydot) const {
  Evaluation& e = scratch_;
  decode(y, e);
  evaluate(e);
  for (std::size_t p = 0; p < sys_.size(); ++p) {
    double* q = ydot + 9 * p;
    // dx/dt = v,  dv/dt = F/m + g,  dω/dt = τ/I
    const Vec3 a = acceleration(e, static_cast<int>(p));
    const Vec3 alpha = sys_.is_fixed(static_cast<int>(p)) ? Vec3::Zero() : Vec3(e.torque[p] / sys_.inertia[p]);
    for (int d = 0; d < 3; ++d) {
      q[d] = e.v[p][d];
      q[3 + d] = a[d];
      q[6 + d] = alpha[d];
    }
  }
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const Contact& c = contacts_[k];
    if (c.spring < 0) continue;
    const ContactEval& ce = e.c[k];
    Vec3 rate;
    if (c.tangential == TangentialMode::slip && ce.spring.squaredNorm() == 0.0) {
      // ξ_s = 0 at a contact that starts slipping: the limit of spring_rate
      // along ξ̂_s = v̂_s, dξ_s/dt = ċ v̂_s.
      rate = ce.cap_rate * ce.slip_dir;
    } else {
      // stick: v_s − (ξ_s·ṅ)n̂;  slip: the radial part replaced by ċ ξ̂_s
      rate = spring_rate(ce.spring, ce.kin.normal, ce.kin.normal_rate, ce.kin.v_slip,
                         c.tangential == TangentialMode::slip, ce.cap_rate);
    }
    for (int d = 0; d < 3; ++d) ydot[c.spring + d] = rate[d];
  }
  if (!e.stuck_solved) return false;
  for (int q = 0; q < size_; ++q)
    if (!std::isfinite(ydot[q])) return false;
  return true;
}

ContactHistories Model::histories(const Evaluation& e) const {
  ContactHistories out;
  for (std::size_t k = 0; k < contacts_.size(); ++k) {
    const Contact& c = contacts_[k];
    // ξ_m of a loading contact is its overlap (the law takes max(ξ_m, ξ_n))
    const double xi_m = c.normal == NormalMode::loading ? 0.0 : c.max_overlap;
    if (c.spring >= 0 || xi_m > 0.0)
      out.emplace_back(c.id, ContactHistory{c.spring >= 0 ? e.c[k].spring : Vec3(Vec3::Zero()), xi_m});
  }
  return out;
}

Model::Tolerances Model::tolerances(double atol, double length) const {
  Tolerances t;
  const double a = atol * length;  // [m]
  t.atol.assign(size_, a);         // positions and springs
  t.relative.assign(size_, 1);
  for (std::size_t p = 0; p < sys_.size(); ++p)
    for (int d = 0; d < 3; ++d) {
      t.relative[9 * p + d] = 0;                              // positions: absolute only
      t.atol[9 * p + 3 + d] = a / tau_;                       // [m/s]
      t.atol[9 * p + 6 + d] = a / (tau_ * sys_.radius[p]);    // [1/s]
    }
  return t;
}

double Model::length_scale(const Evaluation& e) const {
  double u = 0.0;
  double r_min = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < sys_.size(); ++i) {
    r_min = std::min(r_min, sys_.radius[i]);
    for (std::size_t j = i + 1; j < sys_.size(); ++j) u = std::max(u, (e.v[i] - e.v[j]).norm());
    for (const auto& w : sys_.walls) u = std::max(u, std::abs(e.v[i].dot(w.normal)));
  }
  // ℓ = min(R_min, max(u τ, |g| τ²))
  const double l = std::max(u * tau_, sys_.gravity.norm() * tau_ * tau_);
  return l > 0.0 ? std::min(r_min, l) : r_min;
}

}  // namespace impactdem::arkode
