// impactdem export-lammps RUN_DIR -o FILE [--scene IMPACT.toml [--set k=v]… [--deck IN.lmp [--dump-every N]]]
// A settled bed (RUN_DIR/checkpoint.bin of a bed run) as a LAMMPS data file
// (atom_style sphere, SI units; format in src/io/lammps_export.hpp); with
// --scene the start of that scene's impact on it, and with --deck the LAMMPS
// input that runs the impact with the same law (src/io/lammps_deck.hpp).
#include <cmath>
#include <iostream>
#include <numbers>

#include "checkpoint/checkpoint.hpp"
#include "io/lammps_deck.hpp"
#include "io/lammps_export.hpp"
#include "runs/impact_run.hpp"
#include "scene/scene.hpp"
#include "cli/commands.hpp"
#include "io/output_dir.hpp"
#include "physics/sphere.hpp"

namespace impactdem::cli {

namespace {

struct ExportArgs {
  std::string run_dir, out, scene, deck;
  std::vector<std::string> sets;
  bool any_step = false;
  std::int64_t dump_every = 200;
};

// The bed alone: RUN_DIR/checkpoint.bin of a bed run.
void export_bed(const ExportArgs& a) {
  const std::filesystem::path ck = std::filesystem::path(a.run_dir) / "checkpoint.bin";
  const bed::Checkpoint b = bed::read_checkpoint(ck);
  if (b.counters.step != b.scheduled_steps && !a.any_step)
    throw std::runtime_error(ck.string() + ": the run stopped at step " + std::to_string(b.counters.step) + " of " +
                             std::to_string(b.scheduled_steps) +
                             ", so the bed is not settled; finish it with `impactdem run ... --resume` or pass --any-step");
  if (b.state.size() == 0) throw std::runtime_error(ck.string() + ": the bed has no grains");
  // ρ = m / ((4/3) π R³), from the first grain (monodisperse beds)
  const double density = b.state.mass[0] / sphere_volume(b.state.radius[0]);
  write_file_atomic(a.out, bed::lammps_data(b.state, b.box, density,
                                            "impactdem bed from " + a.run_dir + " (step " +
                                                std::to_string(b.counters.step) + ", " + b.scene_path + ")"));
  std::cout << "wrote " << a.out << ": " << b.state.size() << " grains, box " << b.box.lx << " x " << b.box.ly
            << " m\n";
}

// The start of the scene's impact on the bed of RUN_DIR: grains and the
// placed projectile (type 2), and with --deck the LAMMPS input that runs it.
void export_impact_start(const ExportArgs& a) {
  const Scene scene = load_scene(a.scene, a.sets);
  const ImpactStart start = impact_start(scene, a.run_dir);
  const double density = scene.bed->density;
  write_file_atomic(a.out, bed::lammps_data(start.grains, start.box, density,
                                            "impactdem impact start of " + a.scene + " on " + a.run_dir,
                                            &start.projectile, scene.projectile->density));
  std::cout << "wrote " << a.out << ": " << start.grains.size() << " grains and the projectile\n";
  if (a.deck.empty()) return;
  LammpsDeckInputs in;
  const std::filesystem::path data(a.out), deck(a.deck);
  in.data_file = data.parent_path() == deck.parent_path() ? data.filename().string() : std::filesystem::absolute(data).string();
  in.grain_mass = start.grains.mass[0];
  in.projectile_mass = start.projectile.mass;
  in.projectile_id = start.grains.size() + 1;
  in.steps = scene.impact.steps;
  in.dump_every = a.dump_every;
  write_file_atomic(deck, lammps_impact_deck(scene, in));
  std::cout << "wrote " << a.deck << ": lmp -in " << deck.filename().string() << " (run where it is)\n";
}

}  // namespace

void add_export_lammps_command(CLI::App& app) {
  auto a = std::make_shared<ExportArgs>();
  CLI::App* c = app.add_subcommand("export-lammps", "Write a settled bed (and an impact's start) as a LAMMPS data file "
                                                    "(atom_style sphere, SI), and the LAMMPS input that runs the impact");
  c->add_option("run_dir", a->run_dir, "Output directory of a bed run")->required()->check(CLI::ExistingDirectory);
  c->add_option("-o,--output", a->out, "LAMMPS data file to write")->required();
  c->add_flag("--any-step", a->any_step, "Export the last checkpoint even if the run has not finished");
  c->add_option("--scene", a->scene,
                "An impact scene: write the start of its impact on this bed (the projectile placed as the impact "
                "places it, atom type 2)")
      ->check(CLI::ExistingFile);
  c->add_option("--set", a->sets, "Override a value of --scene: section.key=value (TOML syntax)")->needs("--scene");
  c->add_option("--deck", a->deck, "With --scene: the LAMMPS input deck of the impact (model = \"spring_dashpot\")")
      ->needs("--scene");
  c->add_option("--dump-every", a->dump_every, "With --deck: the deck dumps id x y z every N steps (0: never)")
      ->needs("--deck")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c->callback([a] {
    const std::filesystem::path out(a->out);
    if (out.has_parent_path()) create_directories_durably(out.parent_path());
    if (a->scene.empty()) export_bed(*a);
    else export_impact_start(*a);
  });
}

}  // namespace impactdem::cli
