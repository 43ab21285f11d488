// Ctrl-C and SIGTERM during a run: the first lets the step finish and a checkpoint and summary
// be written (the run then ends as "interrupted", to continue with --restart). A second one
// within a second of the first is taken for the same request (a double press, or the signal
// reaching the process twice, from the terminal and from mpirun) and ignored; a later one (a
// step that does not finish, or a user who will not wait) ends the process at once, saying so.
#pragma once

#include <atomic>
#include <csignal>
#include <ctime>
#include <unistd.h>

namespace intusph {

inline std::atomic<bool>& stop_requested() {
  static std::atomic<bool> requested{false};
  return requested;
}

// When the first request came (CLOCK_MONOTONIC, ns): read and written in the handler only.
inline std::atomic<long long>& first_stop_ns() {
  static std::atomic<long long> when{0};
  return when;
}

// Whether this process says so on stderr (under MPI rank 0 speaks for all).
inline std::atomic<bool>& announce_stops() {
  static std::atomic<bool> announce{true};
  return announce;
}

extern "C" inline void request_stop(int signal) {
  timespec now{}; // clock_gettime and write are async-signal-safe
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  const long long t = static_cast<long long>(now.tv_sec) * 1000000000LL + now.tv_nsec;
  if (!stop_requested().exchange(true)) {
    first_stop_ns() = t;
    static const char first[] =
        "intusph-sph: interrupted: finishing the step, then a checkpoint and summary.json "
        "(another Ctrl-C more than a second from now stops at once, without them)\n";
    if (announce_stops() && ::write(STDERR_FILENO, first, sizeof first - 1) < 0) {
      // the message is a courtesy; the stop goes ahead without it
    }
    return;
  }
  if (t - first_stop_ns() < 1000000000LL) return;
  static const char message[] =
      "intusph-sph: interrupted again: stopping at once, without a checkpoint or summary\n";
  if (announce_stops() && ::write(STDERR_FILENO, message, sizeof message - 1) < 0) {
    // nothing more can be done from a signal handler
  }
  std::signal(signal, SIG_DFL);
  std::raise(signal);
}

inline void catch_stop_signals() {
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
}

} // namespace intusph
