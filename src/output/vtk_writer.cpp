#include "output/vtk_writer.hpp"

#include <cstdio>
#include <sstream>

#include "output/number_format.hpp"

namespace impactdem::bed {
namespace {

// One appended block: UInt64 byte count, then the bytes.
template <class T>
void append_block(std::string& blob, const std::vector<T>& data) {
  const std::uint64_t bytes = data.size() * sizeof(T);
  blob.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);
  blob.append(reinterpret_cast<const char*>(data.data()), bytes);
}

}  // namespace

std::string vtp_document(const BedState& s, const std::vector<std::int32_t>& contacts, double time) {
  const Index n = s.size();
  std::vector<std::int32_t> ids(n), count(n);
  std::vector<double> radius(n), pos(3 * static_cast<std::size_t>(n)), vel(pos.size()), ang(pos.size());
  std::vector<std::int64_t> conn(n), offs(n);
  for (Index id = 0; id < n; ++id) {
    const Index i = s.index_of_id[id];
    ids[id] = id;
    count[id] = contacts[i];
    radius[id] = s.radius[i];
    for (int c = 0; c < 3; ++c) {
      pos[3 * id + c] = s.x[i][c];
      vel[3 * id + c] = s.v[i][c];
      ang[3 * id + c] = s.w[i][c];
    }
    conn[id] = id;
    offs[id] = id + 1;
  }
  std::string blob;
  std::vector<std::uint64_t> offset;
  auto add = [&](const auto& v) {
    offset.push_back(blob.size());
    append_block(blob, v);
  };
  add(ids);
  add(radius);
  add(vel);
  add(ang);
  add(count);
  add(pos);
  add(conn);
  add(offs);
  std::vector<double> t{time};
  add(t);

  std::ostringstream x;
  auto array = [&](const char* type, const char* name, int comps, std::size_t k) {
    x << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\"";
    if (comps > 1) x << " NumberOfComponents=\"" << comps << "\"";
    x << " format=\"appended\" offset=\"" << offset[k] << "\"/>\n";
  };
  x << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
    << "  <PolyData>\n"
    << "    <FieldData>\n"
    << "      <DataArray type=\"Float64\" Name=\"TIME\" NumberOfTuples=\"1\" format=\"appended\" offset=\""
    << offset[8] << "\"/>\n"
    << "    </FieldData>\n"
    << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
    << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
    << "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  array("Int32", "id", 1, 0);
  array("Float64", "radius", 1, 1);
  array("Float64", "velocity", 3, 2);
  array("Float64", "angular_velocity", 3, 3);
  array("Int32", "contact_count", 1, 4);
  x << "      </PointData>\n      <Points>\n";
  array("Float64", "position", 3, 5);
  x << "      </Points>\n      <Verts>\n";
  array("Int64", "connectivity", 1, 6);
  array("Int64", "offsets", 1, 7);
  x << "      </Verts>\n    </Piece>\n  </PolyData>\n  <AppendedData encoding=\"raw\">\n   _";
  std::string doc = x.str();
  doc += blob;
  doc += "\n  </AppendedData>\n</VTKFile>\n";
  return doc;
}

std::string pvd_document(const std::vector<VtkEntry>& entries) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto& e : entries)
    x << "    <DataSet timestep=\"" << format_number(e.time) << "\" group=\"\" part=\"0\" file=\"" << e.file << "\"/>\n";
  x << "  </Collection>\n</VTKFile>\n";
  return x.str();
}

}  // namespace impactdem::bed
