// Writing a run directory so that failure leaves nothing behind that looks complete:
// everything goes into a staging directory beside the target, which replaces the target
// only in commit(). Without commit() the staging directory is removed, also on Ctrl-C or
// SIGTERM in a tool that called clean_up_on_interrupt().
//
// Only an earlier intusph run directory is ever replaced: one holding the marker file
// (kRunMarker) or, for runs made before the marker, a params.yaml of the intusph format
// beside nothing but what the tools write (a params.yaml alone is too weak a mark: a user's
// folder that holds one and their own files is not replaced).
// Any other existing path (a file, a folder of other runs, the case's own folder) is refused
// before anything is written, unless replace_anything is set (intusph-gen --force).
#pragma once

#include "sph/io/interrupt_cleanup.hpp"
#include "sph/io/run_lock.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace intusph {

inline constexpr const char* kRunMarker = ".intusph-run";

// True when `dir` is a run directory an intusph tool wrote.
bool is_intusph_run_directory(const std::filesystem::path& dir);

class StagedDirectory {
public:
  explicit StagedDirectory(const std::filesystem::path& target, bool replace_anything = false);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  const std::filesystem::path& path() const { return staging_; }
  std::string file(const std::string& name) const { return (staging_ / name).string(); }
  void commit();

private:
  std::filesystem::path target_;
  std::filesystem::path staging_;
  bool committed_ = false;
  std::unique_ptr<RemovedOnInterrupt> removed_on_interrupt_; // the staging folder
  std::unique_ptr<RunLock> target_lock_; // no tool writes into the run being replaced
};

} // namespace intusph
