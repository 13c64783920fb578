#include "runs/impact_checkpoint.hpp"

#include <algorithm>

namespace impactdem {
namespace {
using bed::CheckpointError;

// The phase section's field list, in file order. Io is a bed::Writer
// (R = const ImpactProgress) or the bed::Reader (R = ImpactProgress).
template <class Io, class R>
void visit_impact(Io& io, R& r) {
  io.field(r.surface_height);
  io.field(r.start_position);
  io.field(r.start_gap);
  auto& p = r.projectile;
  io.field(p.x);
  io.field(p.v);
  io.field(p.w);
  io.field(p.f);
  io.field(p.t);
  io.field(p.radius);
  io.field(p.mass);
  io.field(p.inertia);
  io.field(p.x_ref);
  io.field(p.candidate_id);  // (candidate_index: from the ids, reattach_projectile)
  io.field(p.spring);
  io.field(p.touching);
  io.field(p.floor_spring);
  io.field(p.floor_touch);
  io.field(r.impact_step);
  io.field(r.max_depth);
  io.field(r.series);
  auto entry = [](Io& io, auto& e) {
    io.field(e.step);
    io.field(e.time);
    io.field(e.file);
  };
  io.list(r.grain_snapshots, entry);
  io.list(r.projectile_snapshots, entry);
  auto sample = [](Io& io, auto& s) { io.field(s); };  // RestSample: four doubles
  io.optional(r.rest.quiet_since, sample);
  io.list(r.rest.recent, sample);
  io.optional(r.rest.verdict, [](Io& io, auto& v) {
    io.field(v.time);
    io.field(v.depth);
    io.field(v.rule);
  });
  io.field(r.energy_reference);  // the energy guard's E₀ and scale: a resumed run guards as if never stopped
  io.optional(r.energy_scale, [](Io& io, auto& x) { io.field(x); });
}

// After the section, only where one is nonzero (a law that keeps ξ_m,
// Walton–Braun): the projectile's ξ_m per candidate and on the floor.
// Absent, they are zero; the other laws' sections have no such part.
template <class Io, class R>
void visit_projectile_plastic_state(Io& io, R& r) {
  io.field(r.projectile.max_overlap);
  io.field(r.projectile.floor_max_overlap);
}

bool has_projectile_plastic_state(const ImpactProgress& r) {
  const bed::Projectile& p = r.projectile;
  return p.floor_max_overlap != 0.0 ||
         std::any_of(p.max_overlap.begin(), p.max_overlap.end(), [](double x) { return x != 0.0; });
}

}  // namespace

std::string encode_impact_progress(const ImpactProgress& r) {
  std::string bytes;
  bed::StringSink sink{bytes};
  bed::Writer<bed::StringSink> w(sink);
  visit_impact(w, r);
  if (has_projectile_plastic_state(r)) visit_projectile_plastic_state(w, r);
  return bytes;
}

ImpactProgress decode_impact_progress(const std::string& bytes, const std::string& where) {
  bed::Reader r(bytes, 0, where + " (impact section)");
  ImpactProgress rec;
  visit_impact(r, rec);
  if (!r.at_end()) visit_projectile_plastic_state(r, rec);
  if (!r.at_end()) r.fail("trailing bytes");
  bed::Projectile& p = rec.projectile;
  if (p.max_overlap.empty()) p.max_overlap.assign(p.candidate_id.size(), 0.0);
  if (p.max_overlap.size() != p.candidate_id.size())
    r.fail("the projectile's largest overlaps do not match its candidates");
  if (p.spring.size() != p.candidate_id.size() || p.touching.size() != p.candidate_id.size())
    r.fail("the projectile's candidate lists have different lengths");
  if (rec.impact_step < 0) r.fail("a negative impact step");
  return rec;
}

void write_impact_checkpoint(const std::filesystem::path& path, const bed::BedEngine& engine,
                             const ImpactCheckpointTag& tag, const ImpactProgress& record) {
  static const std::string build = build_identity(), physics = physics_build_options();
  static const bed::RunRecord no_bed_record;  // (the bed's series and guard reference: not the impact's)
  const bed::ContactHistory history = engine.history();
  const std::string phase = encode_impact_progress(record);
  bed::write_checkpoint(path, bed::CheckpointView{bed::kImpactKind, build, physics, tag.scene_hash, tag.scene_path,
                                                  engine.field().box, tag.scheduled_steps, engine.counters(),
                                                  engine.state(), history, no_bed_record, phase});
}

ImpactCheckpoint read_impact_checkpoint(const std::filesystem::path& path) {
  ImpactCheckpoint c;
  c.grains = bed::read_checkpoint(path);
  if (c.grains.kind != bed::kImpactKind)
    throw CheckpointError(path.string() + ": the checkpoint of a " + c.grains.kind +
                          " run, not of an impact; rerun without --resume");
  c.impact = decode_impact_progress(c.grains.phase, path.string());
  return c;
}

void reattach_projectile(bed::Projectile& p, const bed::BedState& s, const std::filesystem::path& where) {
  p.candidate_index.resize(p.candidate_id.size());
  for (std::size_t c = 0; c < p.candidate_id.size(); ++c) {
    const bed::Index id = p.candidate_id[c];
    if (id < 0 || id >= s.size())
      throw CheckpointError(where.string() + ": the projectile's candidate grain " + std::to_string(id) +
                            " is no grain of the checkpoint");
    p.candidate_index[c] = s.index_of_id[id];
  }
}

}  // namespace impactdem
