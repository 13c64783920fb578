#include "io/lammps_export.hpp"

#include <algorithm>
#include <cstdio>

namespace impactdem::bed {

double lammps_box_top(const BedState& s) {
  double top = 0.0, rmax = 0.0;
  for (Index i = 0; i < s.size(); ++i) {
    top = std::max(top, s.x[i].z() + s.radius[i]);
    rmax = std::max(rmax, s.radius[i]);
  }
  return 1.25 * top + 10.0 * rmax;
}

std::string lammps_data(const BedState& s, const PeriodicBox& box, double density, const std::string& title) {
  std::string out;
  char line[256];
  out += "LAMMPS data file: " + title + "\n\n";
  std::snprintf(line, sizeof line, "%d atoms\n1 atom types\n\n", s.size());
  out += line;
  std::snprintf(line, sizeof line, "0 %.17g xlo xhi\n0 %.17g ylo yhi\n0 %.17g zlo zhi\n\n", box.lx, box.ly,
                lammps_box_top(s));
  out += line;
  out += "Atoms # sphere\n\n";
  for (Index id = 0; id < s.size(); ++id) {
    const Index i = s.index_of_id[id];
    Vec3 x = s.x[i];
    box.wrap(x);
    std::snprintf(line, sizeof line, "%d 1 %.17g %.17g %.17g %.17g %.17g\n", id + 1, 2.0 * s.radius[i], density,
                  x.x(), x.y(), x.z());
    out += line;
  }
  return out;
}

}  // namespace impactdem::bed
