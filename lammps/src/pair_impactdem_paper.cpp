// The paper law as a LAMMPS pair style: pair_impactdem_paper.h.
#include "pair_impactdem_paper.h"

#include "impactdem_paper_law.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "fix_neigh_history.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"
#include "utils.h"

#include <cmath>

using namespace LAMMPS_NS;

namespace {

// The spring rotated into the plane perpendicular to n, its length kept;
// a spring along n leaves nothing tangential (zero), a zero one stays zero.
void rotate_into_plane(double *s, const double *n)
{
  const double len2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
  if (len2 == 0.0) return;
  const double sn = s[0] * n[0] + s[1] * n[1] + s[2] * n[2];
  double p[3] = {s[0] - sn * n[0], s[1] - sn * n[1], s[2] - sn * n[2]};
  const double p2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
  const double scale = p2 > 0.0 ? std::sqrt(len2 / p2) : 0.0;
  for (int d = 0; d < 3; ++d) s[d] = p[d] * scale;
}

}    // namespace

PairImpactdemPaper::PairImpactdemPaper(LAMMPS *lmp) : PairGranHookeHistory(lmp), gamma_hyst(0.0)
{
  single_enable = 0;    // no single(): it would need the pair's spring
}

void PairImpactdemPaper::settings(int narg, char **arg)
{
  if (narg != 4) error->all(FLERR, "Illegal pair_style impactdem/paper command: k_n k_s gamma_n mu");
  kn = utils::numeric(FLERR, arg[0], false, lmp);
  kt = utils::numeric(FLERR, arg[1], false, lmp);
  gamma_hyst = utils::numeric(FLERR, arg[2], false, lmp);
  xmu = utils::numeric(FLERR, arg[3], false, lmp);
  gamman = gammat = 0.0;
  dampflag = 0;
  limit_damping = 0;
  if (kn < 0.0 || kt < 0.0 || gamma_hyst < 0.0 || gamma_hyst >= 1.0 || xmu < 0.0)
    error->all(FLERR, "Illegal pair_style impactdem/paper: need k_n, k_s, mu >= 0 and 0 <= gamma_n < 1");
}

// A restart file keeps the parent's settings and γ_n after them; read_restart
// rebuilds the style without its pair_style line, so γ_n must come from there.
void PairImpactdemPaper::write_restart_settings(FILE *fp)
{
  PairGranHookeHistory::write_restart_settings(fp);
  fwrite(&gamma_hyst, sizeof(double), 1, fp);
}

void PairImpactdemPaper::read_restart_settings(FILE *fp)
{
  PairGranHookeHistory::read_restart_settings(fp);
  if (comm->me == 0) utils::sfread(FLERR, &gamma_hyst, sizeof(double), 1, fp, nullptr, error);
  MPI_Bcast(&gamma_hyst, 1, MPI_DOUBLE, 0, world);
}

void PairImpactdemPaper::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  // the setup's force call (before step 1) leaves the springs as they are
  const bool advance = !update->setupflag;

  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **omega = atom->omega, **torque = atom->torque;
  double *radius = atom->radius;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;

  for (int ii = 0; ii < list->inum; ii++) {
    const int i = list->ilist[ii];
    int *jlist = list->firstneigh[i];
    int *touch = fix_history->firstflag[i];
    double *all_springs = fix_history->firstvalue[i];
    for (int jj = 0; jj < list->numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      double *spring = &all_springs[3 * jj];
      const double del[3] = {x[i][0] - x[j][0], x[i][1] - x[j][1], x[i][2] - x[j][2]};
      const double rsq = del[0] * del[0] + del[1] * del[1] + del[2] * del[2];
      const double radsum = radius[i] + radius[j];
      if (rsq >= radsum * radsum) {
        touch[jj] = 0;    // the contact ends: its spring goes
        spring[0] = spring[1] = spring[2] = 0.0;
        continue;
      }
      touch[jj] = 1;
      const double r = std::sqrt(rsq);
      const double n[3] = {del[0] / r, del[1] / r, del[2] / r};
      const double vr[3] = {v[i][0] - v[j][0], v[i][1] - v[j][1], v[i][2] - v[j][2]};

      // F_n = k_n xi_n (1 + gamma_n sgn dxi_n/dt), dxi_n/dt = -(v_i - v_j).n
      const double rate = -(vr[0] * n[0] + vr[1] * n[1] + vr[2] * n[2]);
      const double fn = impactdem_paper::normal_force(kn, gamma_hyst, radsum - r, rate);

      // v_c = (v_i - v_j) - (R_i w_i + R_j w_j) x n, v_s its tangential part
      const double w[3] = {radius[i] * omega[i][0] + radius[j] * omega[j][0],
                           radius[i] * omega[i][1] + radius[j] * omega[j][1],
                           radius[i] * omega[i][2] + radius[j] * omega[j][2]};
      double vc[3] = {vr[0] - (w[1] * n[2] - w[2] * n[1]), vr[1] - (w[2] * n[0] - w[0] * n[2]),
                      vr[2] - (w[0] * n[1] - w[1] * n[0])};
      const double vcn = vc[0] * n[0] + vc[1] * n[1] + vc[2] * n[2];
      for (int d = 0; d < 3; ++d) vc[d] -= vcn * n[d];

      // xi_s <- rot(xi_s, n) + v_s dt; F_s = -k_s xi_s, cut to mu |F_n|
      if (advance) {
        rotate_into_plane(spring, n);
        for (int d = 0; d < 3; ++d) spring[d] += vc[d] * dt;
      }
      double fs[3];
      impactdem_paper::capped_spring_force(kt, xmu, fn, spring, fs, 3, advance);

      const double fx = fn * n[0] + fs[0], fy = fn * n[1] + fs[1], fz = fn * n[2] + fs[2];
      // tau_i = -R_i u, tau_j = -R_j u, u = n x F_s
      const double u[3] = {n[1] * fs[2] - n[2] * fs[1], n[2] * fs[0] - n[0] * fs[2], n[0] * fs[1] - n[1] * fs[0]};
      f[i][0] += fx;
      f[i][1] += fy;
      f[i][2] += fz;
      for (int d = 0; d < 3; ++d) torque[i][d] -= radius[i] * u[d];
      if (newton_pair || j < nlocal) {
        f[j][0] -= fx;
        f[j][1] -= fy;
        f[j][2] -= fz;
        for (int d = 0; d < 3; ++d) torque[j][d] -= radius[j] * u[d];
      }
      if (evflag) ev_tally_xyz(i, j, nlocal, newton_pair, 0.0, 0.0, fx, fy, fz, del[0], del[1], del[2]);
    }
  }
  if (vflag_fdotr) virial_fdotr_compute();
}
