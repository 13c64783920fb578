// impactdem integrators [-o DIR] [--fast] [--schemes a,b,…] [--cases …] [--laws …]:
// the integrator comparison (docs/integrators.md).
#include "cli/commands.hpp"
#include "integrators/integrator_study.hpp"

namespace impactdem::cli {

void add_integrators_command(CLI::App& app) {
  auto opt = std::make_shared<IntegratorStudyOptions>();
  CLI::App* c = app.add_subcommand(
      "integrators", "Integrator comparison: every scheme over a Δt ladder, work–precision diagrams, stability limits");
  c->add_option("-o,--output", opt->out_dir, "Report directory")->capture_default_str();
  c->add_flag("--fast", opt->fast, "Shorter Δt and tolerance ladders");
  c->add_option("--schemes", opt->schemes, "Comma-separated schemes (default: all)")->delimiter(',');
  c->add_option("--cases", opt->cases, "Comma-separated cases (default: all)")->delimiter(',');
  c->add_option("--laws", opt->laws,
                "Comma-separated contact laws: paper (into -o), spring_dashpot, hertz_mindlin, walton_braun "
                "(each into DIR/<law>/; default: paper)")
      ->delimiter(',');
  c->callback([opt] {
    const int rc = run_integrator_study(*opt);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace impactdem::cli
