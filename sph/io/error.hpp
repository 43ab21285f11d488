// Input errors for every intusph tool.
//
// One exception type carries a complete one-line message (file, line or key, what was
// expected). Tools catch it in main(), print it and exit with status 2, so bad input never
// produces a stack trace or a half-written run directory.
#pragma once

#include <stdexcept>
#include <string>

namespace intusph {

class InputError : public std::runtime_error {
public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// An output that could not be written (a full disk, an unwritable folder): the tools exit
// with status 4, and what stood at the target before is kept (writes go to a temporary name
// and are renamed into place only when complete).
class OutputError : public std::runtime_error {
public:
  explicit OutputError(const std::string& message) : std::runtime_error(message) {}
};

// User input quoted in a message, cut to 80 characters ("..." marks the cut), with control
// characters shown as '?': a 100 kB key or a line of a binary file stays one readable line.
inline std::string echoed(const std::string& text) {
  std::string out = text.size() > 80 ? text.substr(0, 77) + "..." : text;
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  return out;
}

// The bounds check_input_file applies: a table or case file is text a person writes, a
// particle or checkpoint file can be large.
inline constexpr unsigned long long kMaxTextInputBytes = 64ull << 20;      // 64 MiB
inline constexpr unsigned long long kMaxParticleInputBytes = 256ull << 30; // 256 GiB

// Every file a tool reads goes through this first: it must exist, be a regular file (not a
// folder, a device such as /dev/zero, or a pipe, which would be read forever) and hold at
// most `max_bytes`. Throws InputError naming the file, what it was read as and the bound.
void check_input_file(const std::string& file, const std::string& what,
                      unsigned long long max_bytes = kMaxTextInputBytes);

// Levenshtein distance, used to suggest the nearest valid key for a misspelt one.
std::size_t edit_distance(const std::string& a, const std::string& b);

} // namespace intusph
