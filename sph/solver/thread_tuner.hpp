// The team size of each step, between one thread and --threads (no SPHysics counterpart: the
// original runs one thread).
//
// On a machine that is not idle, a thread that shares its core with another process runs a
// fraction of the time, and every synchronisation point waits for it: beside one busy
// process, 2 threads ran the 2-D dam break slower than 1 (3.3 s against 2.2 s, waiting
// passively). Every sum runs in an order fixed by the particles alone, so the results are the
// same bits for any team size, and the team can follow the machine without changing the
// answer. The tuner measures the steps it runs: every so often it tries the next size down
// (or back up) for a few steps, and keeps the faster. An idle machine keeps every thread and
// pays only the tries, spaced further apart each time one loses (at most 3 slower steps in
// 25, falling to 3 in 800). Off for distributed runs (a rank's step time includes waiting for
// the others) and with --fixed-threads (benchmarks that quote a thread count).
#pragma once

#include <algorithm>
#include <vector>

namespace intusph {

class ThreadTuner {
public:
  explicit ThreadTuner(int max_threads = 1, bool enabled = false)
      : max_(std::max(max_threads, 1)), enabled_(enabled && max_ > 1) {
    for (int n = max_; n >= 1; n = n > 1 ? n / 2 : 0)
      sizes_.push_back(n); // the ladder: max, max/2, ..., 1
    estimate_.assign(sizes_.size(), -1.0);
  }

  int max_threads() const { return max_; }
  int threads() const { return trying_ >= 0 ? sizes_[std::size_t(trying_)] : current_size(); }
  long steps_below_max() const { return steps_below_max_; }

  // After a step of `seconds` on threads() threads: the team size of the next step.
  int after_step(double seconds) {
    if (!enabled_) return max_;
    if (threads() < max_) ++steps_below_max_;
    if (trying_ >= 0) {
      // A try: its first step is left out (caches and threads warm up), the rest averaged.
      if (++try_steps_ > 1) try_sum_ += seconds;
      if (try_steps_ < kTrySteps) return threads();
      const double tried = try_sum_ / double(kTrySteps - 1);
      const double kept = estimate_[std::size_t(current_)];
      estimate_[std::size_t(trying_)] = tried;
      if (kept > 0 && tried < kFaster * kept) {
        current_ = trying_, interval_ = kFirstInterval; // a change: look again soon
      } else {
        interval_ = std::min(2 * interval_, kLongestInterval);
      }
      trying_ = -1, since_try_ = 0, settle_ = 1;
      return threads();
    }
    if (settle_ > 0) { // the first step back on the kept size is left out too
      --settle_;
    } else {
      double& e = estimate_[std::size_t(current_)];
      e = e < 0 ? seconds : (1.0 - kWeight) * e + kWeight * seconds;
    }
    if (++since_try_ >= interval_ && estimate_[std::size_t(current_)] > 0) {
      // Alternate between the size below and the one above, where there is one.
      const bool down = (tries_++ % 2 == 0 || current_ == 0) && current_ + 1 < int(sizes_.size());
      trying_ = down ? current_ + 1 : current_ - 1;
      try_steps_ = 0, try_sum_ = 0;
    }
    return threads();
  }

private:
  static constexpr int kTrySteps = 4;
  static constexpr long kFirstInterval = 25, kLongestInterval = 800;
  static constexpr double kFaster = 0.97; // a try must beat the kept size by 3 %
  static constexpr double kWeight = 0.25; // of the newest step in the kept size's estimate
  int current_size() const { return sizes_[std::size_t(current_)]; }

  int max_, current_ = 0; // current_: an index into sizes_
  bool enabled_;
  std::vector<int> sizes_;
  std::vector<double> estimate_; // seconds per step on each size (-1: not measured)
  int trying_ = -1, try_steps_ = 0, settle_ = 0;
  long since_try_ = 0, interval_ = kFirstInterval, tries_ = 0, steps_below_max_ = 0;
  double try_sum_ = 0;
};

} // namespace intusph
