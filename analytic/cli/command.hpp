// The subcommands of intusph-analytic, one class each: the constructor declares its options
// on the CLI11 app, run() computes and writes its CSV into the stream main() then writes
// whole (emit). The shared pieces: the material-data flags, number lists and the row limit.
#pragma once

#include "analytic/coating.hpp"

#include <CLI/CLI.hpp>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace intusph::analytic::cli {

class Command {
public:
  virtual ~Command() = default;
  bool chosen() const { return app_->parsed(); }
  virtual void run(std::ostringstream& csv) = 0;

protected:
  CLI::App* app_ = nullptr;
};

using Commands = std::vector<std::unique_ptr<Command>>;

// Each adds its subcommands to `app` (in the order of --help); -o binds to `output`, and
// `command_line` is the invocation a written data file records in its header.
void add_bubble_commands(CLI::App& app, std::string& output, const std::string& command_line,
                         Commands& commands);
void add_fire_steel_commands(CLI::App& app, std::string& output, const std::string& command_line,
                             Commands& commands);
void add_expansion_commands(CLI::App& app, std::string& output, const std::string& command_line,
                            Commands& commands);
void add_study_commands(CLI::App& app, std::string& output, const std::string& command_line,
                        Commands& commands);

// The material-data flags every coating command takes.
struct CoatingFlags {
  std::string coating, tga, viscosity, surface_tension, profile, shell;
  double viscosity_scale = 1.0;
  void add_to(CLI::App* app);
  CoatingData load() const;
};

// "a,b,c" as positive finite numbers; `flag` names the option in the error.
std::vector<double> parse_list(const std::string& text, const std::string& flag);

// A time series is written whole before it is renamed into place: refuse one of more than 10
// million rows (a mistyped --end or --every) before spending memory on it.
void limit_rows(double span, double step, const char* options);

} // namespace intusph::analytic::cli
