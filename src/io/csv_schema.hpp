#pragma once
// What every CSV output says about itself (docs/outputs.md, "CSV files"):
// beside FILE.csv, FILE.csv-metadata.json, the W3C "CSV on the Web"
// metadata of the table (the location CSVW §5.2 looks in first), one entry
// per column: its name, datatype ("double", "integer", "string") and SI unit
// ("schema:unitText", "" for counts, labels and ratios). The CSV itself
// keeps one header row of column names, so any reader takes it as it is.
// The table of column units below is the one home of those units.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace impactdem {

// The file name of FILE's metadata: "FILE-metadata.json".
std::string csv_metadata_name(const std::string& csv_name);

// The metadata of the CSV file `csv_name` whose header row is `header` (its
// first line, column names separated by commas); throws std::logic_error
// for a column the table does not know, so no column goes out without a unit.
nlohmann::json csv_metadata(const std::string& csv_name, const std::string& header);

}  // namespace impactdem
