// impactdem run on an explicit scene: integrate, then write
//   trajectory.csv   t,id,x,y,z,vx,vy,vz,wx,wy,wz (SI, %.17g: round-trips exactly)
//   summary.json     steps, wall_seconds, particle_steps_per_second,
//                    energy_initial, energy_final, contacts[], status
//   provenance.json
// Each file is written atomically. A run stopped by a guard still writes its
// files up to the last good state, says why in summary.json, exits 3.
#include "runs/explicit_run.hpp"

#include <cstdio>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "fewbody/integrate.hpp"
#include "schemes/integrator_names.hpp"
#include "io/output_dir.hpp"
#include "runs/output_record.hpp"
#include "io/exit_codes.hpp"

namespace impactdem {
namespace {

std::string trajectory_csv(const FewBodyResult& r) {
  std::string out = "t,id,x,y,z,vx,vy,vz,wx,wy,wz\n";
  char line[512];
  for (const auto& smp : r.samples) {
    for (std::size_t i = 0; i < smp.state.x.size(); ++i) {
      const Vec3 &x = smp.state.x[i], &v = smp.state.v[i], &w = smp.state.w[i];
      std::snprintf(line, sizeof line,
                    "%.17g,%zu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", smp.t, i,
                    x[0], x[1], x[2], v[0], v[1], v[2], w[0], w[1], w[2]);
      out += line;
    }
  }
  return out;
}

nlohmann::json contacts_json(const FewBodyResult& r) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& e : r.contacts) {
    nlohmann::json c;
    c["i"] = e.id.i;
    c["j"] = e.id.j >= 0 ? nlohmann::json(e.id.j) : nlohmann::json(nullptr);
    c["wall"] = e.id.wall >= 0 ? nlohmann::json(e.id.wall) : nlohmann::json(nullptr);
    c["t_start"] = e.t_start;
    c["t_end"] = e.ended() ? nlohmann::json(e.t_end) : nlohmann::json(nullptr);
    c["max_overlap"] = e.max_overlap;
    c["approach_speed"] = e.approach_speed;
    c["restitution"] = e.ended() && e.approach_speed > 0.0 ? nlohmann::json(e.restitution())
                                                           : nlohmann::json(nullptr);
    list.push_back(c);
  }
  return list;
}

}  // namespace

int run_explicit_scene(const Scene& scene, const RunOptions& options) {
  const RunClock clock;
  const FewBodySystem sys = make_system(scene);
  IntegrateOptions io;
  io.duration = scene.run.duration;
  io.output_interval = scene.output.interval;
  // Refuse an unstable Δt before anything is written.
  if (scene.integrator.method == IntegratorMethod::verlet) check_time_step(sys, scene.integrator);
  else check_scheme_time_step(sys, scene.integrator);  // the running scheme's own limit; none for arkode
  const FewBodyResult r = integrate(sys, make_initial_state(scene), scene.integrator, io);

  const OutputDir dir(options.out_dir);
  remove_file_durably(dir.file("summary.json"));  // an earlier run's marker must not vouch for the files below
  write_output_record(options.out_dir, output_record(kExplicitRun, scene));
  dir.write("trajectory.csv", trajectory_csv(r));
  nlohmann::json summary;
  summary["integrator"] = std::string(to_string(scene.integrator.method));
  summary["steps"] = r.steps;
  summary["simulated_time"] = r.final_time;
  summary["wall_seconds"] = r.wall_seconds;
  summary["particle_steps_per_second"] =
      r.wall_seconds > 0.0 ? static_cast<double>(r.steps) * static_cast<double>(sys.size()) / r.wall_seconds
                           : 0.0;
  summary["energy_initial"] = r.energy_initial;
  summary["energy_final"] = r.energy_final;
  summary["contacts"] = contacts_json(r);
  summary["status"] = r.failure ? "stopped" : "completed";
  if (r.failure) summary["error"] = r.failure->message;
  dir.write_json("provenance.json", make_provenance(scene, 1, clock, options.command_line));
  summary["kind"] = kExplicitRun;
  add_vouched_files(summary, options.out_dir, scene);
  dir.write_json("summary.json", summary);  // last: the completion marker
  if (r.failure) {
    std::cerr << "impactdem: " << scene.path << ": " << r.failure->message
              << "\n  (outputs in " << options.out_dir.string() << " end at the last good state)\n";
    return kExitRunStopped;
  }
  return kExitOk;
}

}  // namespace impactdem
