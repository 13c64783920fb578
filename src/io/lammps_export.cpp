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

namespace {

std::string velocity_line(long id, const Vec3& v, const Vec3& w) {
  char line[320];
  std::snprintf(line, sizeof line, "%ld %.17g %.17g %.17g %.17g %.17g %.17g\n", id, v.x(), v.y(), v.z(), w.x(), w.y(),
                w.z());
  return line;
}

}  // namespace

std::string lammps_data(const BedState& s, const PeriodicBox& box, double density, const std::string& title,
                        const Projectile* projectile, double projectile_density) {
  std::string out;
  char line[320];
  out += "LAMMPS data file: " + title + "\n\n";
  std::snprintf(line, sizeof line, "%d atoms\n%d atom types\n\n", s.size() + (projectile ? 1 : 0),
                projectile ? 2 : 1);
  out += line;
  double top = lammps_box_top(s);
  if (projectile) top = std::max(top, 1.25 * (projectile->x.z() + projectile->radius));
  std::snprintf(line, sizeof line, "0 %.17g xlo xhi\n0 %.17g ylo yhi\n0 %.17g zlo zhi\n\n", box.lx, box.ly, top);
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
  if (projectile) {
    std::snprintf(line, sizeof line, "%d 2 %.17g %.17g %.17g %.17g %.17g\n", s.size() + 1, 2.0 * projectile->radius,
                  projectile_density, projectile->x.x(), projectile->x.y(), projectile->x.z());
    out += line;
  }
  out += "\nVelocities\n\n";
  for (Index id = 0; id < s.size(); ++id) out += velocity_line(id + 1, s.v[s.index_of_id[id]], s.w[s.index_of_id[id]]);
  if (projectile) out += velocity_line(s.size() + 1, projectile->v, projectile->w);
  return out;
}

}  // namespace impactdem::bed
