// impactdem: a DEM testbed for a sphere striking a granular bed.
#include <exception>
#include <iostream>

#include "cli/commands.hpp"

namespace impactdem::cli {
namespace {
std::string g_command_line;
}
const std::string& command_line() { return g_command_line; }
}  // namespace impactdem::cli

int main(int argc, char** argv) {
  namespace cli = impactdem::cli;
  std::string line;
  for (int i = 0; i < argc; ++i) line += (i ? " " : "") + std::string(argv[i]);
  const_cast<std::string&>(cli::command_line()) = line;

  CLI::App app{"impactdem — DEM of a sphere striking a granular bed (He, Zhang & Zhou 2013)"};
  app.require_subcommand(1);
  cli::add_run_command(app);
  cli::add_contact_command(app);
  cli::add_integrators_command(app);
  cli::add_bench_command(app);
  cli::add_export_lammps_command(app);
  cli::add_sweep_command(app);
  cli::add_fit_command(app);
  cli::add_reproduce_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);  // CLI::RuntimeError(code) from a command: its exit code, no message
  } catch (const std::exception& e) {
    std::cerr << "impactdem: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
