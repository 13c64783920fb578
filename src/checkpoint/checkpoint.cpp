#include "checkpoint/checkpoint.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "provenance/fnv1a.hpp"
#include "io/output_dir.hpp"

namespace impactdem::bed {
namespace {

constexpr char kMagic[] = "IMPACTDEM-BED-CHECKPOINT\n";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;
constexpr std::uint32_t kByteOrder = 0x01020304u;

// The payload's field list, in file order (format kCheckpointFormat): the
// box, the counters, the per-particle arrays, the contact history, the run
// record, the phase section (opaque here: its own codec decodes it). Io is
// a Writer (C = const CheckpointView) or the Reader (C = Checkpoint).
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
  io.field(c.phase);
}

// After the payload, only for a law that keeps a plastic state per contact
// (ξ_m, physics/contact_laws.hpp; Walton–Braun): the history's ξ_m beside
// its springs and the walls' ξ_m per particle. Absent for every other law,
// so their checkpoints are the bytes of format 2 without it; a reader takes
// it when the payload goes on after the phase section.
template <class Io, class C>
void visit_plastic_state(Io& io, C& c) {
  io.field(c.history.max_overlap);
  io.field(c.state.floor_max_overlap);
  io.field(c.state.lid_max_overlap);
}

template <class C>
bool has_plastic_state(const C& c) { return !c.state.floor_max_overlap.empty(); }

std::string hex(std::uint64_t v) {
  std::ostringstream s;
  s << std::hex << v;
  return s.str();
}

// Header (with the payload's size and checksum from a first, hashing pass),
// then the payload.
void encode(std::ostream& out, const CheckpointView& c) {
  HashSink payload;
  Writer<HashSink> hashing(payload);
  visit_payload(hashing, c);
  if (has_plastic_state(c)) visit_plastic_state(hashing, c);
  StreamSink sink{out};
  Writer<StreamSink> w(sink);
  w.raw(kMagic, kMagicSize);
  w.field(kCheckpointFormat);
  w.field(kByteOrder);
  w.field(c.kind);
  w.field(c.build);
  w.field(c.physics);
  w.field(c.scene_hash);
  w.field(c.scene_path);
  w.field<std::uint64_t>(payload.size);
  w.field(payload.hash);
  visit_payload(w, c);
  if (has_plastic_state(c)) visit_plastic_state(w, c);
}

// Ids are a permutation of 0…n−1 (the engine indexes by id), and the
// history is a CSR table by owner id — offsets from 0, non-decreasing, ending
// at its size — whose partners are ids: what NeighborList::restore indexes
// without further checks.
void check_ids_and_history(const Checkpoint& c, const Reader& r) {
  const std::size_t n = c.state.id.size();
  std::vector<char> seen(n, 0);
  for (const Index id : c.state.id) {
    if (id < 0 || static_cast<std::size_t>(id) >= n) r.fail("a particle id is out of range");
    if (seen[static_cast<std::size_t>(id)]++) r.fail("a particle id appears twice");
  }
  const std::vector<Index>& off = c.history.offset;
  if (off.front() != 0 || static_cast<std::size_t>(off.back()) != c.history.partner_id.size())
    r.fail("the contact history's offsets do not span it");
  for (std::size_t i = 0; i < n; ++i)
    if (off[i + 1] < off[i]) r.fail("the contact history's offsets decrease");
  for (const Index p : c.history.partner_id)
    if (p < 0 || static_cast<std::size_t>(p) >= n) r.fail("a contact partner id is out of range");
}

// Every value the engine divides by or bins with is finite, and the box, the
// radii, masses and inertias are positive (a NaN height would have no cell).
void check_values(const Checkpoint& c, const Reader& r) {
  const BedState& s = c.state;
  auto finite = [](const std::vector<Vec3>& v) {
    return std::all_of(v.begin(), v.end(), [](const Vec3& e) { return e.allFinite(); });
  };
  auto positive = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double e) { return std::isfinite(e) && e > 0.0; });
  };
  if (!(std::isfinite(c.box.lx) && c.box.lx > 0 && std::isfinite(c.box.ly) && c.box.ly > 0 &&
        std::isfinite(c.box.height) && c.box.height > 0))
    r.fail("the box is not a positive finite size");
  if (c.counters.step < 0 || c.counters.builds < 0 || c.counters.sorts < 0 || c.scheduled_steps < 0)
    r.fail("a step counter is negative");
  if (!finite(s.x) || !finite(s.v) || !finite(s.w) || !finite(s.f) || !finite(s.t) || !finite(s.x_ref) ||
      !finite(s.floor_spring) || !finite(s.lid_spring) || !finite(c.history.spring))
    r.fail("a position, velocity, force or spring is not finite");
  if (!positive(s.radius) || !positive(s.mass) || !positive(s.inertia))
    r.fail("a radius, mass or inertia is not a positive finite number");
}

// The payload's arrays agree with each other (a checksum cannot tell a
// well-formed file of another writer from ours).
void check_consistent(Checkpoint& c, const Reader& r) {
  BedState& s = c.state;
  const std::size_t n = s.id.size();
  for (const std::size_t m : {s.x.size(), s.v.size(), s.w.size(), s.f.size(), s.t.size(), s.radius.size(),
                              s.mass.size(), s.inertia.size(), s.x_ref.size(), s.floor_spring.size(),
                              s.lid_spring.size(), s.floor_touch.size(), s.lid_touch.size()})
    if (m != n) r.fail("per-particle arrays of different lengths");
  if (c.history.offset.size() != n + 1 || c.history.spring.size() != c.history.partner_id.size())
    r.fail("contact history does not match the particle count");
  if (has_plastic_state(c) &&
      (c.history.max_overlap.size() != c.history.partner_id.size() || s.floor_max_overlap.size() != n ||
       s.lid_max_overlap.size() != n))
    r.fail("the contacts' plastic state does not match the history or the particle count");
  auto non_negative = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double e) { return std::isfinite(e) && e >= 0.0; });
  };
  if (!non_negative(c.history.max_overlap) || !non_negative(s.floor_max_overlap) || !non_negative(s.lid_max_overlap))
    r.fail("a contact's largest overlap is negative or not finite");
  check_ids_and_history(c, r);
  check_values(c, r);
  if (c.kind != kBedKind && c.kind != kImpactKind) r.fail("unknown kind '" + c.kind + "'");
  if ((c.kind == kImpactKind) == c.phase.empty()) r.fail("the phase section does not match the kind");
}

}  // namespace

std::uint64_t scene_hash(const std::string& resolved_toml) {
  return fnv1a(resolved_toml.data(), resolved_toml.size());
}

CheckpointView Checkpoint::view() const {
  return {kind, build, physics, scene_hash, scene_path, box, scheduled_steps, counters, state, history, record, phase};
}

std::string encode_checkpoint(const Checkpoint& c) {
  std::ostringstream out;
  encode(out, c.view());
  return out.str();
}

Checkpoint decode_checkpoint(const std::string& b, const std::string& where) {
  if (b.size() < kMagicSize || b.compare(0, kMagicSize, kMagic) != 0)
    throw CheckpointError(where + ": not an impactdem checkpoint (bad magic)");
  Reader r(b, kMagicSize, where);
  const auto format = r.pod<std::uint32_t>();
  if (format != kCheckpointFormat)
    throw CheckpointError(where + ": checkpoint format " + std::to_string(format) + ", this impactdem reads format " +
                          std::to_string(kCheckpointFormat) +
                          " only — written by another version of impactdem; it cannot be resumed (rerun without "
                          "--resume, or remove the file)");
  if (r.pod<std::uint32_t>() != kByteOrder) r.fail("written on a machine of the other byte order");
  Checkpoint c;
  r.field(c.kind);
  r.field(c.build);
  r.field(c.physics);
  r.field(c.scene_hash);
  r.field(c.scene_path);
  const auto size = r.pod<std::uint64_t>();
  const auto sum = r.pod<std::uint64_t>();
  if (size != b.size() - r.pos()) r.fail("the file is truncated or has trailing bytes");
  if (fnv1a(b.data() + r.pos(), size) != sum) r.fail("checksum mismatch (the file is corrupt)");
  visit_payload(r, c);
  if (!r.at_end()) visit_plastic_state(r, c);
  if (!r.at_end()) r.fail("the payload has trailing bytes");
  check_consistent(c, r);
  c.state.update_index_of_id();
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

// The refusals, in the order a user can act on them: the kind (another
// run's file), the scene, then the build's floating-point model.
BuildMatch check_compatible(const Checkpoint& c, const std::filesystem::path& path, const ResumeRequest& want) {
  if (c.kind != want.kind)
    throw CheckpointError(path.string() + ": this is the checkpoint of " + (c.kind == kBedKind ? "a bed" : "an impact") +
                          " run, not of " + (want.kind == kBedKind ? "a bed" : "an impact") +
                          " run; resume with the command that wrote it, or rerun without --resume");
  if (c.scene_hash != want.scene_hash)
    throw CheckpointError(path.string() + ": checkpoint belongs to another scene (written for '" + c.scene_path +
                          "', resolved-scene hash " + hex(c.scene_hash) + "; this run: '" + want.scene_path +
                          "', hash " + hex(want.scene_hash) +
                          "). Resume with the same scene file and --set overrides, or rerun without --resume");
  BuildMatch m{c.build == build_identity(), c.physics == physics_build_options(), c.build, build_identity(),
               c.physics, physics_build_options()};
  if (!m.same_physics && !want.any_build)
    throw CheckpointError(path.string() + ": checkpoint written by a build with other physics-relevant options "
                          "(docs/reliability.md):\n  checkpoint: " + c.physics + "\n  this build: " + m.this_physics +
                          "\n  (checkpoint build: " + c.build + ")\nthe run would not continue as it began; rebuild "
                          "with the same options, rerun without --resume, or pass --resume-any-build to resume anyway");
  return m;
}

std::string other_build_warning(const BuildMatch& m, const std::filesystem::path& path) {
  if (m.same_build && m.same_physics) return "";
  std::string w = "impactdem: warning: " + path.string() + " was written by another build:\n  checkpoint: " +
                  m.checkpoint_build + "\n  this build: " + m.this_build + "\n";
  if (!m.same_physics)
    w += "  with other physics-relevant options (--resume-any-build):\n  checkpoint: " + m.checkpoint_physics +
         "\n  this build: " + m.this_physics + "\n";
  return w + "impactdem: resuming anyway; bitwise identity to an uninterrupted run is not promised (noted in "
             "provenance.json)\n";
}

nlohmann::json other_build_note(const BuildMatch& m) {
  if (m.same_build && m.same_physics) return nullptr;
  nlohmann::json j = {{"checkpoint_build", m.checkpoint_build},
                      {"this_build", m.this_build},
                      {"same_physics_options", m.same_physics},
                      {"note", "bitwise identity to an uninterrupted run is not promised"}};
  if (!m.same_physics) {
    j["checkpoint_physics_options"] = m.checkpoint_physics;
    j["this_physics_options"] = m.this_physics;
  }
  return j;
}

}  // namespace impactdem::bed
