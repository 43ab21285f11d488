// The subcommands of intusph-analytic, one class each: the constructor declares its options
// on the CLI11 app, run() computes and writes its CSV into the stream main() then writes
// whole (emit). The shared pieces: the material-data flags, number lists and the row limit.
#pragma once

#include "analytic/coated_steel.hpp"
#include "analytic/coating.hpp"

#include <CLI/CLI.hpp>

#include <map>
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
  // A JSON summary of the result, written beside an -o file (FILE.json); "" for none.
  virtual std::string summary_json() const { return ""; }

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

// The fire engineer's quantities, with one meaning in every subcommand:
//   --dft              a length in mm; a unit may be written on it (1, 1mm, 1000um, 0.1cm, 0.001m)
//   --section-factor   Ap/V in 1/m
//   --end              a time in s; a unit may be written on it (7200, 120min, 2h)
// and, unless --force, each refused outside what a fire test could mean: DFT 0.05-20 mm,
// section factor 10-1000 1/m, at most 6 h of fire (a DFT of 0.001 "mm" is a DFT given in m).
struct FireEngineerFlags {
  double dft_mm = 1.0, section_factor_per_m = 200.0, end_s = 7200.0;
  bool force = false;
  // Declares the options this command takes (an --end default of its own: end_s; a
  // section_factor_per_m of 0 makes --section-factor optional, in place of a plate).
  void add_to(CLI::App* app, bool dft, bool section_factor, bool end);
  // The range checks, after parsing (InputError naming the flag).
  void check() const;
  double dft_m() const { return dft_mm * 1e-3; }

private:
  bool has_dft_ = false, has_section_factor_ = false, has_end_ = false;
};

// --layer-rate step|mean (coated_steel.hpp, LayerRate): `name` holds the default, which the
// help line states.
void add_layer_rate_option(CLI::App* app, std::string& name);

// A positive time option in s that also takes its unit (0.5ms, 90s, 120min, 2h): the one
// spelling of a time in every subcommand. `text` is the help line without the units.
CLI::Option* add_time_option(CLI::App* app, const std::string& name, double& seconds,
                             const std::string& text);

// "a,b,c" as positive finite numbers; `flag` names the option in the error.
std::vector<double> parse_list(const std::string& text, const std::string& flag);

// "0.4,0.8mm,1200um" as DFTs in mm (a bare number is mm; um, cm and m convert), and
// "333,200" as section factors in 1/m; each refused outside 0.05-20 mm or 10-1000 1/m as
// FireEngineerFlags::check does, unless `force`.
std::vector<double> parse_dft_list_mm(const std::string& text, const std::string& flag, bool force);
std::vector<double> parse_section_factor_list(const std::string& text, const std::string& flag,
                                              bool force);

// A time series is written whole before it is renamed into place: refuse one of more than 10
// million rows (a mistyped --end or --every) before spending memory on it.
void limit_rows(double span, double step, const char* options);

} // namespace intusph::analytic::cli
