// Helpers shared by the test files: temporary directories and running a tool binary.
#pragma once

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace test_support {

// The folders temp_dir made in this process. The listener in test_support.cpp removes them when
// the run ends with every test passed, and keeps (and names) them when one failed or where
// INTUSPH_KEEP_TEST_DIRS is set.
inline std::vector<std::filesystem::path>& made_temp_dirs() {
  static std::vector<std::filesystem::path> dirs;
  return dirs;
}

inline std::filesystem::path temp_dir(const std::string& tag) {
  auto dir = std::filesystem::temp_directory_path() /
             ("intusph-test-" + tag + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto& made = made_temp_dirs();
  if (std::find(made.begin(), made.end(), dir) == made.end()) made.push_back(dir);
  return dir;
}

struct CommandResult {
  int status = -1;
  std::string output; // stdout and stderr together
};

inline CommandResult run(const std::string& command) {
  CommandResult result;
  FILE* pipe = ::popen((command + " 2>&1").c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe))
    result.output += buffer.data();
  const int raw = ::pclose(pipe);
  result.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return result;
}

// A plain copy of a reference file that may be stored gzip-compressed (NAME or NAME.gz), in
// `dir`; returns its path.
inline std::filesystem::path plain_copy(const std::filesystem::path& file,
                                        const std::filesystem::path& dir) {
  std::filesystem::path gz = file;
  gz += ".gz";
  const std::filesystem::path out = dir / file.filename();
  if (std::filesystem::exists(gz)) {
    if (run("gzip -dc '" + gz.string() + "' > '" + out.string() + "'").status != 0) return {};
  } else {
    std::filesystem::copy_file(file, out, std::filesystem::copy_options::overwrite_existing);
  }
  return out;
}

inline void write_file(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// An intusph-analytic output less its provenance line (which names the command line), for
// comparing what two spellings of one input computed.
inline std::string without_provenance(const std::string& csv) {
  std::string out;
  std::istringstream lines(csv);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("# provenance: ", 0) != 0) out += line + "\n";
  return out;
}

#if defined(INTUSPH_GEN_EXE) && defined(INTUSPH_SPH_EXE)
// Generates case_file into run_dir and runs the solver on it with solver_args: the result of
// the generator if it failed, else the solver's.
inline CommandResult generate_and_solve(const std::filesystem::path& case_file,
                                        const std::filesystem::path& run_dir,
                                        const std::string& solver_args = "") {
  const CommandResult generated = run(std::string(INTUSPH_GEN_EXE) + " '" + case_file.string() +
                                      "' -o '" + run_dir.string() + "'");
  if (generated.status != 0) return generated;
  return run(std::string(INTUSPH_SPH_EXE) + " '" + run_dir.string() + "' --quiet " + solver_args);
}

// As generate_and_solve, with intusph-gen options (`--set KEY=VALUE ...`) as well.
inline CommandResult generate_and_run(const std::filesystem::path& case_file,
                                      const std::filesystem::path& run_dir,
                                      const std::string& sets = "",
                                      const std::string& solver_args = "") {
  const CommandResult generated = run(std::string(INTUSPH_GEN_EXE) + " '" + case_file.string() +
                                      "' -o '" + run_dir.string() + "' " + sets);
  if (generated.status != 0) return generated;
  return run(std::string(INTUSPH_SPH_EXE) + " '" + run_dir.string() + "' --quiet " + solver_args);
}
#endif

#ifdef INTUSPH_SOURCE_DIR
// A shipped case: cases/NAME/case.yaml.
inline std::filesystem::path case_file(const std::string& name) {
  return std::filesystem::path(INTUSPH_SOURCE_DIR) / "cases" / name / "case.yaml";
}
#endif

} // namespace test_support
