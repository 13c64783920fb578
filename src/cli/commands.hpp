#pragma once
// The subcommands of impactdem: each lives in its own file and registers itself on the app.
#include <string>

#include <CLI/CLI.hpp>

namespace impactdem::cli {

// `command_line` is the command line as typed (argv joined by spaces), for
// provenance.json and bench.json: each command that records it keeps a copy.
void add_run_command(CLI::App& app, const std::string& command_line);
void add_contact_command(CLI::App& app);
void add_integrators_command(CLI::App& app);
void add_bench_command(CLI::App& app, const std::string& command_line);
void add_export_lammps_command(CLI::App& app);
void add_sweep_command(CLI::App& app, const std::string& command_line);
void add_fit_command(CLI::App& app);
void add_reproduce_command(CLI::App& app, const std::string& command_line);

// The command line as typed: argv joined by single spaces.
std::string join_command_line(int argc, char** argv);

}  // namespace impactdem::cli
