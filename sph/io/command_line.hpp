// Command-line parsing under intusph's error policy (README, "Bad input"): --help prints
// and exits 0; any other parse error (unknown option, missing value, a value CLI11's checks
// refuse) is one line naming the option, then exit status 2, as for any bad input. CLI11's
// own exit codes (104-114) and its two-line messages never reach the user.
#pragma once

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <iostream>

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

namespace intusph {

// A number that must be finite and above zero (times, intervals, steps): NaN and infinity
// pass CLI::PositiveNumber, so this check says what is expected for them too.
inline CLI::Validator finite_positive() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || !(value > 0))
          return "expected a finite number above zero, got " + text;
        return {};
      },
      "POSITIVE");
}

// A finite number of at least zero (densities, masses, heat capacities, delays).
inline CLI::Validator finite_non_negative() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value) || !(value >= 0))
          return "expected a finite number >= 0, got " + text;
        return {};
      },
      "NONNEGATIVE");
}

// A whole number of at least `lower` (counts and intervals). CLI11's range checks print
// their unbounded upper limit as a 300-digit number; this says what is expected instead.
inline CLI::Validator at_least(long lower) {
  return CLI::Validator(
      [lower](std::string& text) -> std::string {
        long value = 0;
        if (!CLI::detail::lexical_cast(text, value) || value < lower)
          return "expected a whole number of at least " + std::to_string(lower) + ", got " + text;
        return {};
      },
      "INT>=" + std::to_string(lower));
}

namespace detail {
// NaN and infinity convert to a double without complaint: refuse them in every number option
// of APP and its subcommands, so no option (including one added later without a check)
// carries them into a computation.
inline void refuse_non_finite_numbers(const CLI::App& app) {
  for (const CLI::Option* option : app.get_options()) {
    if (option->count() == 0 || option->get_type_name().rfind("FLOAT", 0) != 0) continue;
    for (const std::string& text : option->results()) {
      double value = 0;
      if (CLI::detail::lexical_cast(text, value) && !std::isfinite(value))
        throw CLI::ValidationError(option->get_name(), "expected a finite number, got " + text);
    }
  }
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    refuse_non_finite_numbers(*sub);
}
} // namespace detail

// Parses argv into app; returns the exit status when the tool must stop here.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv,
                                             const char* tool) {
  try {
    app.parse(argc, argv);
    detail::refuse_non_finite_numbers(app);
    return std::nullopt;
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::Success&) { // an option that did its job and ends the tool (--list-keys)
    return 0;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: error: %s (see %s --help)\n", tool, e.what(), tool);
    return 2;
  }
}

// Standard output flushed and checked as a tool ends: a write that failed (stdout on a full
// disk, /dev/full) is exit 4 with one line, where it was exit 0 with the output lost.
inline int checked_stdout(const char* tool, int status) {
  errno = 0;
  std::cout.flush();
  const bool failed = !std::cout || std::fflush(stdout) != 0 || std::ferror(stdout);
  if (!failed || status != 0) return status;
  std::fprintf(stderr, "%s: error: standard output: write failed (%s)\n", tool,
               errno ? std::strerror(errno) : "the disk is full or the output closed");
  return 4;
}

} // namespace intusph
