// impactdem run SCENE.toml -o DIR [--set section.key=value]... [--threads N] [--resume [--resume-any-build] | --force]
#include <iostream>

#include "runs/bed_run.hpp"
#include "cli/commands.hpp"
#include "runs/explicit_run.hpp"
#include "runs/output_claim.hpp"
#include "runs/run_options.hpp"
#include "scene/scene.hpp"

namespace impactdem::cli {

void add_run_command(CLI::App& app, const std::string& command_line) {
  struct Args {
    std::string scene;
    std::string out;
    std::vector<std::string> sets;
    int threads = 0;
    bool resume = false;
    bool resume_any_build = false;
    bool force = false;
    bool quiet = false;
    std::string pair_kernel = "auto";
  };
  auto args = std::make_shared<Args>();
  CLI::App* run = app.add_subcommand("run", "Run a scene (explicit particles or a granular bed)");
  run->add_option("scene", args->scene, "Scene TOML file")->required()->check(CLI::ExistingFile);
  run->add_option("-o,--output", args->out, "Output directory")->required();
  run->add_option("--set", args->sets, "Override a scene value: section.key=value (TOML syntax)");
  run->add_option("--threads", args->threads, "OpenMP threads (default: all cores)")->check(CLI::NonNegativeNumber);
  run->add_flag("--resume", args->resume,
                "Resume from the output directory's last checkpoint (an impact: DIR/checkpoint.bin if there is "
                "one, else the impact starts afresh; its bed: DIR/bed)");
  run->add_flag("--resume-any-build", args->resume_any_build,
                "With --resume: accept a checkpoint of a build with other physics-relevant options "
                "(docs/reliability.md), with a warning")
      ->needs("--resume");
  run->add_flag("--force", args->force,
                "Replace the files of an earlier run in the output directory (they are removed first; an impact "
                "keeps DIR/bed when it is this scene's finished bed)")
      ->excludes("--resume");
  run->add_flag("-q,--quiet", args->quiet, "No progress lines");
  run->add_option("--pair-kernel", args->pair_kernel,
                  "Bed pair kernel: auto (IMPACTDEM_PAIR_KERNEL, else the widest this CPU has), scalar, base, "
                  "avx2, avx512; every kernel gives the same bits")
      ->check(CLI::IsMember({"auto", "scalar", "base", "avx2", "avx512"}))
      ->capture_default_str();
  run->callback([args, command_line] {
    // The scene is validated before the output directory exists: bad input
    // leaves nothing behind.
    const Scene scene = load_scene(args->scene, args->sets);
    RunOptions opt;
    opt.out_dir = args->out;
    opt.threads = args->threads;
    opt.resume = args->resume;
    opt.resume_any_build = args->resume_any_build;
    opt.replace = args->force;
    opt.progress = !args->quiet;
    opt.pair_kernel = args->pair_kernel;
    opt.command_line = command_line;
    claim_output_dir(scene, opt);  // another run's files in DIR: refused unless --resume or --force
    const int rc = scene.is_explicit() ? run_explicit_scene(scene, opt) : run_bed_scene(scene, opt);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace impactdem::cli
