// impactdem contact [-o DIR] [--fast]: the single-contact validation suite.
#include "cli/commands.hpp"
#include "validation/contact_suite.hpp"

namespace impactdem::cli {

void add_contact_command(CLI::App& app) {
  auto opt = std::make_shared<ContactSuiteOptions>();
  CLI::App* c = app.add_subcommand(
      "contact", "Single-contact validation suite: closed forms vs ARKODE vs Verlet, error against run time");
  c->add_option("-o,--output", opt->out_dir, "Report directory")->capture_default_str();
  c->add_flag("--fast", opt->fast, "Fewer Δt/tolerance points (for smoke tests)");
  c->callback([opt] {
    const int rc = run_contact_suite(*opt);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace impactdem::cli
