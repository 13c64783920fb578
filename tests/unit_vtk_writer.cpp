// The VTK files' structure: the PolyData fields and raw appended blocks of a
// .vtp, and the .pvd collection.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>

#include "io/vtk_writer.hpp"

using namespace impactdem;
using namespace impactdem::bed;

TEST(VtkWriter, PolyDataHasTheFieldsAndRawAppendedBlocks) {
  BedState s;
  s.resize(3);
  for (int k = 0; k < 3; ++k) {
    s.id[k] = k;
    s.radius[k] = 1e-3;
    s.x[k] = Vec3(k, 0, 0);
  }
  s.update_index_of_id();
  const std::string doc = vtp_document(s, {1, 2, 0}, 0.5);
  for (const char* name : {"\"position\"", "\"radius\"", "\"velocity\"", "\"angular_velocity\"", "\"contact_count\"",
                           "NumberOfPoints=\"3\"", "encoding=\"raw\"", "header_type=\"UInt64\""})
    EXPECT_NE(doc.find(name), std::string::npos) << name;
  // the appended section: '_' then the first block's UInt64 size (3 Int32 ids = 12 bytes)
  const std::size_t us = doc.find('_', doc.find("<AppendedData"));
  std::uint64_t bytes = 0;
  std::memcpy(&bytes, doc.data() + us + 1, 8);
  EXPECT_EQ(bytes, 12u);
  const std::string pvd = pvd_document({{0, 0.0, "vtk/a.vtp"}, {10, 5e-5, "vtk/b.vtp"}});
  EXPECT_NE(pvd.find("timestep=\"5.0000000000000002e-05\""), std::string::npos) << pvd;
  EXPECT_NE(pvd.find("file=\"vtk/b.vtp\""), std::string::npos);
}
