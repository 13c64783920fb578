#pragma once
// The ODE that the ARKODE reference path integrates for a few-particle scene
// (docs/model.md, docs/arkode.md). Piecewise smooth: the contact modes below are fixed between
// events, and at every event the integrator stops, the modes change, the
// state vector is rebuilt and the stepper restarts (arkode_events.hpp).
//
// State vector y (SI units):
//   per particle p, 9 doubles at 9p:  x_p [m], v_p [m/s], ω_p [1/s]
//   then per *active* contact with μ > 0, in contact order: ξ_s [m] (3)
//   (μ = 0: no tangential state at all — docs/model.md "a scene pays only for the
//   physics it uses").
//
// Right-hand side:
//   dx/dt = v,  m dv/dt = Σ F + m g,  I dω/dt = Σ r_c × F_s
//   dξ_s/dt = spring_rate(...)   (physics/tangential_law.hpp)
//
// Normal force of an active contact (physics/normal_law.hpp):
//   F_n = k_n ξ_n (1 + γ_n s),  s = +1 loading (ξ̇_n > 0), −1 unloading,
//   and in the Filippov "stuck" mode s ∈ [−1, 1] is solved each evaluation so
//   that ξ̈_n = 0: ξ̈ is affine in the s of the stuck contacts,
//   ξ̈ = a₀ + B s, where a₀ is the evaluation with s = 0 and column k of B is
//   the change of ξ̈ when contact k's wrench goes from s = 0 to s = 1 (two
//   evaluations of its force); B s = −a₀ is solved by LU.
//
// Tangential force (Cundall–Strack, physics/tangential_law.hpp):
//   stick: F_s = −k_s ξ_s
//   slip:  F_s = −μ|F_n| ξ̂_s  (ξ̂_s = v̂_s while ξ_s = 0, at a contact that
//          starts slipping), |ξ_s| held on the cap c = μ|F_n|/k_s by the
//          rate ċ = μ k_n ξ̇_n (1 + γ_n s)/k_s of the current branch.
//          F_n ≥ 0 while a contact is active; on the ξ_n < 0 side, which
//          steps probe around the touch and separation roots, the signed
//          F_n continues these smoothly (no kink at F_n = 0).
//          In the stuck mode ξ̇_n = 0, so ċ = 0: the term μ k_n ξ_n γ_n ṡ/k_s
//          of a varying solved s is left out (ṡ = 0 under a steady load).
//          A slipping spring then drifts off the cap only while the load on a
//          stuck contact changes; the slip force −μ|F_n|ξ̂_s does not depend
//          on its length, and every event puts it back on the cap.
//   Torques τ_i = r_c,i × F_s, τ_j = r_c,j × (−F_s) (as physics/contact_force.hpp).
//
// The other laws of the family (physics/contact_laws.hpp; docs/arkode.md
// "Contact laws") use the same state and tangential modes with their own
// F_n and k_t; their normal modes:
//   spring_dashpot, hertz_mindlin  smooth: F_n(ξ_n, ξ̇_n) of the law, one mode
//                                  from touch to separation at ξ_n = 0
//   walton_braun   loading   F_n = k₁ ξ_n (virgin curve, ξ_m = ξ_n)
//                  unloading F_n = k₂ (ξ_n − ξ₀), ξ₀ = ξ_m (1 − k₁/k₂)
//                  detached  F_n = 0 while ξ₀ > ξ_n > 0 (no spring)
//   stick: F_s = −k_t ξ_s;  slip: F_s = −μ|F_n| ξ̂_s, |ξ_s| on c = μ|F_n|/k_t,
//   ċ = μ (d|F_n|/dt − |F_n| k̇_t/k_t)/k_t with dF_n/dt from ξ̇_n and ξ̈_n.
//
// Only the ARKODE path uses this file; the force law itself is the shared
// evaluators' (normal_force_on_branch, coulomb_cap, spring_rate, the
// contact kinematics).
#include <vector>

#include "fewbody/system.hpp"
#include "physics/contact_kinematics.hpp"

namespace impactdem::arkode {

// smooth: the spring–dashpot and Hertz laws; detached: Walton–Braun between ξ₀ and 0.
enum class NormalMode { open, loading, unloading, stuck, smooth, detached };
enum class TangentialMode { none, stick, slip };  // none: open contact or μ = 0

// One candidate contact (every particle pair and particle–wall combination)
// and its current mode. Modes change only at events.
struct Contact {
  ContactId id;
  double guard_overlap = 0.0;  // overlap_limit(smaller radius) [m]
  NormalMode normal = NormalMode::open;
  TangentialMode tangential = TangentialMode::none;
  int spring = -1;             // offset of ξ_s in y, −1: none
  int episode = -1;            // index into FewBodyResult::contacts while active
  PairScale scale{};           // m*, R* of the pair
  double max_overlap = 0.0;    // Walton–Braun ξ_m [m], set at the turnaround
  bool active() const { return normal != NormalMode::open; }
};

// What one evaluation gives for one contact.
struct ContactEval {
  ContactKinematics kin{};
  Vec3 spring = Vec3::Zero();    // ξ_s [m] (zero without a spring)
  Vec3 slip_dir = Vec3::Zero();  // ξ̂_s, or v̂_s while ξ_s = 0, or zero
  double s = 0.0;                // damping branch value in use
  double fn = 0.0;               // F_n [N]
  Vec3 fs = Vec3::Zero();        // F_s on i [N]
  double kt = 0.0;               // k_t [N/m] (the paper law: k_s)
  double cap_rate = 0.0;         // ċ [m/s]
  double xi_ddot = 0.0;          // ξ̈_n [m/s²]
};

// A decoded state plus everything computed from it with the current modes.
struct Evaluation {
  std::vector<Vec3> x, v, w;       // inputs (with ContactEval::spring)
  std::vector<ContactEval> c;      // per candidate contact
  std::vector<Vec3> force, torque; // totals per particle (gravity excluded)
  bool stuck_solved = true;        // false: singular stuck system
};

class Model {
 public:
  explicit Model(const FewBodySystem& sys);

  const FewBodySystem& system() const { return sys_; }
  bool friction() const { return friction_; }
  std::vector<Contact>& contacts() { return contacts_; }
  const std::vector<Contact>& contacts() const { return contacts_; }

  // Lay out ξ_s slots for the active contacts (μ > 0); returns the size of y.
  int assign_springs();
  int state_size() const { return size_; }

  // y ↔ Evaluation inputs (x, v, ω, ξ_s).
  void decode(const double* y, Evaluation& e) const;
  void encode(const Evaluation& e, std::vector<double>& y) const;
  void load(const FewBodyState& s, Evaluation& e) const;  // springs zero
  FewBodyState particles(const Evaluation& e) const;

  // Kinematics of every contact; forces, the stuck solve and ξ̈_n of the
  // active ones — all with the current modes.
  void evaluate(Evaluation& e) const;

  // dy/dt from y; false when the result is not finite.
  bool rhs(const double* y, double* ydot) const;

  // Acceleration of particle p [m/s²] in an evaluated state.
  Vec3 acceleration(const Evaluation& e, int p) const;

  // Slip→stick indicator λ = ξ̂_s·v_s − ċ (> 0 while the trial spring would
  // grow past the cap).
  static double slip_indicator(const ContactEval& ce);

  // The contacts' histories (ξ_s, ξ_m) for mechanical_energy().
  ContactHistories histories(const Evaluation& e) const;

  // The spring cap c = μ|F_n|/k_t [m] of an evaluated active contact (the
  // paper law: μ max(F_n, 0)/k_s).
  double spring_cap(const ContactEval& ce) const;
  // Whether a contact touching at F_n = 0 with ξ_s = 0 slips from the start
  // (its trial spring force grows faster than the cap), in its new mode.
  bool slips_at_touch(const Contact& c, const ContactEval& ce) const;
  bool paper() const { return sys_.law.model == ContactModel::paper; }

  // Per-component error control for ARKODE. atol is a pure number, turned
  // into each component's units by the scene's characteristic length ℓ and
  // time τ (the weight of y_i is 1/(rtol|y_i| + atol_i), or 1/(atol_i +
  // 16 ε|y_i|) where `relative` is 0):
  //   positions  atol ℓ [m], absolute only: positions enter the law only
  //              through differences (overlaps ≪ coordinates), and a
  //              relative tolerance on a coordinate would depend on where the
  //              origin is; 16 ε|x| is the round-off floor
  //   velocities rtol|v| + atol ℓ/τ        [m/s]
  //   ω          rtol|ω| + atol ℓ/(τ R_p)  [1/s]
  //   springs    rtol|ξ_s| + atol ℓ        [m]
  // τ = 1/ω_max of the stiffest contact mode (physics/stability.hpp), and ℓ
  // the overlap scale of length_scale(), so that atol = rtol makes rtol the
  // relative accuracy of the overlaps, velocities and springs alike.
  struct Tolerances {
    std::vector<double> atol;
    std::vector<char> relative;
  };
  Tolerances tolerances(double atol, double length) const;
  double contact_time() const { return tau_; }

  // Overlap scale ℓ [m] of a state: ℓ = min(R_min, max(u τ, |g| τ²)), with u
  // the largest relative speed of a pair or particle speed toward a wall —
  // u τ is ξ_max = u/ω of an impact at u, |g| τ² the order of a rest overlap
  // m g/k_n. R_min when nothing moves or falls.
  double length_scale(const Evaluation& e) const;

 private:
  struct Wrench {
    double fn;
    Vec3 fs, f, ti, tj;  // F_s, F on i, torques on i and j
  };
  Wrench wrench(const Contact& c, const ContactEval& ce, double s) const;
  void add(const Contact& c, const Wrench& w, double scale, Evaluation& e) const;
  void solve_stuck(Evaluation& e, const std::vector<int>& stuck) const;
  double xi_ddot(const Contact& c, const ContactEval& ce, const Evaluation& e) const;
  double law_normal_force(const Contact& c, const ContactEval& ce) const;
  double law_cap_rate(const Contact& c, const ContactEval& ce) const;
  double law_tangential_stiffness(const Contact& c, const ContactEval& ce) const;

  const FewBodySystem& sys_;
  bool friction_;
  std::vector<Contact> contacts_;
  int size_ = 0;
  double tau_ = 1.0;               // characteristic contact time [s]
  mutable Evaluation scratch_;     // RHS work space (one integrator at a time)
};

}  // namespace impactdem::arkode
