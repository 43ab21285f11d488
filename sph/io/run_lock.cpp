#include "sph/io/run_lock.hpp"

#include "sph/io/error.hpp"

#include <cerrno>
#include <cstdio>
#include <string>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>
#define INTUSPH_HAS_FLOCK 1
#endif

namespace intusph {

#if INTUSPH_HAS_FLOCK
RunLock::RunLock(const std::filesystem::path& run_dir, const std::string& tool) {
  std::error_code ec;
  if (!std::filesystem::is_directory(run_dir, ec)) return;
  const std::string file = (run_dir / kRunLockFile).string();
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) return;
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char holder[128] = {0};
    const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (error != EWOULDBLOCK) return; // a file system without flock: not locked
    std::string who = n > 0 ? std::string(holder, static_cast<std::size_t>(n)) : "another process";
    while (!who.empty() && (who.back() == '\n' || who.back() == ' '))
      who.pop_back();
    throw InputError(run_dir.string() + ": in use by " + echoed(who) +
                     ", which is writing into it; wait until it ends (readers need no lock)");
  }
  const std::string me = tool + " (pid " + std::to_string(::getpid()) + ")\n";
  if (::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, me.data(), me.size(), 0) < 0) {
    // The holder's name is a courtesy to the second writer; the lock holds without it.
  }
}

RunLock::~RunLock() {
  if (fd_ >= 0) ::close(fd_); // releases the lock
}
#else
// Without flock (a platform intusph is not built on today) runs are not locked.
RunLock::RunLock(const std::filesystem::path&, const std::string&) {}
RunLock::~RunLock() {}
#endif

} // namespace intusph
