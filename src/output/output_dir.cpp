#include "output/output_dir.hpp"

#include <unistd.h>

#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace impactdem {

OutputDir::OutputDir(std::filesystem::path dir) : dir_(std::move(dir)) {
  std::filesystem::create_directories(dir_);
}

void write_file_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  const auto tmp = path.parent_path() /
                   ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp.string() + ": cannot open for writing");
    write(out);
    out.flush();
    if (!out) throw std::runtime_error(tmp.string() + ": write failed");
  }
  std::filesystem::rename(tmp, path);
}

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
  write_file_atomic(path, [&](std::ostream& out) { out << content; });
}

void OutputDir::write(const std::string& name, const std::string& content) const {
  write_file_atomic(file(name), content);
}

void OutputDir::write_json(const std::string& name, const nlohmann::json& j) const {
  write(name, j.dump(2) + "\n");
}

std::string iso_time(std::chrono::system_clock::time_point t) {
  const std::time_t tt = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&tt, &tm);
  std::ostringstream s;
  s << std::put_time(&tm, "%Y-%m-%dT%H:%M:%SZ");
  return s.str();
}

nlohmann::json make_provenance(const Scene& scene, int threads, const RunClock& clock,
                               const std::string& command_line) {
  nlohmann::json j;
  j["impactdem_version"] = IMPACTDEM_VERSION;
  j["git_commit"] = IMPACTDEM_GIT;
  j["compiler"] = IMPACTDEM_COMPILER;
  j["compiler_flags"] = IMPACTDEM_CXX_FLAGS;
  j["scene_file"] = scene.path;
  j["scene_resolved"] = scene.resolved_toml;
  j["seed"] = scene.bed ? nlohmann::json(scene.bed->seed) : nlohmann::json(nullptr);
  j["threads"] = threads;
  j["command_line"] = command_line;
  j["start_time"] = iso_time(clock.start);
  j["end_time"] = iso_time(std::chrono::system_clock::now());
  return j;
}

}  // namespace impactdem
