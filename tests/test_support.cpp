// The suite's clean-up: the temporary folders the tests made (test_support::temp_dir) are
// removed at the end of a run in which every test passed. A run with a failure keeps them and
// names them on stderr, for a look at what the failing test wrote; INTUSPH_KEEP_TEST_DIRS=1
// keeps them always.
#include "test_support.hpp"

#include <catch2/reporters/catch_reporter_event_listener.hpp>
#include <catch2/reporters/catch_reporter_registrars.hpp>

#include <cstdlib>
#include <iostream>
#include <system_error>

namespace {

class TempDirCleanup : public Catch::EventListenerBase {
public:
  using Catch::EventListenerBase::EventListenerBase;

  void testRunEnded(const Catch::TestRunStats& stats) override {
    auto& dirs = test_support::made_temp_dirs();
    if (dirs.empty()) return;
    const bool failed = stats.totals.assertions.failed > 0 || stats.totals.testCases.failed > 0;
    if (failed || std::getenv("INTUSPH_KEEP_TEST_DIRS") != nullptr) {
      std::cerr << "test folders kept" << (failed ? " (a test failed)" : "") << ":";
      for (const auto& dir : dirs)
        std::cerr << ' ' << dir.string();
      std::cerr << '\n';
      return;
    }
    for (const auto& dir : dirs) {
      std::error_code ignored; // (a folder a test removed itself is fine)
      std::filesystem::remove_all(dir, ignored);
    }
    dirs.clear();
  }
};

} // namespace

CATCH_REGISTER_LISTENER(TempDirCleanup)
