#include "study/sweep_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>

#include "io/output_dir.hpp"

namespace impactdem {
namespace fs = std::filesystem;
namespace {

std::string host_name() {
  char b[256] = {0};
  ::gethostname(b, sizeof b - 1);
  return b;
}

std::string me() {
  return host_name() + " " + std::to_string(::getpid()) + " " + iso_time(std::chrono::system_clock::now());
}

}  // namespace

std::string lock_holder(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

SweepLock::SweepLock(const fs::path& path, const std::string& what, std::chrono::seconds timeout) {
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path.string() + ": cannot open the lock file: " + std::strerror(errno));
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto next_note = start;
  while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK && errno != EINTR) {
      const int err = errno;
      ::close(fd_);
      throw std::runtime_error(path.string() + ": cannot lock: " + std::strerror(err));
    }
    const auto now = Clock::now();
    const long waited = std::chrono::duration_cast<std::chrono::seconds>(now - start).count();
    if (now - start >= timeout) {
      ::close(fd_);
      throw std::runtime_error("gave up waiting for " + what + " after " + std::to_string(waited) + " s: " +
                               path.string() + " is held by " + lock_holder(path) +
                               " (host pid since); the lock goes when that process ends. Rerun later, or with "
                               "a longer --lock-timeout");
    }
    if (now >= next_note) {
      std::fprintf(stderr, "sweep: waiting for %s: %s is held by %s (waited %ld s, giving up after %lld s)\n",
                   what.c_str(), path.c_str(), lock_holder(path).c_str(), waited,
                   static_cast<long long>(timeout.count()));
      next_note = now + std::chrono::seconds(60);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  // Held: the note for waiters (not needed for the lock itself).
  const std::string note = me() + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, note.data(), note.size(), 0) < 0) { /* the lock stands without */ }
}

SweepLock::~SweepLock() {
  if (fd_ >= 0) {
    if (::ftruncate(fd_, 0) != 0) { /* only the note */ }
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
}

void ledger_note(const fs::path& sweep_dir, const std::string& event, const std::string& id) {
  const std::string line = iso_time(std::chrono::system_clock::now()) + " " + event + " " + id + " " + host_name() +
                           " " + std::to_string(::getpid()) + "\n";
  const fs::path p = sweep_dir / "ledger.txt", lock = sweep_dir / "ledger.lock";
  // Writers of one sweep take turns (flock, released by the kernel if the
  // holder dies), each replacing the whole file atomically with one more line.
  const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error(lock.string() + ": cannot open the ledger's lock: " + std::strerror(errno));
  while (::flock(fd, LOCK_EX) != 0 && errno == EINTR) {
  }
  try {
    std::ifstream in(p, std::ios::binary);
    std::string ledger((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    write_file_atomic(p, ledger + line);
  } catch (...) {
    ::close(fd);
    throw;
  }
  ::close(fd);
}

}  // namespace impactdem
