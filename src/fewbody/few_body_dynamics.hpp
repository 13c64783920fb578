#pragma once
// A FewBodySystem as a schemes::SecondOrderSystem (schemes/second_order_system.hpp),
// so that every fixed-step scheme of src/schemes/ runs it through the same
// contact evaluator as Verlet and the bed (physics/contact_force.hpp).
//   q = (x_p, θ_p) per particle, u = (v_p, ω_p), s = the history per
//   candidate contact: ξ_s (3, where μ > 0), then Walton–Braun's ξ_m (1;
//   rate 0, raised to max(ξ_m, ξ_n) by evaluate(), as the law does)
//   a = (F_p/m_p + g, τ_p/I_p),   r = v_s of an active contact, 0 of an open one
// evaluate() calls evaluate_contact with Δt = 0: it rotates ξ_s into the
// tangent plane, caps it at μ|F_n|/k_s and gives the forces; the spring's
// growth ξ_s' = v_s is the scheme's to integrate. Candidates: every pair,
// then every particle–wall combination (as in verlet_integrator.cpp).
#include <vector>

#include "fewbody/system.hpp"
#include "physics/contact_kinematics.hpp"
#include "schemes/second_order_system.hpp"

namespace impactdem {

class FewBodyDynamics : public schemes::SecondOrderSystem {
 public:
  explicit FewBodyDynamics(const FewBodySystem& sys);
  std::size_t dof() const override { return 6 * sys_.size(); }
  std::size_t spring_dof() const override { return stride_ * ids_.size(); }
  void evaluate(const schemes::Vector& q, const schemes::Vector& u, schemes::Vector& s, schemes::Vector& a,
                schemes::Vector& r) override;
  void spring_rate(const schemes::Vector& q, const schemes::Vector& u, const schemes::Vector& s,
                   schemes::Vector& r) override;

  const std::vector<ContactId>& candidates() const { return ids_; }
  ContactKinematics kinematics(const schemes::Vector& q, const schemes::Vector& u, std::size_t c) const;

  schemes::Phase to_phase(const FewBodyState& state) const;
  FewBodyState to_state(const schemes::Phase& p) const;
  // Non-empty histories, for mechanical_energy().
  ContactHistories histories(const schemes::Phase& p) const;

 private:
  const FewBodySystem& sys_;
  std::vector<ContactId> ids_;
  bool springs_;        // ξ_s in s (μ > 0)
  bool plastic_;        // ξ_m in s (Walton–Braun)
  std::size_t stride_;  // doubles of s per candidate
  ContactHistory history(const schemes::Vector& s, std::size_t c) const;
  void put_history(schemes::Vector& s, std::size_t c, const ContactHistory& h) const;
};

}  // namespace impactdem
