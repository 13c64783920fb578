#include "io/vtk_writer.hpp"

#include <cstdio>
#include <sstream>

#include "io/number_format.hpp"
#include "io/output_dir.hpp"

namespace impactdem::bed {
namespace {

// One appended block: UInt64 byte count, then `count` tuples of `comps`
// values value(id, c), streamed in id order through a small buffer.
template <class T, class F>
void stream_block(std::ostream& out, std::size_t count, int comps, F value) {
  const std::uint64_t bytes = count * comps * sizeof(T);
  out.write(reinterpret_cast<const char*>(&bytes), sizeof bytes);
  std::vector<T> buf;
  constexpr std::size_t kChunk = 4096;
  buf.reserve(kChunk * comps);
  auto flush = [&] {
    out.write(reinterpret_cast<const char*>(buf.data()), static_cast<std::streamsize>(buf.size() * sizeof(T)));
    buf.clear();
  };
  for (std::size_t id = 0; id < count; ++id) {
    for (int c = 0; c < comps; ++c) buf.push_back(value(id, c));
    if (buf.size() >= kChunk * comps) flush();
  }
  flush();
}

}  // namespace

void write_vtp(std::ostream& out, const BedState& s, const std::vector<std::int32_t>& contacts, double time) {
  const Index n = s.size();
  const std::size_t un = static_cast<std::size_t>(n);
  // appended blocks in file order: id, radius, velocity, angular velocity,
  // contact count, position, connectivity, offsets, TIME; each 8 + bytes long
  const std::size_t block_bytes[9] = {4 * un, 8 * un, 24 * un, 24 * un, 4 * un, 24 * un, 8 * un, 8 * un, 8};
  std::uint64_t offset[9];
  offset[0] = 0;
  for (int k = 1; k < 9; ++k) offset[k] = offset[k - 1] + 8 + block_bytes[k - 1];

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
  out << x.str();

  const auto at = [&](std::size_t id) { return s.index_of_id[id]; };  // particles in id order
  stream_block<std::int32_t>(out, un, 1, [&](std::size_t id, int) { return static_cast<std::int32_t>(id); });
  stream_block<double>(out, un, 1, [&](std::size_t id, int) { return s.radius[at(id)]; });
  stream_block<double>(out, un, 3, [&](std::size_t id, int c) { return s.v[at(id)][c]; });
  stream_block<double>(out, un, 3, [&](std::size_t id, int c) { return s.w[at(id)][c]; });
  stream_block<std::int32_t>(out, un, 1, [&](std::size_t id, int) { return contacts[at(id)]; });
  stream_block<double>(out, un, 3, [&](std::size_t id, int c) { return s.x[at(id)][c]; });
  stream_block<std::int64_t>(out, un, 1, [&](std::size_t id, int) { return static_cast<std::int64_t>(id); });
  stream_block<std::int64_t>(out, un, 1, [&](std::size_t id, int) { return static_cast<std::int64_t>(id + 1); });
  stream_block<double>(out, 1, 1, [&](std::size_t, int) { return time; });
  out << "\n  </AppendedData>\n</VTKFile>\n";
}

void write_vtp(const std::filesystem::path& path, const BedState& s, const std::vector<std::int32_t>& contacts,
               double time) {
  write_file_atomic(path, [&](std::ostream& out) { write_vtp(out, s, contacts, time); });
}

std::string vtp_document(const BedState& s, const std::vector<std::int32_t>& contacts, double time) {
  std::ostringstream out;
  write_vtp(out, s, contacts, time);
  return out.str();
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
