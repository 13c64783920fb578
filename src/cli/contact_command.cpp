// impactdem contact [-o DIR] [--fast] [--laws a,b]: the single-contact validation suite.
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "validation/contact_suite.hpp"

namespace impactdem::cli {

void add_contact_command(CLI::App& app) {
  auto opt = std::make_shared<ContactSuiteOptions>();
  CLI::App* c = app.add_subcommand(
      "contact", "Single-contact validation suite: closed forms vs ARKODE vs Verlet, error against run time");
  c->add_option("-o,--output", opt->out_dir, "Report directory")->capture_default_str();
  c->add_flag("--fast", opt->fast, "Fewer Δt/tolerance points (for smoke tests)");
  auto laws = std::make_shared<std::string>();
  c->add_option("--laws", *laws,
                "Comma-separated contact laws to validate (default: all of " + contact_model_list() +
                    "); the paper law's report is the output directory itself, each other law's DIR/<law>/");
  c->callback([opt, laws] {
    if (!laws->empty()) {
      opt->laws.clear();
      std::stringstream list(*laws);
      for (std::string name; std::getline(list, name, ',');) {
        const auto m = parse_contact_model(name);
        if (!m) throw CLI::ValidationError("--laws", "unknown law \"" + name + "\"; valid: " + contact_model_list());
        opt->laws.push_back(*m);
      }
    }
    const int rc = run_contact_suite(*opt);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace impactdem::cli
