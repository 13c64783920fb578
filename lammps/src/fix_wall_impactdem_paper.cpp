// The paper law's floor as a LAMMPS fix: fix_wall_impactdem_paper.h.
#include "fix_wall_impactdem_paper.h"

#include "impactdem_paper_law.h"

#include "atom.h"
#include "error.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;

namespace {

// The arguments of FixWallGran for its storage: hooke/history (3 history
// values per atom), the wall as given. FixWallGran copies what it keeps.
char **wall_gran_args(int narg, char **arg)
{
  static std::vector<std::string> words;
  static std::vector<char *> ptrs;
  if (narg != 10 || std::strcmp(arg[7], "zplane") != 0 || std::strcmp(arg[9], "NULL") != 0)
    words.clear();    // refused below, in the constructor's body
  else
    words = {arg[0], arg[1], "wall/gran", "hooke/history", arg[3], arg[4], "0.0", "0.0", arg[6], "0",
             "zplane", arg[8], "NULL"};
  if (words.empty()) words = {arg[0], arg[1], "wall/gran", "hooke/history", "0", "0", "0", "0", "0", "0",
                              "zplane", "0", "NULL"};
  ptrs.clear();
  for (auto &w : words) ptrs.push_back(&w[0]);
  return ptrs.data();
}

}    // namespace

FixWallImpactdemPaper::FixWallImpactdemPaper(LAMMPS *lmp, int narg, char **arg) :
    FixWallGran(lmp, 13, wall_gran_args(narg, arg)), gamma_hyst(0.0)
{
  if (narg != 10 || std::strcmp(arg[7], "zplane") != 0 || std::strcmp(arg[9], "NULL") != 0)
    error->all(FLERR, "Illegal fix wall/impactdem/paper command: k_n k_s gamma_n mu zplane lo NULL");
  // its own style name, not the "wall/gran" its storage was built with
  delete[] style;
  style = utils::strdup(arg[2]);
  gamma_hyst = utils::numeric(FLERR, arg[5], false, lmp);
  if (gamma_hyst < 0.0 || gamma_hyst >= 1.0)
    error->all(FLERR, "Illegal fix wall/impactdem/paper: need 0 <= gamma_n < 1");
}

void FixWallImpactdemPaper::post_force(int /*vflag*/)
{
  const bool advance = !update->setupflag;    // the setup's call leaves the springs
  double **x = atom->x, **v = atom->v, **f = atom->f;
  double **omega = atom->omega, **torque = atom->torque;
  double *radius = atom->radius;
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double *spring = history_one[i];
    const double gap = x[i][2] - lo;    // centre above the floor, n = +z
    if (gap >= radius[i]) {
      spring[0] = spring[1] = spring[2] = 0.0;    // no contact: no spring
      continue;
    }
    // F_n = k_n xi_n (1 + gamma_n sgn dxi_n/dt), xi_n = R - gap, dxi_n/dt = -v_z
    const double fn = impactdem_paper::normal_force(kn, gamma_hyst, radius[i] - gap, -v[i][2]);
    // v_c = v_i - R w_i x n with n = +z: (v_x - R w_y, v_y + R w_x, .); v_s its x, y part
    const double vs[3] = {v[i][0] - radius[i] * omega[i][1], v[i][1] + radius[i] * omega[i][0], 0.0};
    // xi_s <- xi_s + v_s dt (n does not turn); F_s = -k_s xi_s, cut to mu |F_n|
    if (advance)
      for (int d = 0; d < 2; ++d) spring[d] += vs[d] * dt;
    double fs[2];
    impactdem_paper::capped_spring_force(kt, xmu, fn, spring, fs, 2, advance);
    f[i][0] += fs[0];
    f[i][1] += fs[1];
    f[i][2] += fn;
    // tau = -R (n x F_s), n x F_s = (-F_s,y, F_s,x, 0)
    torque[i][0] += radius[i] * fs[1];
    torque[i][1] -= radius[i] * fs[0];
  }
}
