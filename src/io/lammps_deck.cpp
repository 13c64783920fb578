#include "io/lammps_deck.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "physics/law_common.hpp"

namespace impactdem {
namespace {

std::string g17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// "hooke k_n η_n0 damping mass_velocity tangential linear_history k_t x_γt μ"
// for a pair of effective mass m*: η_n0 = 2ζ√(k_n/m*).
std::string hooke_model(const SpringDashpotParams& p, double m_eff) {
  const double eta_n0 = 2.0 * damping_ratio_of_restitution(p.restitution) * std::sqrt(p.kn / m_eff);
  return "hooke " + g17(p.kn) + " " + g17(eta_n0) + " damping mass_velocity tangential linear_history " +
         g17(p.kt) + " " + g17(p.tangential_damping) + " " + g17(p.mu);
}

// The law's lines: pair style and coefficients, and the floor z = 0.
std::string law_lines(const Scene& scene, const LammpsDeckInputs& in) {
  std::string d;
  if (scene.law.model == ContactModel::paper) {
    // the project's own styles (lammps/src, docs/lammps.md): one law for every pair and the floor
    const ContactParams& c = scene.contact;
    const std::string args = g17(c.kn) + " " + g17(c.ks) + " " + g17(c.gamma_n) + " " + g17(c.mu);
    d += "pair_style      impactdem/paper " + args + "\npair_coeff      * *\n";
    d += "fix             floor all wall/impactdem/paper " + args + " zplane 0.0 NULL\n";
    return d;
  }
  if (scene.law.model != ContactModel::spring_dashpot)
    throw std::invalid_argument(scene.path + ": [contact] model = \"" + std::string(to_string(scene.law.model)) +
                                "\" has no LAMMPS twin here; the deck is written for model = \"spring_dashpot\" "
                                "(LAMMPS pair granular hooke … damping mass_velocity tangential linear_history) "
                                "and the paper law (the styles of lammps/src)");
  const SpringDashpotParams& p = scene.law.spring_dashpot;
  const double mg = in.grain_mass, mp = in.projectile_mass;
  d += "pair_style      granular\n";
  d += "pair_coeff      1 1 " + hooke_model(p, 0.5 * mg) + "\n";          // m* = m/2
  d += "pair_coeff      1 2 " + hooke_model(p, mg * mp / (mg + mp)) + "\n";  // m* = m m_p/(m + m_p)
  d += "pair_coeff      2 2 " + hooke_model(p, 0.5 * mp) + "\n";
  // the floor z = 0: a wall is infinitely heavy, m* = m of the body
  d += "fix             floor grains wall/gran granular " + hooke_model(p, mg) + " zplane 0.0 NULL\n";
  d += "fix             floor_p projectile wall/gran granular " + hooke_model(p, mp) + " zplane 0.0 NULL\n";
  return d;
}

}  // namespace

std::string lammps_impact_deck(const Scene& scene, const LammpsDeckInputs& in) {
  const std::string law = law_lines(scene, in);  // refuses a law without a twin before anything is written
  const double g = scene.gravity.norm();
  std::string d;
  d += "# The LAMMPS twin of impactdem scene " + scene.path + " (written by impactdem export-lammps --deck;\n";
  d += "# docs/validation.md \"Same law, two engines\"). SI units; grains type 1, projectile type 2.\n";
  // z shrink-wrapped above the data file's box (m): a grain thrown above it is not lost
  d += "units           si\natom_style      sphere\natom_modify     map array\nboundary        p p m\n";
  d += "newton          off\ncomm_modify     vel yes\n";
  d += "read_data       " + in.data_file + "\n";
  d += "group           grains type 1\ngroup           projectile type 2\n";
  d += "neighbor        " + g17(scene.bed ? scene.bed->skin : 0.2e-3) + " bin\n";
  d += "neigh_modify    delay 0 every 1 check yes\n";
  d += law;
  if (g > 0.0)
    d += "fix             gravity all gravity " + g17(g) + " vector " + g17(scene.gravity.x() / g) + " " +
         g17(scene.gravity.y() / g) + " " + g17(scene.gravity.z() / g) + "\n";
  d += "fix             integrate all nve/sphere\n";
  d += "timestep        " + g17(scene.integrator.dt) + "\n";
  d += "variable        zp equal z[" + std::to_string(in.projectile_id) + "]\n";
  d += "variable        vzp equal vz[" + std::to_string(in.projectile_id) + "]\n";
  d += "thermo_style    custom step time v_zp v_vzp\nthermo_modify   norm no lost error format float %.17g\n";
  d += "thermo          100\n";
  if (in.dump_every > 0)
    d += "dump            atoms all custom " + std::to_string(in.dump_every) + " " + in.dump_file +
         " id x y z\ndump_modify     atoms sort id format float %.17g\n";
  d += "run             " + std::to_string(in.steps) + "\n";
  return d;
}

}  // namespace impactdem
