// The LAMMPS data file of a bed (atom_style sphere, SI): header, box and
// atoms, positions wrapped into the period.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "io/lammps_export.hpp"

using namespace impactdem;
using namespace impactdem::bed;

TEST(LammpsExport, LammpsDataFileFormat) {
  BedState s;
  s.resize(2);
  for (int k = 0; k < 2; ++k) {
    s.id[k] = 1 - k;
    s.radius[k] = 1e-3;
  }
  s.x[0] = Vec3(0.074999, 0.01, 0.001);
  s.x[1] = Vec3(-1e-4, 0.02, 0.0035);  // outside the period: written wrapped
  s.update_index_of_id();
  const std::string d = lammps_data(s, PeriodicBox{0.075, 0.075, 0.25}, 200.0, "test bed");
  std::istringstream in(d);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("LAMMPS data file", 0), 0u);
  EXPECT_NE(d.find("\n2 atoms\n1 atom types\n"), std::string::npos);
  EXPECT_NE(d.find("\n0 0.074999999999999997 xlo xhi\n"), std::string::npos);
  EXPECT_NE(d.find("\nAtoms # sphere\n\n"), std::string::npos);
  // id 1 is the particle with id 0 (index 1), wrapped into [0, L)
  const std::size_t at = d.find("\n1 1 0.002 200 ");
  ASSERT_NE(at, std::string::npos) << d;
  std::istringstream row(d.substr(at + 1));
  int id, type;
  double diameter, density, x, y, z;
  row >> id >> type >> diameter >> density >> x >> y >> z;
  EXPECT_EQ(x, 0.075 - 1e-4);
  EXPECT_EQ(z, 0.0035);
}
