#include "output/checkpoint.hpp"
#include "output/fnv1a.hpp"

#include <cstring>
#include <fstream>
#include <sstream>

#include "output/output_dir.hpp"

namespace impactdem::bed {
namespace {

constexpr char kMagic[] = "IMPACTDEM-BED-CHECKPOINT\n";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;
constexpr std::uint32_t kByteOrder = 0x01020304u;

// Byte sinks of the encoder: the payload is encoded twice — once into a
// HashSink (its size and FNV-1a for the header), once into the file — so a
// checkpoint is never held in memory whole (docs/performance.md, memory).
struct HashSink {
  std::uint64_t size = 0;
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a 64 offset basis (output/fnv1a.hpp)
  void put(const char* p, std::size_t n) {
    hash = fnv1a(p, n, hash);
    size += n;
  }
};
struct StreamSink {
  std::ostream& out;
  void put(const char* p, std::size_t n) { out.write(p, static_cast<std::streamsize>(n)); }
};

template <class Sink>
class Writer {
 public:
  explicit Writer(Sink& sink) : sink_(sink) {}
  template <class T>
  void pod(const T& v) {
    sink_.put(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void array(const std::vector<T>& v) {
    pod<std::uint64_t>(v.size());
    sink_.put(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    sink_.put(s.data(), s.size());
  }
  void raw(const char* p, std::size_t n) { sink_.put(p, n); }

 private:
  Sink& sink_;
};

class Reader {
 public:
  Reader(const std::string& b, std::size_t pos, std::string where) : b_(b), pos_(pos), where_(std::move(where)) {}
  template <class T>
  T pod() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <class T>
  void array(std::vector<T>& v) {
    const auto n = pod<std::uint64_t>();
    if (n > b_.size()) fail("an array length is corrupt");
    need(n * sizeof(T));
    v.resize(n);
    std::memcpy(static_cast<void*>(v.data()), b_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }
  std::string str() {
    const auto n = pod<std::uint64_t>();
    need(n);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  std::size_t pos() const { return pos_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw CheckpointError(where_ + ": not a usable impactdem bed checkpoint: " + what);
  }

 private:
  void need(std::size_t n) const {
    if (pos_ + n > b_.size()) fail("the file is truncated");
  }
  const std::string& b_;
  std::size_t pos_;
  std::string where_;
};

std::string hex(std::uint64_t v) {
  std::ostringstream s;
  s << std::hex << v;
  return s.str();
}

}  // namespace

std::string build_identity() {
  return std::string("impactdem ") + IMPACTDEM_VERSION + " (" + IMPACTDEM_GIT + "; " + IMPACTDEM_COMPILER +
         "; " + IMPACTDEM_CXX_FLAGS + ")";
}

std::uint64_t scene_hash(const std::string& resolved_toml) {
  return fnv1a(resolved_toml.data(), resolved_toml.size());
}

namespace {

// The payload: every field of the checkpoint after the header, in order.
template <class Sink>
void encode_payload(Sink& sink, const CheckpointView& c) {
  Writer<Sink> p(sink);
  p.pod(c.box.lx);
  p.pod(c.box.ly);
  p.pod(c.box.height);
  p.pod(c.scheduled_steps);
  p.pod(c.counters.step);
  p.pod(c.counters.builds);
  p.pod(c.counters.sorts);
  const BedState& s = c.state;
  p.array(s.id);
  p.array(s.x);
  p.array(s.v);
  p.array(s.w);
  p.array(s.f);
  p.array(s.t);
  p.array(s.radius);
  p.array(s.mass);
  p.array(s.inertia);
  p.array(s.x_ref);
  p.array(s.floor_spring);
  p.array(s.lid_spring);
  p.array(s.floor_touch);
  p.array(s.lid_touch);
  p.array(c.history.offset);
  p.array(c.history.partner_id);
  p.array(c.history.spring);
  p.template pod<std::uint64_t>(c.record.series_rows.size());
  for (const auto& r : c.record.series_rows) p.str(r);
  p.template pod<std::uint64_t>(c.record.snapshots.size());
  for (const auto& e : c.record.snapshots) {
    p.pod(e.step);
    p.pod(e.time);
    p.str(e.file);
  }
  p.pod(c.record.energy_reference);
  p.template pod<std::uint8_t>(c.record.has_energy_reference);
}

// Header (with the payload's size and checksum from a first, hashing pass),
// then the payload.
void encode(std::ostream& out, const CheckpointView& c) {
  HashSink payload;
  encode_payload(payload, c);
  StreamSink sink{out};
  Writer<StreamSink> h(sink);
  h.raw(kMagic, kMagicSize);
  h.pod(kCheckpointFormat);
  h.pod(kByteOrder);
  h.str(c.build);
  h.pod(c.scene_hash);
  h.str(c.scene_path);
  h.pod<std::uint64_t>(payload.size);
  h.pod(payload.hash);
  encode_payload(sink, c);
}

}  // namespace

CheckpointView Checkpoint::view() const {
  return {build, scene_hash, scene_path, box, scheduled_steps, counters, state, history, record};
}

std::string encode_checkpoint(const Checkpoint& c) {
  std::ostringstream out;
  encode(out, c.view());
  return out.str();
}

Checkpoint decode_checkpoint(const std::string& b, const std::string& where) {
  if (b.size() < kMagicSize || b.compare(0, kMagicSize, kMagic) != 0)
    throw CheckpointError(where + ": not an impactdem bed checkpoint (bad magic)");
  Reader r(b, kMagicSize, where);
  const auto format = r.pod<std::uint32_t>();
  if (format != kCheckpointFormat)
    throw CheckpointError(where + ": checkpoint format " + std::to_string(format) + ", this impactdem reads format " +
                          std::to_string(kCheckpointFormat) + " — written by another version; start afresh");
  if (r.pod<std::uint32_t>() != kByteOrder) r.fail("written on a machine of the other byte order");
  Checkpoint c;
  c.build = r.str();
  c.scene_hash = r.pod<std::uint64_t>();
  c.scene_path = r.str();
  const auto size = r.pod<std::uint64_t>();
  const auto sum = r.pod<std::uint64_t>();
  if (r.pos() + size != b.size()) r.fail("the file is truncated or has trailing bytes");
  if (fnv1a(b.data() + r.pos(), size) != sum) r.fail("checksum mismatch (the file is corrupt)");
  c.box.lx = r.pod<double>();
  c.box.ly = r.pod<double>();
  c.box.height = r.pod<double>();
  c.scheduled_steps = r.pod<std::int64_t>();
  c.counters.step = r.pod<std::int64_t>();
  c.counters.builds = r.pod<std::int64_t>();
  c.counters.sorts = r.pod<std::int64_t>();
  BedState& s = c.state;
  r.array(s.id);
  r.array(s.x);
  r.array(s.v);
  r.array(s.w);
  r.array(s.f);
  r.array(s.t);
  r.array(s.radius);
  r.array(s.mass);
  r.array(s.inertia);
  r.array(s.x_ref);
  r.array(s.floor_spring);
  r.array(s.lid_spring);
  r.array(s.floor_touch);
  r.array(s.lid_touch);
  r.array(c.history.offset);
  r.array(c.history.partner_id);
  r.array(c.history.spring);
  const auto rows = r.pod<std::uint64_t>();
  for (std::uint64_t k = 0; k < rows; ++k) c.record.series_rows.push_back(r.str());
  const auto snaps = r.pod<std::uint64_t>();
  for (std::uint64_t k = 0; k < snaps; ++k) {
    VtkEntry e;
    e.step = r.pod<std::int64_t>();
    e.time = r.pod<double>();
    e.file = r.str();
    c.record.snapshots.push_back(e);
  }
  c.record.energy_reference = r.pod<double>();
  c.record.has_energy_reference = r.pod<std::uint8_t>() != 0;
  const std::size_t n = s.id.size();
  for (const std::size_t m : {s.x.size(), s.v.size(), s.w.size(), s.f.size(), s.t.size(), s.radius.size(),
                              s.mass.size(), s.inertia.size(), s.x_ref.size(), s.floor_spring.size(),
                              s.lid_spring.size(), s.floor_touch.size(), s.lid_touch.size()})
    if (m != n) r.fail("per-particle arrays of different lengths");
  if (c.history.offset.size() != n + 1 || c.history.spring.size() != c.history.partner_id.size())
    r.fail("contact history does not match the particle count");
  for (const Index id : s.id)
    if (id < 0 || static_cast<std::size_t>(id) >= n) r.fail("a particle id is out of range");
  s.update_index_of_id();
  return c;
}

void write_checkpoint(const std::filesystem::path& path, const CheckpointView& c) {
  write_file_atomic(path, [&](std::ostream& out) { encode(out, c); });
}

void write_checkpoint(const std::filesystem::path& path, const Checkpoint& c) { write_checkpoint(path, c.view()); }

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw CheckpointError(path.string() + ": no checkpoint to resume from (cannot open the file)");
  // one copy of the file in memory, read in place
  std::string bytes(static_cast<std::size_t>(in.tellg()), '\0');
  in.seekg(0);
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!in) throw CheckpointError(path.string() + ": cannot read the checkpoint");
  return decode_checkpoint(bytes, path.string());
}

void check_compatible(const Checkpoint& c, const std::filesystem::path& path, std::uint64_t hash,
                      const std::string& scene_path) {
  if (c.build != build_identity())
    throw CheckpointError(path.string() + ": checkpoint written by another build of impactdem:\n  checkpoint: " +
                          c.build + "\n  this build: " + build_identity() +
                          "\nresults would not continue bit for bit; rerun without --resume");
  if (c.scene_hash != hash)
    throw CheckpointError(path.string() + ": checkpoint belongs to another scene (written for '" + c.scene_path +
                          "', resolved-scene hash " + hex(c.scene_hash) + "; this run: '" + scene_path + "', hash " +
                          hex(hash) + "). Resume with the same scene file and --set overrides, or rerun without --resume");
}

}  // namespace impactdem::bed
