#include "io/output_dir.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <ostream>
#include <streambuf>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "io/csv_schema.hpp"

#include "provenance/build_identity.hpp"
#include "io/schema.hpp"
#include "provenance/installation.hpp"

namespace impactdem {

namespace {

std::string host_name() {
  char b[256] = {0};
  ::gethostname(b, sizeof b - 1);
  return b;
}

// ".NAME.tmp.HOST.PID.K" of write_file_atomic: the pid if HOST is this host, else -1.
long temporary_of_this_host(const std::string& file) {
  const std::string tag = ".tmp." + host_name() + ".";
  const auto at = file.rfind(tag);
  if (file.empty() || file[0] != '.' || at == std::string::npos) return -1;
  const std::string rest = file.substr(at + tag.size());  // PID.K
  const auto dot = rest.find('.');
  if (dot == std::string::npos || dot == 0 || rest.find_first_not_of("0123456789.") != std::string::npos) return -1;
  return std::stol(rest.substr(0, dot));
}

}  // namespace

// A kill -9 in the middle of a write leaves its temporary behind (nothing can
// remove it then). The next run in the directory removes those of processes of
// this host that are gone — never another host's (docs/reliability.md).
void remove_stale_temporaries(const std::filesystem::path& dir) {
  std::error_code ec;
  std::vector<std::filesystem::path> dirs{dir};
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.is_directory(ec)) dirs.push_back(e.path());
  for (const auto& d : dirs)
    for (const auto& e : std::filesystem::directory_iterator(d, ec)) {
      const long pid = temporary_of_this_host(e.path().filename().string());
      if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) std::filesystem::remove(e.path(), ec);
    }
}

OutputDir::OutputDir(std::filesystem::path dir) : dir_(std::move(dir)) {
  create_directories_durably(dir_);
  remove_stale_temporaries(dir_);
}

namespace {

// Test seam (docs/reliability.md): IMPACTDEM_FAIL_WRITE_AFTER=N makes every
// write_file_atomic of this process after its first N fail as a full disk
// would (ENOSPC, after part of the bytes). Unset: no effect.
bool injected_write_failure() {
  static const long after = [] {
    const char* v = std::getenv("IMPACTDEM_FAIL_WRITE_AFTER");
    return v && *v ? std::strtol(v, nullptr, 10) : -1L;
  }();
  static std::atomic<long> writes{0};
  return after >= 0 && writes.fetch_add(1) >= after;
}

[[noreturn]] void write_error(const std::filesystem::path& path, const std::string& what, int err) {
  throw std::runtime_error("cannot write " + path.string() + ": " + what + ": " + std::strerror(err) +
                           " (the previous version of the file, if any, is unchanged)");
}

// All of `data` to `fd`, retrying short writes and EINTR; false with errno set on failure.
bool write_all(int fd, const char* data, std::size_t size, bool fail_half_way) {
  if (fail_half_way) {
    if (::write(fd, data, size / 2) < 0) return false;
    errno = ENOSPC;
    return false;
  }
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return false;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// A std::ostream onto a file descriptor through a 64 KiB buffer, each flush a
// write_all; the first error is kept (errno) and later output is dropped.
class FdStreamBuf : public std::streambuf {
 public:
  FdStreamBuf(int fd, bool fail_first_write) : fd_(fd), fail_(fail_first_write), buf_(1 << 16) {
    setp(buf_.data(), buf_.data() + buf_.size());
  }
  bool ok() const { return ok_; }
  int error() const { return err_; }

 protected:
  int overflow(int ch) override {
    if (!flush_buffer()) return traits_type::eof();
    if (ch != traits_type::eof()) {
      *pptr() = static_cast<char>(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  int sync() override { return flush_buffer() ? 0 : -1; }

 private:
  bool flush_buffer() {
    const auto n = static_cast<std::size_t>(pptr() - pbase());
    if (ok_ && n > 0 && !write_all(fd_, pbase(), n, fail_)) ok_ = false, err_ = errno;
    fail_ = false;
    setp(buf_.data(), buf_.data() + buf_.size());
    return ok_;
  }
  int fd_;
  bool fail_;
  std::vector<char> buf_;
  bool ok_ = true;
  int err_ = 0;
};

}  // namespace

// fsync of `dir`, so that a rename or an unlink in it survives a crash;
// `path` names the file in the error.
void sync_directory(const std::filesystem::path& dir, const std::filesystem::path& path) {
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0 || ::fsync(dfd) != 0) {
    const int dir_err = errno;
    if (dfd >= 0) ::close(dfd);
    write_error(path, "syncing the directory " + dir.string(), dir_err);
  }
  ::close(dfd);
}

// Durable atomic replace: a temporary of a name unique to this host, process
// and call (.NAME.tmp.HOST.PID.K) in the target directory, written in full
// (streamed by `produce`: nothing need be held in memory) and fsync'ed,
// renamed over NAME, then the directory fsync'ed so that the rename itself
// survives a crash. On any error (or an exception from `produce`) the
// temporary is removed and NAME is left as it was (docs/reliability.md).
std::filesystem::path temporary_beside(const std::filesystem::path& path) {
  static std::atomic<unsigned long> counter{0};
  static const std::string host = host_name();
  const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
  return dir / ("." + path.filename().string() + ".tmp." + host + "." + std::to_string(::getpid()) + "." +
                std::to_string(counter.fetch_add(1)));
}

void write_file_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& produce) {
  const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
  const auto tmp = temporary_beside(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) write_error(path, "cannot create a temporary file in " + dir.string(), errno);
  FdStreamBuf buf(fd, injected_write_failure());
  try {
    std::ostream out(&buf);
    produce(out);
    out.flush();
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  const bool written = buf.ok() && ::fsync(fd) == 0;
  const int err = buf.ok() ? errno : buf.error();
  if (::close(fd) != 0 && written) {
    const int close_err = errno;
    ::unlink(tmp.c_str());
    write_error(path, "closing the temporary file", close_err);
  }
  if (!written) {
    ::unlink(tmp.c_str());
    write_error(path, "writing the file", err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int rename_err = errno;
    ::unlink(tmp.c_str());
    write_error(path, "renaming the temporary file", rename_err);
  }
  sync_directory(dir, path);
}

void create_directories_durably(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> missing;  // innermost first
  for (std::filesystem::path d = dir; !d.empty() && !std::filesystem::exists(d); d = d.parent_path()) {
    missing.push_back(d);
    if (d == d.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    std::error_code ec;
    if (!std::filesystem::create_directory(*it, ec) && ec)
      throw std::runtime_error("cannot create the directory " + it->string() + ": " + ec.message());
    sync_directory(it->has_parent_path() ? it->parent_path() : ".", *it);
  }
}

void rename_durably(const std::filesystem::path& from, const std::filesystem::path& to) {
  if (::rename(from.c_str(), to.c_str()) != 0) write_error(to, "renaming " + from.string(), errno);
  sync_directory(to.parent_path().empty() ? "." : to.parent_path(), to);
}

void remove_file_durably(const std::filesystem::path& path) {
  if (::unlink(path.c_str()) != 0) {
    if (errno == ENOENT) return;
    const int err = errno;
    throw std::runtime_error("cannot remove " + path.string() + ": " + std::strerror(err));
  }
  sync_directory(path.parent_path().empty() ? "." : path.parent_path(), path);
}

void write_file_atomic(const std::filesystem::path& path, const std::string& content) {
  write_file_atomic(path, [&](std::ostream& out) { out.write(content.data(), static_cast<std::streamsize>(content.size())); });
}

void OutputDir::write(const std::string& name, const std::string& content) const {
  write_file_atomic(file(name), content);
  if (name.size() > 4 && name.compare(name.size() - 4, 4, ".csv") == 0)
    write_json(csv_metadata_name(name), csv_metadata(name, content));  // its columns' units (io/csv_schema.hpp)
}

void OutputDir::write_json(const std::string& name, const nlohmann::json& j) const {
  write(name, with_schema(j).dump(2) + "\n");  // its schema_version and units (io/schema.hpp)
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
  j["impactdem_version"] = impactdem_version();
  j["git_commit"] = git_describe();
  j["compiler"] = compiler();
  j["compiler_flags"] = compiler_flags();
  for (const auto& [name, version] : dependency_versions()) j["dependencies"][name] = version;
  j["host_cpu"] = host_cpu();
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
