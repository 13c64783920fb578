#include "io/csv_schema.hpp"

#include <map>
#include <sstream>
#include <stdexcept>

namespace impactdem {
namespace {

struct Column {
  const char* unit;
  const char* datatype;
  const char* description;
};

// Every column of series.csv (impact: docs/impact.md; bed: docs/bed.md),
// trajectory.csv (docs/scenes.md), splash.csv and profile.csv.
const std::map<std::string, Column>& columns() {
  static const std::map<std::string, Column> table = {
      // impact series.csv
      {"t", {"s", "double", "time (an impact: from its start)"}},
      {"projectile_x", {"m", "double", "projectile centre x"}},
      {"projectile_y", {"m", "double", "projectile centre y"}},
      {"projectile_z", {"m", "double", "projectile centre z"}},
      {"depth", {"m", "double", "h_s − (z_p − R_p): the projectile's bottom below the surface"}},
      {"center_depth", {"m", "double", "h_s − z_p: the projectile's centre below the surface"}},
      {"projectile_vx", {"m/s", "double", "projectile velocity x"}},
      {"projectile_vy", {"m/s", "double", "projectile velocity y"}},
      {"projectile_vz", {"m/s", "double", "projectile velocity z"}},
      {"projectile_speed", {"m/s", "double", "projectile speed |v|"}},
      {"projectile_ke", {"J", "double", "projectile kinetic energy, translation and rotation"}},
      {"grain_ke", {"J", "double", "grains' kinetic energy, translation and rotation"}},
      {"projectile_contacts", {"", "integer", "contacts on the projectile"}},
      {"grain_contacts", {"", "integer", "grain–grain contacts"}},
      // bed series.csv
      {"step", {"", "integer", "time step"}},
      {"time", {"s", "double", "time since the bed run's start"}},
      {"phase", {"", "string", "pour or settle"}},
      {"kinetic_energy", {"J", "double", "grains' kinetic energy"}},
      {"kinetic_translational", {"J", "double", "its translational part"}},
      {"kinetic_rotational", {"J", "double", "its rotational part"}},
      {"potential_energy", {"J", "double", "gravitational energy above z = 0"}},
      {"elastic_energy", {"J", "double", "energy stored in the contacts' springs"}},
      {"contacts", {"", "integer", "grain–grain contacts"}},
      {"wall_contacts", {"", "integer", "grain–floor contacts"}},
      {"max_overlap", {"m", "double", "largest overlap"}},
      {"max_speed", {"m/s", "double", "largest grain speed"}},
      {"radius", {"m", "double", "a grain's radius (bed series; splash: each sphere's)"}},
      // trajectory.csv (and splash.csv's positions)
      {"id", {"", "integer", "particle index in the scene"}},
      {"x", {"m", "double", "centre x"}},
      {"y", {"m", "double", "centre y"}},
      {"z", {"m", "double", "centre z (profile: the slab's centre)"}},
      {"vx", {"m/s", "double", "velocity x"}},
      {"vy", {"m/s", "double", "velocity y"}},
      {"vz", {"m/s", "double", "velocity z"}},
      {"wx", {"1/s", "double", "angular velocity x [rad/s]"}},
      {"wy", {"1/s", "double", "angular velocity y [rad/s]"}},
      {"wz", {"1/s", "double", "angular velocity z [rad/s]"}},
      // splash.csv, profile.csv
      {"speed", {"m/s", "double", "speed |v|"}},
      {"kind", {"", "integer", "0 grain, 1 projectile"}},
      {"packing_fraction", {"", "double", "solid fraction of the slab"}},
  };
  return table;
}

}  // namespace

std::string csv_metadata_name(const std::string& csv_name) { return csv_name + "-metadata.json"; }

nlohmann::json csv_metadata(const std::string& csv_name, const std::string& header) {
  nlohmann::json cols = nlohmann::json::array();
  std::istringstream in(header.substr(0, header.find('\n')));
  std::string name;
  while (std::getline(in, name, ',')) {
    if (!name.empty() && name.back() == '\r') name.pop_back();
    const auto it = columns().find(name);
    if (it == columns().end())
      throw std::logic_error("csv_schema: column '" + name + "' of " + csv_name + " has no unit in the table");
    cols.push_back({{"name", name},
                    {"titles", name},
                    {"datatype", it->second.datatype},
                    {"schema:unitText", it->second.unit},
                    {"dc:description", it->second.description}});
  }
  return {{"@context", "http://www.w3.org/ns/csvw"},
          {"url", csv_name},
          {"dc:conformsTo", "impactdem docs/outputs.md, CSV files"},
          {"dialect", {{"header", true}, {"delimiter", ","}}},
          {"tableSchema", {{"columns", cols}}}};
}

}  // namespace impactdem
