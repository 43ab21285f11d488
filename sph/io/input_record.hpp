// The input files a run of a tool has read, with their SHA-256, for the provenance line every
// data file it writes carries (the command line, the version and these hashes: a user can
// check with sha256sum that a result came from the data it names). The CSV and YAML readers
// record each file they open; the record lasts for the process.
#pragma once

#include <string>
#include <vector>

namespace intusph {

struct RecordedInput {
  std::string path;   // as the reader was given it
  std::string sha256; // lower-case hex; "unreadable" when the file could not be hashed
};

// Records `path` (once: a second read of the same path is not listed twice). Thread-safe.
void record_input_file(const std::string& path);

// The files recorded so far, in the order first read.
std::vector<RecordedInput> recorded_inputs();

// The SHA-256 of a file's bytes as lower-case hex; empty when it cannot be read.
std::string sha256_of_file(const std::string& path);

// "# provenance: TOOL VERSION (commit C); command: ...; inputs: PATH sha256 HEX, ..." as one
// line with its newline: the line the analytic tool writes into every CSV.
std::string provenance_line(const std::string& command_line);

} // namespace intusph
