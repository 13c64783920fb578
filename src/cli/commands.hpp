#pragma once
// Each subcommand lives in its own file and registers itself on the app.
#include <CLI/CLI.hpp>

namespace impactdem::cli {

void add_run_command(CLI::App& app);
void add_contact_command(CLI::App& app);
void add_integrators_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_export_lammps_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_fit_command(CLI::App& app);
void add_reproduce_command(CLI::App& app);

// The command line as typed, for provenance.json.
const std::string& command_line();

}  // namespace impactdem::cli
