// impactdem reproduce [--scale quick|paper] -o DIR [--jobs N] [--threads T] [--seeds N]
#include "cli/commands.hpp"
#include "study/reproduce.hpp"

namespace impactdem::cli {

void add_reproduce_command(CLI::App& app, const std::string& command_line) {
  auto o = std::make_shared<ReproduceOptions>();
  auto out = std::make_shared<std::string>("out/reproduce");
  auto inputs = std::make_shared<std::string>();
  auto quiet = std::make_shared<bool>(false);
  CLI::App* c = app.add_subcommand("reproduce", "The whole study end to end: beds, sweeps, Δt study, fits, report");
  c->add_option("--scale", o->scale, "quick (minutes on 2 cores) or paper (the exact scene: hours)")
      ->check(CLI::IsMember({"quick", "paper"}))
      ->capture_default_str();
  c->add_option("-o,--output", *out, "Output directory")->capture_default_str();
  c->add_option("--inputs", *inputs, "Folder with <scale>-mass-speed.toml and <scale>-density.toml");
  c->add_option("--jobs", o->jobs, "Independent runs in parallel")->check(CLI::PositiveNumber);
  c->add_option("--threads", o->threads, "Threads per run (default: cores / jobs)")->check(CLI::NonNegativeNumber);
  c->add_option("--seeds", o->seeds, "Every grid with N derived bed seeds (default: the sweep files' own)")
      ->check(CLI::PositiveNumber);
  c->add_flag("-q,--quiet", *quiet, "No progress lines");
  c->callback([o, out, inputs, quiet, command_line] {
    o->out_dir = *out;
    o->inputs = *inputs;
    o->progress = !*quiet;
    o->command_line = command_line;
    const int rc = reproduce(*o);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace impactdem::cli
