#pragma once
// `impactdem bench`: the engine's speed on a dense settled bed, in a form
// the peer benchmark (/work/shared/bench/peer-bench.sh, LAMMPS
// gran/hooke/history) runs on the very same bed:
//   1. prepare (or reuse) a dense settled bed of N grains, r = 1 mm,
//      ρ = 200 kg/m³, the paper's contact law, Δt = 5 µs, 7.5 × 7.5 cm
//      periodic box: the SPEC protocol (growth with the lid, settling) in a
//      lid box of height N V_grain/(φ_fill Lx Ly) — φ_fill = 0.5 by default,
//      below the jamming of the growing packing, so the bed pours and packs
//      (≈ 5.2 contacts per grain) instead of bursting when the lid goes
//      (docs/bed.md); `--bed` takes a run's settled checkpoint instead;
//   2. write it as bed.lammps.data;
//   3. start from those positions at rest with no contact history (what
//      LAMMPS starts from), run the same untimed warm-up (500 steps), then
//      time S steps, `repeats` times; report the median.
#include <cstdint>
#include <filesystem>
#include <string>

namespace impactdem::bed {

struct BenchOptions {
  std::int64_t grains = 20736;
  std::int64_t steps = 2000;
  int threads = 0;                     // 0 = all cores
  std::filesystem::path out_dir;
  std::int64_t warmup = 500;           // as peer-bench.sh
  int repeats = 3;
  double fill = 0.5;                   // packing fraction at full radius in the lid box
  std::int64_t prep_growth = 5000;
  std::int64_t prep_settle = 30000;
  std::uint64_t seed = 1;
  double skin = 0.2e-3;                // as in.peer.lmp (neighbor 0.0002 bin)
  int sort_every = 1;
  std::filesystem::path bed_file;      // reuse this settled bed (a run's checkpoint.bin) instead
  bool progress = true;
};

int run_bench(const BenchOptions& options, const std::string& command_line);

}  // namespace impactdem::bed
