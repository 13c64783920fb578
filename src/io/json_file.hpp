#pragma once
// The one JSON file reader of the project (summary.json, provenance.json, ...).
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

namespace impactdem {

// The parsed file; throws std::runtime_error naming the file when it cannot
// be read or is not JSON.
nlohmann::json read_json_file(const std::filesystem::path& path);

// The parsed file, or nothing when it is missing, unreadable or not JSON
// (for probing directories whose runs may not have finished).
std::optional<nlohmann::json> try_read_json_file(const std::filesystem::path& path);

}  // namespace impactdem
