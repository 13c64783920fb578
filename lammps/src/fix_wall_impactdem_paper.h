/* The floor of impactdem (docs/model.md, "Walls") as a LAMMPS fix: a flat
   wall z = lo, normal +z, infinite mass, with the paper law of
   pair_impactdem_paper.h (R_j -> infinity, v_j = w_j = 0). Written against
   LAMMPS's public API; the per-atom spring storage (and its migration
   between MPI ranks and into restart files) is FixWallGran's.

     fix ID group wall/impactdem/paper k_n k_s gamma_n mu zplane lo NULL */

#ifdef FIX_CLASS
// clang-format off
FixStyle(wall/impactdem/paper,FixWallImpactdemPaper);
// clang-format on
#else

#ifndef LMP_FIX_WALL_IMPACTDEM_PAPER_H
#define LMP_FIX_WALL_IMPACTDEM_PAPER_H

#include "fix_wall_gran.h"

namespace LAMMPS_NS {

class FixWallImpactdemPaper : public FixWallGran {
 public:
  FixWallImpactdemPaper(class LAMMPS *, int, char **);
  void post_force(int) override;

 protected:
  double gamma_hyst;  // gamma_n of the paper law (dimensionless)
};

}    // namespace LAMMPS_NS

#endif
#endif
