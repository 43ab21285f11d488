#include "sph/io/interrupt_cleanup.hpp"

#include <csignal>
#include <cstdio>
#include <pthread.h>
#include <set>
#include <thread>
#include <unistd.h>

namespace intusph {

namespace fs = std::filesystem;

namespace {

std::set<fs::path>& registered_paths() {
  static std::set<fs::path> paths;
  return paths;
}

sigset_t interrupt_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}

} // namespace

std::mutex& RemovedOnInterrupt::commit_lock() {
  static std::mutex lock;
  return lock;
}

void clean_up_on_interrupt(const char* tool) {
  static bool installed = false;
  if (installed) return;
  installed = true;
  const sigset_t set = interrupt_signals();
  if (::pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) return; // signals keep their defaults
  std::thread([set, tool] {
    int signal = 0;
    if (::sigwait(&set, &signal) != 0) return;
    {
      std::lock_guard<std::mutex> hold(RemovedOnInterrupt::commit_lock());
      for (const fs::path& path : registered_paths()) {
        // A writer may add a file while the folder goes; try again until it is gone.
        std::error_code ec;
        for (int attempt = 0; attempt < 5 && fs::exists(path, ec); ++attempt)
          fs::remove_all(path, ec);
      }
      std::fprintf(stderr, "%s: interrupted (signal %d); outputs not yet complete were removed\n",
                   tool, signal);
      std::fflush(stderr);
      ::_exit(130);
    }
  }).detach();
}

RemovedOnInterrupt::RemovedOnInterrupt(const fs::path& path) : path_(path) {
  std::lock_guard<std::mutex> hold(commit_lock());
  registered_paths().insert(path_);
  registered_ = true;
}

void RemovedOnInterrupt::release() {
  if (!registered_) return;
  registered_paths().erase(path_);
  registered_ = false;
}

RemovedOnInterrupt::~RemovedOnInterrupt() {
  std::lock_guard<std::mutex> hold(commit_lock());
  release();
}

} // namespace intusph
