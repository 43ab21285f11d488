// intusph-analytic: the thesis's analytic models (Chapters 2-4, Appendix B): single-bubble
// and cell growth, fire curves, the layer expansion model of Chapter 3, the char
// conductivity and protected steel of Chapter 4 with its parametric study, the EN 13381-4
// inverse, the specimen tables, a formulation screener, an explicit calibration and the
// viscosity reconstruction. Each subcommand is a class in analytic/cli/; this file parses,
// runs the chosen one and writes its CSV to standard output or to --output (whole, then
// renamed), mapping errors to the exit status.
#include "analytic/cli/command.hpp"
#include "sph/io/command_line.hpp"
#include "sph/io/error.hpp"
#include "sph/io/input_record.hpp"
#include "sph/io/interrupt_cleanup.hpp"

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace intusph;
using namespace intusph::analytic::cli;

namespace {

void emit(const std::string& text, const std::string& file) {
  if (file.empty()) {
    // Standard output may fail too (a full disk, /dev/full, a closed pipe): exit 4, not 0.
    std::cout << text;
    std::cout.flush();
    if (!std::cout) throw OutputError("standard output: write failed");
    return;
  }
  // A device or pipe (-o /dev/stdout, a FIFO) is written in place: renaming a file over it
  // would replace the device node itself.
  std::error_code status_ec;
  if (std::filesystem::exists(file, status_ec) &&
      !std::filesystem::is_regular_file(file, status_ec)) {
    std::ofstream out(file);
    out << text;
    out.flush();
    if (!out) throw OutputError(file + ": write failed");
    return;
  }
  const std::string temporary = file + ".part";
  RemovedOnInterrupt removed(temporary);
  std::error_code ec;
  {
    std::ofstream out(temporary);
    if (!out) throw OutputError(file + ": cannot write");
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(temporary, ec);
      throw OutputError(file + ": write failed (disk full?); nothing was written");
    }
  }
  {
    std::lock_guard<std::mutex> hold(RemovedOnInterrupt::commit_lock());
    std::filesystem::rename(temporary, file, ec);
    if (!ec) removed.release();
  }
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw OutputError(file + ": cannot be replaced (" + ec.message() + ")");
  }
}

// The provenance line (version, command line, every input file with its SHA-256) goes last in
// the CSV's leading comment block, so the command's own first line (its result) stays first.
std::string with_provenance(const std::string& csv, const std::string& command_line) {
  std::size_t at = 0;
  while (at < csv.size() && csv[at] == '#') {
    const std::size_t end = csv.find('\n', at);
    if (end == std::string::npos) return csv + "\n" + provenance_line(command_line);
    at = end + 1;
  }
  return csv.substr(0, at) + provenance_line(command_line) + csv.substr(at);
}

// -o names a file: refuse a folder (or a path under a missing folder) before any work.
void check_output(const std::string& file) {
  if (file.empty()) return;
  const std::filesystem::path path(file);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(file + ": is a folder; -o expects the name of the CSV file to write");
  const std::filesystem::path parent = path.parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
    throw InputError(file + ": folder " + parent.string() + " does not exist");
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    return; // a device or pipe: written through, never replaced
  // The folder must take a file before the computation runs: a result printed and then lost
  // to an unwritable folder looked like success.
  const std::filesystem::path probe =
      (parent.empty() ? std::filesystem::path(".") : parent) /
      ("." + path.filename().string() + ".probe-" + std::to_string(::getpid()));
  std::FILE* f = std::fopen(probe.c_str(), "w");
  if (!f)
    throw OutputError(file + ": cannot write into " +
                      (parent.empty() ? std::string("the current folder") : parent.string()) +
                      " (" + std::strerror(errno) + ")");
  std::fclose(f);
  std::filesystem::remove(probe, ec);
}

} // namespace

namespace {
int run_main(int argc, char** argv);
}

int main(int argc, char** argv) {
  return intusph::checked_stdout("intusph-analytic", run_main(argc, argv));
}

namespace {
int run_main(int argc, char** argv) {
  clean_up_on_interrupt("intusph-analytic");
  CLI::App app{
      "intusph-analytic: analytic models of intumescent coating expansion and protected steel\n"
      "temperature (thesis Chapters 2-4, Appendix B). Each subcommand writes CSV.\n"
      "Exit status: 0 done, 2 bad input, 3 a computation failed, 4 the output could not be "
      "written,\n"
      "130 interrupted (an -o file is then left as it was)."};
  app.require_subcommand(1);
  std::string output;

  std::string command_line = "intusph-analytic";
  for (int k = 1; k < argc; ++k)
    command_line += std::string(" ") + argv[k];
  Commands commands;
  add_bubble_commands(app, output, command_line, commands);
  add_fire_steel_commands(app, output, command_line, commands);
  add_expansion_commands(app, output, command_line, commands);
  add_study_commands(app, output, command_line, commands);

  if (const auto stop = parse_command_line(app, argc, argv, "intusph-analytic")) return *stop;
  try {
    check_output(output);
    std::ostringstream csv;
    csv.precision(10);
    std::string summary;
    for (const auto& command : commands)
      if (command->chosen()) command->run(csv), summary += command->summary_json();
    // The summary beside the CSV (FILE.json for FILE.csv), written first: the CSV's presence
    // then says that both are complete. A device or pipe gets no companion file.
    std::error_code ec;
    const bool device =
        std::filesystem::exists(output, ec) && !std::filesystem::is_regular_file(output, ec);
    if (!output.empty() && !summary.empty() && !device)
      emit(summary, std::filesystem::path(output).replace_extension(".json").string());
    emit(with_provenance(csv.str(), command_line), output);
    return 0;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "intusph-analytic: error: %s\n", e.what());
    return 4;
  } catch (const InputError& e) {
    std::fprintf(stderr, "intusph-analytic: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "intusph-analytic: failed: %s\n", e.what());
    return 3;
  }
}
} // namespace
