// impactdem bench --grains N --steps S --threads T -o DIR
// Times the bed engine on a dense settled bed and writes the same bed for
// the LAMMPS peer benchmark (src/bench/bench.hpp, docs/performance.md,
// "The bench").
#include "bench/bench.hpp"
#include "cli/commands.hpp"

namespace impactdem::cli {

void add_bench_command(CLI::App& app, const std::string& command_line) {
  auto o = std::make_shared<bed::BenchOptions>();
  auto out = std::make_shared<std::string>();
  auto bed_file = std::make_shared<std::string>();
  auto scene = std::make_shared<std::string>(bed::default_bench_scene().string());
  auto quiet = std::make_shared<bool>(false);
  CLI::App* b = app.add_subcommand("bench", "Time the bed engine on a dense settled bed (and write it for LAMMPS)");
  b->add_option("--scene", *scene, "Scene whose grain, contact law, gravity, time step and box the bench bed takes")
      ->check(CLI::ExistingFile)->capture_default_str();
  b->add_option("--grains", o->grains, "Grains in the bed (k x --tile grains: k stacked copies of the tile)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  b->add_option("--steps", o->steps, "Timed steps after settling")->check(CLI::PositiveNumber)->capture_default_str();
  b->add_option("--threads", o->threads, "OpenMP threads (default: all cores)")->check(CLI::NonNegativeNumber);
  b->add_option("-o,--output", *out, "Output directory (bench.json, bed.lammps.data, the cached bed)")->required();
  b->add_option("--warmup", o->warmup, "Untimed steps before timing (as peer-bench.sh)")->capture_default_str();
  b->add_option("--repeats", o->repeats, "Timed repeats; the median is reported")->check(CLI::PositiveNumber)
      ->capture_default_str();
  b->add_option("--fill", o->fill, "Packing fraction at full radius in the growth (lid) box")
      ->check(CLI::Range(0.05, 0.64))->capture_default_str();
  b->add_option("--prep-growth", o->prep_growth, "Growth steps when preparing the bed")->capture_default_str();
  b->add_option("--prep-settle", o->prep_settle, "Settling steps when preparing the bed")->capture_default_str();
  b->add_option("--seed", o->seed, "Seed of the bed")->capture_default_str();
  b->add_option("--tile", o->tile, "Beds of k x this many grains (k >= 2) are k stacked copies of a settled tile "
                                   "(0: grow every bed whole)")->check(CLI::NonNegativeNumber)->capture_default_str();
  b->add_option("--relax", o->relax, "Relaxation steps of a stacked bed (closing, then damped)")->check(CLI::NonNegativeNumber)->capture_default_str();
  b->add_option("--stack-quantile", o->stack_quantile,
                "Tile grains above this quantile of height are its crust: the stack's cap is made of them")
      ->check(CLI::Range(0.5, 1.0))->capture_default_str();
  b->add_option("--stack-close", o->stack_close,
                "Of the relaxation steps of a stacked bed, the first that drive its copies together")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  b->add_option("--relax-damping", o->relax_damping,
                "Time constant [s] of the drag that relaxes a stacked bed")
      ->check(CLI::PositiveNumber)->capture_default_str();
  b->add_option("--skin", o->skin, "Verlet-list skin [m] (default: the scene's)")->check(CLI::PositiveNumber);
  b->add_option("--pair-kernel", o->pair_kernel,
                "Pair kernel: auto (IMPACTDEM_PAIR_KERNEL, else the widest this CPU has), scalar, base, avx2, avx512")
      ->check(CLI::IsMember({"auto", "scalar", "base", "avx2", "avx512"}))->capture_default_str();
  b->add_option("--sort-every", o->sort_every, "Spatial sort every k-th list build (0 = never)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  b->add_option("--bed", *bed_file, "Use this settled bed (a run's checkpoint.bin) instead of preparing one")
      ->check(CLI::ExistingFile);
  b->add_flag("-q,--quiet", *quiet, "No progress lines");
  b->callback([o, out, bed_file, scene, quiet, command_line] {
    o->out_dir = *out;
    o->scene = *scene;
    o->bed_file = *bed_file;
    o->progress = !*quiet;
    const int rc = bed::run_bench(*o, command_line);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace impactdem::cli
