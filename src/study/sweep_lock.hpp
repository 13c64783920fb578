#pragma once
// Locks of a sweep directory (docs/impact.md, docs/reliability.md): one file
// per bed (DIR/beds/<bed>.lock) and per case (DIR/runs/<case>.lock), held
// with flock(2). The kernel drops a lock when its holder dies — kill -9
// included — so there is no stale lock to remove and no removal race; on NFS
// Linux maps flock to the server's byte-range locks, so it holds across hosts.
// Lock files are never deleted (deleting one while another process waits on
// it would let two holders in). The holder writes "host pid time" into the
// file, only so that a waiter can say whom it waits for.
#include <chrono>
#include <filesystem>
#include <string>

namespace impactdem {

class SweepLock {
 public:
  // Takes the lock on `path` (created if needed), waiting as long as
  // `timeout`. While it waits it says, on stderr, what it waits for (`what`,
  // e.g. "bed rho0200") and who holds the lock: at once and then every
  // minute. Throws std::runtime_error naming the lock and its holder when
  // the timeout passes.
  SweepLock(const std::filesystem::path& path, const std::string& what, std::chrono::seconds timeout);
  ~SweepLock();
  SweepLock(const SweepLock&) = delete;
  SweepLock& operator=(const SweepLock&) = delete;

 private:
  int fd_ = -1;
};

// What the current holder wrote into the lock file ("host pid since"), or "".
std::string lock_holder(const std::filesystem::path& path);

// Adds one line "TIME EVENT ID host pid" to DIR/ledger.txt: under
// DIR/ledger.lock (flock), the whole file is replaced atomically
// (write_file_atomic) with the line appended, so a kill or a full disk
// leaves the ledger as it was or with the line, never half a line. Every
// start and end of a bed or a case is noted, so a directory tells which
// process ran what.
void ledger_note(const std::filesystem::path& sweep_dir, const std::string& event, const std::string& id);

}  // namespace impactdem
