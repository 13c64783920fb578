#pragma once
// Output directories: files appear whole or not at all (written to a
// temporary name in the same directory, synced, then renamed), and a run validates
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
  explicit OutputDir(std::filesystem::path dir);  // creates it (and parents: create_directories_durably)
  const std::filesystem::path& path() const { return dir_; }
  std::filesystem::path file(const std::string& name) const { return dir_ / name; }
  // Atomic replace of DIR/name with `content`; a NAME.csv also gets its
  // NAME.csv-metadata.json (io/csv_schema.hpp).
  void write(const std::string& name, const std::string& content) const;
  void write_json(const std::string& name, const nlohmann::json& j) const;

 private:
  std::filesystem::path dir_;
};

// Write `content` to `path` atomically and durably: a temporary file unique
// to this call in the same directory, fsync, rename, fsync of the directory.
// Errors (a full disk, an unwritable directory) throw std::runtime_error
// naming `path`; the temporary is removed and the old `path` is untouched.
void write_file_atomic(const std::filesystem::path& path, const std::string& content);
// The same, the content streamed by `write` (large files: nothing held in memory).
void write_file_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);
// A name for a temporary of `path` unique to this host, process and call
// (.NAME.tmp.HOST.PID.K, beside it): what remove_stale_temporaries clears
// once its process is gone.
std::filesystem::path temporary_beside(const std::filesystem::path& path);
// Renames `from` over `to` (same directory) and fsyncs the directory: a file
// another program wrote under a temporary name appears whole or not at all;
// throws std::runtime_error naming `to` when it cannot.
void rename_durably(const std::filesystem::path& from, const std::filesystem::path& to);
// fsync of `dir`, so that a rename, a creation or an unlink in it survives a
// crash; throws std::runtime_error naming `path` when it cannot.
void sync_directory(const std::filesystem::path& dir, const std::filesystem::path& path);
// Creates `dir` and its missing parents, each fsync'ed in its parent, so
// that the directories survive a crash with the files later written in them.
void create_directories_durably(const std::filesystem::path& dir);
// Removes `path` (absent: nothing to do) and fsyncs its directory, so the
// removal is on disk before whatever is written next; throws
// std::runtime_error naming the path when it cannot.
void remove_file_durably(const std::filesystem::path& path);

// Removes the temporaries (.NAME.tmp.HOST.PID.K) left in `dir` and its
// immediate subdirectories by processes of this host that are gone (a kill -9
// during a write). OutputDir's constructor calls it.
void remove_stale_temporaries(const std::filesystem::path& dir);

// provenance.json: version/commit, compiler and flags, resolved scene, seed,
// threads, command line, start/end times (docs/scenes.md "Provenance").
struct RunClock {
  std::chrono::system_clock::time_point start = std::chrono::system_clock::now();
};
nlohmann::json make_provenance(const Scene& scene, int threads, const RunClock& clock,
                               const std::string& command_line);
std::string iso_time(std::chrono::system_clock::time_point t);

}  // namespace impactdem
