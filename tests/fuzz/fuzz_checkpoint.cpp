// Fuzz target: the checkpoint decoder (decode_checkpoint) and, for an
// impact checkpoint, its phase section (decode_impact_progress). Input byte
// 0 chooses what the rest is: even — a whole file (header and all); odd — a
// payload, wrapped here in a valid header with its true checksum (kind
// "bed" for 1 mod 4, "impact" for 3 mod 4), so that the fuzzer reaches the
// payload parser past the checksum. A damaged checkpoint must end in a
// CheckpointError; one that decodes is resumed and stepped (resume_and_step).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

#include "checkpoint/checkpoint.hpp"
#include "engine/bed_engine.hpp"
#include "provenance/fnv1a.hpp"
#include "runs/impact_checkpoint.hpp"

namespace {
template <class T>
void put(std::string& s, const T& v) {
  s.append(reinterpret_cast<const char*>(&v), sizeof v);
}
void put_str(std::string& s, const std::string& v) {
  put<std::uint64_t>(s, v.size());
  s += v;
}
// What a resume does with a checkpoint that decoded: the engine built on
// its state, BedEngine::resume (the list rebuilt from x_ref, the history
// reattached), for an impact the projectile reattached to its candidate
// grains, then two steps. Every value it reads was checked by the decoder;
// an engine refusal (a box too small for the cutoff, an overlap past the
// guard) is an EngineError or std::runtime_error naming why, never a crash.
// Boxes of more than 10⁵ cells per layer are left out: a valid checkpoint of
// such a box allocates its grid, which is no finding (the harness's memory).
void resume_and_step(impactdem::bed::Checkpoint& c, std::optional<impactdem::ImpactProgress>& impact) {
  using namespace impactdem;
  using namespace impactdem::bed;
  EngineConfig config;
  config.field.box = c.box;
  const double cutoff = 2.0 * config.max_radius + config.skin;
  if (!(c.box.lx / cutoff * (c.box.ly / cutoff) <= 1e5)) return;
  try {
    BedEngine engine(std::move(c.state), config);
    engine.resume(c.history, c.counters);
    if (impact) {
      reattach_projectile(impact->projectile, engine.state(), "fuzz.bin");
      engine.set_projectile(&impact->projectile);
    }
    engine.advance(2);
  } catch (const CheckpointError&) {
  } catch (const std::runtime_error&) {  // EngineError and the grid's refusals
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::string bytes;
  const std::string rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  if (data[0] % 2 == 0) {
    bytes = rest;
  } else {  // the layout of docs/bed.md / checkpoint.hpp
    bytes = "IMPACTDEM-BED-CHECKPOINT\n";
    put<std::uint32_t>(bytes, impactdem::bed::kCheckpointFormat);
    put<std::uint32_t>(bytes, 0x01020304u);
    put_str(bytes, data[0] % 4 == 1 ? impactdem::bed::kBedKind : impactdem::bed::kImpactKind);
    put_str(bytes, "fuzz build");
    put_str(bytes, "fuzz options");
    put<std::uint64_t>(bytes, 0);
    put_str(bytes, "fuzz.toml");
    put<std::uint64_t>(bytes, rest.size());
    put<std::uint64_t>(bytes, impactdem::fnv1a(rest.data(), rest.size()));
    bytes += rest;
  }
  try {
    impactdem::bed::Checkpoint c = impactdem::bed::decode_checkpoint(bytes, "fuzz.bin");
    std::optional<impactdem::ImpactProgress> impact;
    if (c.kind == impactdem::bed::kImpactKind) impact = impactdem::decode_impact_progress(c.phase, "fuzz.bin");
    resume_and_step(c, impact);
  } catch (const impactdem::bed::CheckpointError&) {
  }
  return 0;
}
