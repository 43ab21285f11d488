// Writing a run directory so that failure leaves nothing behind that looks complete:
// everything goes into a staging directory beside the target, which replaces the target
// only in commit(). Without commit() the staging directory is removed.
#pragma once

#include <filesystem>
#include <string>

namespace intusph {

class StagedDirectory {
public:
  explicit StagedDirectory(const std::filesystem::path& target);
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
};

} // namespace intusph
