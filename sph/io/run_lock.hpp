// The run-directory lock: no SPHysics routine; SPHysics ran one job per folder by hand.
//
// An advisory lock (flock) on RUNDIR/.intusph-lock, held by every tool while it writes into a
// run directory: intusph-sph for the whole run, intusph-gen while it replaces an earlier
// run, intusph-post merge while it rewrites the snapshots. A second writer is refused with one
// line naming the holder (tool and pid) and exit 2, instead of interleaving its rows with the
// first's (two simultaneous --restart runs duplicated 156 rows of diagnostics.csv). Readers
// never take it. The lock goes with the process: a killed holder leaves no stale lock (the
// file stays, unlocked).
#pragma once

#include <filesystem>
#include <string>

namespace intusph {

inline constexpr const char* kRunLockFile = ".intusph-lock";

class RunLock {
public:
  // Takes the lock of `run_dir` for `tool`, or throws InputError naming its holder. A folder
  // that does not exist or where the lock file cannot be made is not locked (the tool then
  // fails on its own reading or writing, with its own message).
  RunLock(const std::filesystem::path& run_dir, const std::string& tool);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

private:
  int fd_ = -1;
};

} // namespace intusph
