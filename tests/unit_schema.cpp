// The units table of the JSON outputs (io/schema.hpp, docs/outputs.md):
// paths by name, by whole path, by prefix, statistics by their parent, file
// sizes, the unknown marked "?", and with_schema's stamp. (Every JSON file a
// run, sweep, fit, integrator study and contact suite writes is checked to
// have no "?" by tests/python/test_impactdem.py.)
#include <gtest/gtest.h>

#include "io/csv_schema.hpp"
#include "io/schema.hpp"

using namespace impactdem;

TEST(Schema, UnitsFollowTheFieldsNamePathAndParent) {
  const std::pair<const char*, const char*> cases[] = {
      {"final_depth", "m"},
      {"projectile.mass", "kg"},
      {"contacts[].t_start", "s"},
      {"ensembles[].final_depth.mean", "m"},        // statistics: their quantity's unit
      {"ensembles[].time_to_rest.se", "s"},
      {"ensembles[].time_to_rest.n", ""},
      {"katsuragi_durian_ensemble[].k.sd", "N/m"},
      {"depth_vs_inverse_density[].weighted.B", "kg/m^2"},
      {"depth_linear_drag[].g", "m/s^2"},           // by the whole path
      {"files.vtk/bed_000010000.vtp.bytes", "B"},   // file sizes
      {"cases[].verlet_order_per_observable.max overlap", ""},  // by prefix
      {"runs[].errors.separation_angle", ""},
      {"a_field_nobody_wrote", "?"}};
  for (const auto& [path, unit] : cases) EXPECT_EQ(unit_of(path), unit) << path;
  // bench.json's numbers (src/bench/bench.cpp)
  for (const char* key : {"particle_steps_per_second", "particle_steps_per_second_best", "wall_seconds_each",
                          "bytes_per_particle", "peak_rss_bytes", "neighbors_per_particle", "contacts_per_particle",
                          "box", "skin", "fill", "dt", "grains", "steps", "warmup_steps", "repeats", "threads",
                          "stacked_copies", "relax_steps", "prep_growth_steps", "prep_settle_steps",
                          "bed_prepare_seconds", "neighbor_builds_timed", "contact.kn", "contact.mu"})
    EXPECT_NE(unit_of(key), "?") << key;
}

TEST(Schema, WithSchemaStampsEveryNumberAndLeavesTheRest) {
  const nlohmann::json j = with_schema({{"final_depth", 0.2},
                                        {"status", "completed"},
                                        {"projectile", {{"start_position", {0.1, 0.2, 0.3}}}},
                                        {"contacts", {{{"t_end", 1e-4}, {"j", nullptr}}}}});
  EXPECT_EQ(j["schema_version"], kSchemaVersion);
  EXPECT_EQ(j["units"], nlohmann::json({{"final_depth", "m"},
                                        {"projectile.start_position", "m"},
                                        {"contacts[].t_end", "s"}}));
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(with_schema(nlohmann::json::array({1, 2})), nlohmann::json::array({1, 2}));
  // stamping again gives the same: its own fields are not counted
  EXPECT_EQ(with_schema(j), j);
}

// A CSV file's CSVW metadata (docs/outputs.md, "CSV files"): the header's
// columns in order, with unit and datatype; a column without a unit is an
// error, not a file without one.
TEST(Schema, CsvMetadataListsTheHeadersColumnsAndRefusesAnUnknownOne) {
  const nlohmann::json m = impactdem::csv_metadata("profile.csv", "z,packing_fraction\n0.1,0.6\n");
  EXPECT_EQ(m["@context"], "http://www.w3.org/ns/csvw");
  EXPECT_EQ(m["url"], "profile.csv");
  const auto& cols = m["tableSchema"]["columns"];
  ASSERT_EQ(cols.size(), 2u);
  EXPECT_EQ(cols[0]["name"], "z");
  EXPECT_EQ(cols[0]["schema:unitText"], "m");
  EXPECT_EQ(cols[1]["schema:unitText"], "");
  EXPECT_EQ(cols[1]["datatype"], "double");
  EXPECT_EQ(impactdem::csv_metadata_name("series.csv"), "series.csv-metadata.json");
  EXPECT_THROW(impactdem::csv_metadata("x.csv", "t,furlongs\n"), std::logic_error);
}
