// impactdem sweep SWEEP.toml -o DIR [--jobs N] [--threads T] [--list] [--case ID] [--seeds N] [--resume-any-build]
#include <iostream>

#include "cli/commands.hpp"
#include "study/sweep_runner.hpp"
#include "study/sweep_worker.hpp"

namespace impactdem::cli {

void add_sweep_command(CLI::App& app, const std::string& command_line) {
  struct Args {
    std::string file, out, case_id, bed_id;
    int jobs = 1, threads = 0, seeds = 0;
    long lock_timeout = 24 * 3600;
    bool list = false, quiet = false, resume_any_build = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand("sweep", "Mass × speed grids and grain-density series, one settled bed per density");
  c->add_option("sweep", a->file, "Sweep TOML file")->required()->check(CLI::ExistingFile);
  c->add_option("-o,--output", a->out, "Sweep directory (beds/, runs/, logs/)");
  c->add_option("--jobs", a->jobs, "Independent runs in parallel (child processes)")->check(CLI::PositiveNumber);
  c->add_option("--threads", a->threads, "Threads per run (default: cores / jobs)")->check(CLI::NonNegativeNumber);
  c->add_flag("--list", a->list, "Print the case ids, one per line, and exit");
  c->add_option("--case", a->case_id, "Run one case (preparing or waiting for its bed): for job arrays");
  c->add_option("--bed", a->bed_id, "Prepare one bed only");
  c->add_option("--seeds", a->seeds, "Every grid with N derived bed seeds (s + k, k < N) instead of its own")
      ->check(CLI::PositiveNumber);
  c->add_flag("-q,--quiet", a->quiet, "No progress lines");
  c->add_flag("--resume-any-build", a->resume_any_build,
              "Resume killed beds and cases also from checkpoints of a build with other physics-relevant options "
              "(docs/reliability.md); with a warning");
  c->add_option("--lock-timeout", a->lock_timeout,
                "Seconds to wait for a bed or case another process holds before giving up (default: a day)")
      ->check(CLI::NonNegativeNumber);
  c->callback([a, command_line] {
    if (!a->bed_id.empty() || !a->case_id.empty()) tie_to_sweep_parent();  // a --jobs worker dies with its parent
    const SweepSpec spec = load_sweep(a->file, a->seeds);
    if (a->list) {
      for (const auto& k : spec.cases) std::cout << k.id << "\n";
      return;
    }
    if (a->out.empty()) throw CLI::RequiredError("-o,--output");
    SweepOptions o;
    o.out_dir = a->out;
    o.jobs = a->jobs;
    o.threads = a->threads;
    o.progress = !a->quiet;
    o.command_line = command_line;
    o.lock_timeout = std::chrono::seconds(a->lock_timeout);
    o.resume_any_build = a->resume_any_build;
    int rc = 0;
    try {
      if (!a->bed_id.empty()) ensure_bed(spec, a->bed_id, o);
      else if (!a->case_id.empty()) rc = run_sweep_case(spec, a->case_id, o);
      else rc = run_sweep(spec, o);
    } catch (const StoppedBySignal& e) {
      std::cerr << "sweep: " << e.what() << "\n";
      rc = e.exit_code;
    }
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace impactdem::cli
