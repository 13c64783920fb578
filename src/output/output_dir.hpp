#pragma once
// Output directories: files appear whole or not at all (written to a
// temporary name in the same directory, then renamed), and a run validates
// its input before the directory is created, so bad input leaves nothing.
#include <chrono>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.hpp"

namespace impactdem {

class OutputDir {
 public:
  explicit OutputDir(std::filesystem::path dir);  // creates it (and parents)
  const std::filesystem::path& path() const { return dir_; }
  std::filesystem::path file(const std::string& name) const { return dir_ / name; }
  // Atomic replace of DIR/name with `content`.
  void write(const std::string& name, const std::string& content) const;
  void write_json(const std::string& name, const nlohmann::json& j) const;

 private:
  std::filesystem::path dir_;
};

// Write `content` to `path` atomically (temp file + rename).
void write_file_atomic(const std::filesystem::path& path, const std::string& content);
// The same, the content streamed by `write` (large files: nothing held in memory).
void write_file_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

// provenance.json: version/commit, compiler and flags, resolved scene, seed,
// threads, command line, start/end times (SPEC §3).
struct RunClock {
  std::chrono::system_clock::time_point start = std::chrono::system_clock::now();
};
nlohmann::json make_provenance(const Scene& scene, int threads, const RunClock& clock,
                               const std::string& command_line);
std::string iso_time(std::chrono::system_clock::time_point t);

}  // namespace impactdem
