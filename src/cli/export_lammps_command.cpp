// impactdem export-lammps RUN_DIR -o FILE
// A settled bed (RUN_DIR/checkpoint.bin of a bed run) as a LAMMPS data file
// (atom_style sphere, SI units; format in src/io/lammps_export.hpp).
#include <cmath>
#include <iostream>
#include <numbers>

#include "checkpoint/checkpoint.hpp"
#include "io/lammps_export.hpp"
#include "cli/commands.hpp"
#include "io/output_dir.hpp"
#include "physics/sphere.hpp"

namespace impactdem::cli {

void add_export_lammps_command(CLI::App& app) {
  struct Args {
    std::string run_dir;
    std::string out;
    bool any_step = false;
  };
  auto a = std::make_shared<Args>();
  CLI::App* c = app.add_subcommand("export-lammps", "Write a settled bed as a LAMMPS data file (atom_style sphere, SI)");
  c->add_option("run_dir", a->run_dir, "Output directory of a bed run")->required()->check(CLI::ExistingDirectory);
  c->add_option("-o,--output", a->out, "LAMMPS data file to write")->required();
  c->add_flag("--any-step", a->any_step, "Export the last checkpoint even if the run has not finished");
  c->callback([a] {
    const std::filesystem::path ck = std::filesystem::path(a->run_dir) / "checkpoint.bin";
    const bed::Checkpoint b = bed::read_checkpoint(ck);
    if (b.counters.step != b.scheduled_steps && !a->any_step)
      throw std::runtime_error(ck.string() + ": the run stopped at step " + std::to_string(b.counters.step) + " of " +
                               std::to_string(b.scheduled_steps) +
                               ", so the bed is not settled; finish it with `impactdem run ... --resume` or pass --any-step");
    if (b.state.size() == 0) throw std::runtime_error(ck.string() + ": the bed has no grains");
    // ρ = m / ((4/3) π R³), from the first grain (monodisperse beds)
    const double r = b.state.radius[0];
    const double density = b.state.mass[0] / sphere_volume(r);
    const std::filesystem::path out(a->out);
    if (out.has_parent_path()) std::filesystem::create_directories(out.parent_path());
    write_file_atomic(out, bed::lammps_data(b.state, b.box, density,
                                            "impactdem bed from " + a->run_dir + " (step " +
                                                std::to_string(b.counters.step) + ", " + b.scene_path + ")"));
    std::cout << "wrote " << out.string() << ": " << b.state.size() << " grains, box " << b.box.lx << " x "
              << b.box.ly << " m\n";
  });
}

}  // namespace impactdem::cli
