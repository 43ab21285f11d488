#include "sph/io/run_directory.hpp"

#include "sph/io/error.hpp"

#include <cerrno>
#include <csignal>
#include <fstream>
#include <set>
#include <system_error>
#include <unistd.h>

namespace intusph {

namespace fs = std::filesystem;

namespace {
// ".NAME<tag><pid>", a sibling that ls and globbing do not show.
std::string hidden_name(const fs::path& target, const char* tag) {
  std::string name(1, '.');
  name += target.filename().string();
  name += tag;
  name += std::to_string(::getpid());
  return name;
}
// A generation killed by SIGKILL cannot remove its staging folder; the next one beside it
// does: hidden ".NAME.staging-PID" / ".NAME.old-PID" folders whose process no longer runs.
// An ".old-" folder whose NAME is missing is the earlier run of a generation killed between
// its two renames: it is put back as NAME, not removed.
void remove_abandoned_staging(const fs::path& parent) {
  std::error_code ec;
  for (fs::directory_iterator it(parent, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] != '.' || !it->is_directory(ec)) continue;
    for (const char* tag : {".staging-", ".old-"}) {
      const auto at = name.rfind(tag);
      if (at == std::string::npos) continue;
      const std::string digits = name.substr(at + std::string(tag).size());
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) break;
      const long pid = std::stol(digits);
      if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
        std::error_code ignored;
        const fs::path target = parent / name.substr(1, at - 1);
        if (std::string(tag) == ".old-" && !fs::exists(target, ignored))
          fs::rename(it->path(), target, ignored);
        else
          fs::remove_all(it->path(), ignored);
      }
      break;
    }
  }
}
} // namespace

bool is_intusph_run_directory(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  if (fs::exists(dir / kRunMarker, ec)) return true;
  std::ifstream params(dir / "params.yaml");
  std::string line;
  bool intusph_params = false;
  for (int k = 0; k < 5 && std::getline(params, line); ++k)
    intusph_params = intusph_params || line.rfind("format: intusph-params-", 0) == 0;
  if (!intusph_params) return false;
  // A run from before the marker: only if everything in it is what the tools write.
  static const std::set<std::string> ours = {
      "params.yaml",       "particles.vtu",   "case.yaml",  "output",
      "checkpoint",        "sphysics",        "post",       "tables",
      "summary.json",      "diagnostics.csv", "bubble.csv", "bubbles.csv",
      "bubble_events.csv", "INDAT",           "IPART",      "matlabin",
      "answers.txt",       kRunLockFile};
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (!ours.count(entry.path().filename().string())) return false;
  return !ec;
}

StagedDirectory::StagedDirectory(const fs::path& target, bool replace_anything)
    : target_(fs::absolute(target).lexically_normal()) {
  if (target_.filename().empty()) target_ = target_.parent_path(); // "runs/" names "runs"
  const fs::path parent = target_.parent_path();
  std::error_code ec;
  if (fs::exists(target_, ec) && !replace_anything && !is_intusph_run_directory(target_))
    throw InputError(target.string() + ": exists and is not an intusph run directory (no " +
                     kRunMarker + "); choose a new run directory, or pass --force to replace it");
  target_lock_ = std::make_unique<RunLock>(target_, "intusph-gen");
  fs::create_directories(parent, ec);
  if (ec) throw OutputError(parent.string() + ": cannot create directory (" + ec.message() + ")");
  remove_abandoned_staging(parent);
  staging_ = parent / hidden_name(target_, ".staging-");
  removed_on_interrupt_ = std::make_unique<RemovedOnInterrupt>(staging_);
  fs::remove_all(staging_, ec);
  fs::create_directory(staging_, ec);
  if (ec) throw OutputError(staging_.string() + ": cannot create directory (" + ec.message() + ")");
  std::ofstream(staging_ / kRunMarker) << "an intusph run directory (intusph-gen may replace it)\n";
}

StagedDirectory::~StagedDirectory() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(staging_, ec);
  }
}

void StagedDirectory::commit() {
  // An interrupt waits until both renames are done: it never finds the target moved away.
  std::lock_guard<std::mutex> hold(RemovedOnInterrupt::commit_lock());
  std::error_code ec;
  fs::path old;
  if (fs::exists(target_)) {
    old = target_.parent_path() / hidden_name(target_, ".old-");
    fs::remove_all(old, ec);
    fs::rename(target_, old, ec);
    if (ec) throw OutputError(target_.string() + ": cannot replace (" + ec.message() + ")");
  }
  fs::rename(staging_, target_, ec);
  if (ec)
    throw OutputError(target_.string() + ": cannot move run into place (" + ec.message() + ")");
  committed_ = true;
  removed_on_interrupt_->release();
  if (!old.empty()) fs::remove_all(old, ec);
}

} // namespace intusph
