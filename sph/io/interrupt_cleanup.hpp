// Ctrl-C and SIGTERM while a tool writes its outputs: the staging folder or temporary file
// being written is removed and the tool exits 130, so an interrupt never leaves a hidden
// half-written folder behind (the error policy in the README). intusph-gen and
// intusph-analytic use it; intusph-sph instead finishes its step and writes a checkpoint.
//
// A signal handler may not remove folders (std::filesystem allocates, and the interrupted
// thread may hold the allocator's lock), so the signals are blocked in every thread and
// taken by one watcher thread with sigwait, which does the removal in ordinary code.
#pragma once

#include <filesystem>
#include <mutex>

namespace intusph {

// Call first in main(), before any other thread starts (threads inherit the blocked mask).
// TOOL names the executable in the one line printed on an interrupt.
void clean_up_on_interrupt(const char* tool);

// While it lives, PATH (a folder or a file) is removed if an interrupt arrives.
class RemovedOnInterrupt {
public:
  explicit RemovedOnInterrupt(const std::filesystem::path& path);
  ~RemovedOnInterrupt();
  RemovedOnInterrupt(const RemovedOnInterrupt&) = delete;
  RemovedOnInterrupt& operator=(const RemovedOnInterrupt&) = delete;
  // Held across a commit's renames, so an interrupt waits until they are done (or not begun).
  static std::mutex& commit_lock();
  void release(); // the path is no longer temporary (committed)

private:
  std::filesystem::path path_;
  bool registered_ = false;
};

} // namespace intusph
