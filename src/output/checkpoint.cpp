#include "output/checkpoint.hpp"
#include "output/fnv1a.hpp"

#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "output/output_dir.hpp"

namespace impactdem::bed {
namespace {

constexpr char kMagic[] = "IMPACTDEM-BED-CHECKPOINT\n";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;
constexpr std::uint32_t kByteOrder = 0x01020304u;

// The payload's three kinds of field, written (Writer) or read (Reader) by
// one visitor, visit_payload, so the field list exists once:
//   field(pod)    the value's bytes
//   field(vector) u64 length, then the elements' bytes
//   field(string) u64 length, then the bytes
//   list(v, each) u64 count, then each element through `each`
//   flag(bool)    one byte, 0 or 1
// Byte sinks of the Writer: the payload is encoded twice — once into a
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
  void field(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    sink_.put(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void field(const std::vector<T>& v) {
    field<std::uint64_t>(v.size());
    sink_.put(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void field(const std::string& s) {
    field<std::uint64_t>(s.size());
    sink_.put(s.data(), s.size());
  }
  template <class E, class F>
  void list(const std::vector<E>& v, F each) {
    field<std::uint64_t>(v.size());
    for (const E& e : v) each(*this, e);
  }
  void flag(bool b) { field<std::uint8_t>(b); }
  void raw(const char* p, std::size_t n) { sink_.put(p, n); }

 private:
  Sink& sink_;
};

class Reader {
 public:
  Reader(const std::string& b, std::size_t pos, std::string where) : b_(b), pos_(pos), where_(std::move(where)) {}
  template <class T>
  T pod() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <class T>
  void field(T& v) {
    v = pod<T>();
  }
  template <class T>
  void field(std::vector<T>& v) {
    const auto n = pod<std::uint64_t>();
    if (n > b_.size()) fail("an array length is corrupt");
    need(n * sizeof(T));
    v.resize(n);
    if (n > 0) std::memcpy(static_cast<void*>(v.data()), b_.data() + pos_, n * sizeof(T));  // (data() may be null)
    pos_ += n * sizeof(T);
  }
  void field(std::string& s) {
    const auto n = pod<std::uint64_t>();
    need(n);
    s = b_.substr(pos_, n);
    pos_ += n;
  }
  template <class E, class F>
  void list(std::vector<E>& v, F each) {
    const auto n = pod<std::uint64_t>();
    for (std::uint64_t k = 0; k < n; ++k) {
      E e{};
      each(*this, e);
      v.push_back(std::move(e));
    }
  }
  void flag(bool& b) { b = pod<std::uint8_t>() != 0; }
  std::size_t pos() const { return pos_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw CheckpointError(where_ + ": not a usable impactdem bed checkpoint: " + what);
  }

 private:
  void need(std::size_t n) const {
    if (n > b_.size() - pos_) fail("the file is truncated");  // (pos_ + n could wrap around)
  }
  const std::string& b_;
  std::size_t pos_;
  std::string where_;
};

// The payload's field list, in file order (format kCheckpointFormat): the
// box, the counters, the per-particle arrays, the contact history, the run
// record. Io is a Writer (C = const CheckpointView) or the Reader (C = Checkpoint).
template <class Io, class C>
void visit_payload(Io& io, C& c) {
  io.field(c.box.lx);
  io.field(c.box.ly);
  io.field(c.box.height);
  io.field(c.scheduled_steps);
  io.field(c.counters.step);
  io.field(c.counters.builds);
  io.field(c.counters.sorts);
  auto& s = c.state;
  io.field(s.id);
  io.field(s.x);
  io.field(s.v);
  io.field(s.w);
  io.field(s.f);
  io.field(s.t);
  io.field(s.radius);
  io.field(s.mass);
  io.field(s.inertia);
  io.field(s.x_ref);
  io.field(s.floor_spring);
  io.field(s.lid_spring);
  io.field(s.floor_touch);
  io.field(s.lid_touch);
  io.field(c.history.offset);
  io.field(c.history.partner_id);
  io.field(c.history.spring);
  io.list(c.record.series_rows, [](Io& io, auto& row) { io.field(row); });
  io.list(c.record.snapshots, [](Io& io, auto& e) {
    io.field(e.step);
    io.field(e.time);
    io.field(e.file);
  });
  io.field(c.record.energy_reference);
  io.flag(c.record.has_energy_reference);
}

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

// Header (with the payload's size and checksum from a first, hashing pass),
// then the payload.
void encode(std::ostream& out, const CheckpointView& c) {
  HashSink payload;
  Writer<HashSink> hashing(payload);
  visit_payload(hashing, c);
  StreamSink sink{out};
  Writer<StreamSink> w(sink);
  w.raw(kMagic, kMagicSize);
  w.field(kCheckpointFormat);
  w.field(kByteOrder);
  w.field(c.build);
  w.field(c.scene_hash);
  w.field(c.scene_path);
  w.field<std::uint64_t>(payload.size);
  w.field(payload.hash);
  visit_payload(w, c);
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
  r.field(c.build);
  r.field(c.scene_hash);
  r.field(c.scene_path);
  const auto size = r.pod<std::uint64_t>();
  const auto sum = r.pod<std::uint64_t>();
  if (r.pos() + size != b.size()) r.fail("the file is truncated or has trailing bytes");
  if (fnv1a(b.data() + r.pos(), size) != sum) r.fail("checksum mismatch (the file is corrupt)");
  visit_payload(r, c);
  BedState& s = c.state;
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
