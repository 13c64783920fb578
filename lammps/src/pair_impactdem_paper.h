/* The paper law of impactdem (He, Zhang & Zhou 2013; impactdem docs/model.md)
   as a LAMMPS pair style, written against LAMMPS's public API (the granular
   neighbour list and contact history of PairGranHookeHistory, whose storage
   and bookkeeping it reuses). SI units.

     pair_style impactdem/paper k_n k_s gamma_n mu
     pair_coeff * *

   Normal: F_n = k_n xi_n (1 + gamma_n sgn(dxi_n/dt)) n, n from j to i,
   dxi_n/dt = -(v_i - v_j).n (positive on approach): loading (1 + gamma_n) k_n,
   unloading (1 - gamma_n) k_n, no velocity damping.
   Tangential (Cundall-Strack): the spring xi_s is rotated into the plane
   perpendicular to n keeping its length, then xi_s += v_s dt, with
   v_s the tangential part of v_c = (v_i - v_j) - (R_i w_i + R_j w_j) x n;
   trial F_s = -k_s xi_s, cut to mu |F_n| (the spring with it).
   Torques tau_i = -R_i (n x F_s), tau_j = -R_j (n x F_s): lever R, not R - xi/2. */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(impactdem/paper,PairImpactdemPaper);
// clang-format on
#else

#ifndef LMP_PAIR_IMPACTDEM_PAPER_H
#define LMP_PAIR_IMPACTDEM_PAPER_H

#include "pair_gran_hooke_history.h"

namespace LAMMPS_NS {

class PairImpactdemPaper : public PairGranHookeHistory {
 public:
  PairImpactdemPaper(class LAMMPS *);
  void compute(int, int) override;
  void settings(int, char **) override;
  void write_restart_settings(FILE *) override;
  void read_restart_settings(FILE *) override;

 protected:
  double gamma_hyst;  // gamma_n of the paper law (dimensionless)
};

}    // namespace LAMMPS_NS

#endif
#endif
