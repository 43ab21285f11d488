// Command-line parsing under intusph's error policy (README, "Bad input"): --help prints
// and exits 0; any other parse error (unknown option, missing value, a value CLI11's checks
// refuse) is one line naming the option, then exit status 2, as for any bad input. CLI11's
// own exit codes (104-114) and its two-line messages never reach the user.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdio>
#include <optional>

namespace intusph {

// Parses argv into app; returns the exit status when the tool must stop here.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv,
                                             const char* tool) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s (see %s --help)\n", tool, e.what(), tool);
    return 2;
  }
}

} // namespace intusph
