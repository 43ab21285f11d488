#include "analytic/cli/command.hpp"

#include "sph/io/command_line.hpp"
#include "sph/io/error.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>

namespace intusph::analytic::cli {

void CoatingFlags::add_to(CLI::App* app) {
  app->add_option("--coating", coating,
                  "coating properties YAML (default analytic/data/coating.yaml)");
  app->add_option(
      "--tga", tga,
      "CSV temperature_C,fraction_converted (default analytic/data/tga_conversion.csv)");
  app->add_option("--viscosity", viscosity,
                  "CSV temperature_C,viscosity_Pa_s (default analytic/data/viscosity.csv)");
  app->add_option(
      "--surface-tension", surface_tension,
      "CSV temperature_C,surface_tension_N_per_m (default analytic/data/surface_tension.csv)");
  app->add_option("--viscosity-scale", viscosity_scale,
                  "multiply the viscosity curve by this (default 1)")
      ->check(finite_positive());
  app->add_option("--profile", profile,
                  "temperature profile through the coating: upper | realistic | lower (Fig. 3.7)");
  app->add_option("--shell-factor", shell,
                  "cell growth factor: printed (2.11 as printed) | reciprocal");
}

CoatingData CoatingFlags::load() const {
  CoatingData c = CoatingData::load(coating, tga, viscosity, surface_tension);
  if (!(viscosity_scale > 0)) throw InputError("--viscosity-scale: expected a positive factor");
  c.viscosity_scale = viscosity_scale;
  if (!profile.empty()) c.profile = parse_profile(profile);
  if (!shell.empty()) c.shell_factor = parse_shell_factor(shell);
  return c;
}

namespace {
// A value with an optional unit on it ("1", "1000um", "2h"), in the table's base unit; empty
// where the number is not a whole positive finite token or the unit is not in the table.
using UnitTable = std::map<std::string, double>;
const UnitTable kMillimetres{{"", 1.0}, {"mm", 1.0}, {"um", 1e-3}, {"cm", 10.0}, {"m", 1000.0}};
const UnitTable kSeconds{{"", 1.0}, {"ms", 1e-3}, {"s", 1.0}, {"min", 60.0}, {"h", 3600.0}};

std::optional<double> with_unit(const std::string& text, const UnitTable& units) {
  double number = 0;
  const char* begin = text.c_str();
  const auto [end, error] = std::from_chars(begin, begin + text.size(), number);
  const auto unit = units.find(std::string(end, begin + text.size()));
  if (error != std::errc() || unit == units.end() || !std::isfinite(number) || !(number > 0))
    return std::nullopt;
  return number * unit->second;
}

// CLI11's transform of such a value into the base unit, with our own message (CLI11's unit
// transform says "inf unit not recognized", not what the option expects).
CLI::Validator unit_transform(const UnitTable& units, const std::string& expected,
                              const std::string& name) {
  return CLI::Validator(
      [&units, expected](std::string& value) -> std::string {
        const auto converted = with_unit(value, units);
        if (!converted) return "expected " + expected + ", got " + echoed(value);
        char text[64];
        std::snprintf(text, sizeof text, "%.17g", *converted);
        value = text;
        return "";
      },
      name);
}

// The plausibility ranges of a fire test (see command.hpp), refused unless --force.
[[noreturn]] void refuse(const std::string& text) {
  throw InputError(text + " (give --force to run it anyway)");
}
void check_dft_mm(double mm, const std::string& flag) {
  if (mm >= 0.05 && mm <= 20.0) return;
  char text[320];
  std::snprintf(
      text, sizeof text, "%s: %g mm is outside the 0.05-20 mm of an intumescent coating%s",
      flag.c_str(), mm,
      mm < 0.05
          ? (" (a bare number is in mm: 1 mm is " + flag + " 1, or " + flag + " 0.001m)").c_str()
          : "");
  refuse(text);
}
void check_section_factor(double per_m, const std::string& flag) {
  if (per_m >= 10.0 && per_m <= 1000.0) return;
  char text[200];
  std::snprintf(text, sizeof text, "%s: %g 1/m is outside the 10-1000 1/m of steel sections",
                flag.c_str(), per_m);
  refuse(text);
}
} // namespace

void FireEngineerFlags::add_to(CLI::App* app, bool dft, bool section_factor, bool end) {
  has_dft_ = dft, has_section_factor_ = section_factor, has_end_ = end;
  if (dft)
    app->add_option("--dft", dft_mm,
                    "dry film thickness, mm; or with its unit: 1mm, 1000um, 0.1cm, 0.001m "
                    "(default 1; 0.05-20 mm unless --force)")
        ->transform(unit_transform(kMillimetres,
                                   "a thickness above zero in mm, or with its unit (1mm, "
                                   "1000um, 0.1cm, 0.001m)",
                                   "LENGTH"));
  if (section_factor)
    app->add_option("--section-factor", section_factor_per_m,
                    section_factor_per_m > 0
                        ? "section factor Ap/V, 1/m (default 200; 10-1000 unless --force)"
                        : "section factor Ap/V, 1/m, in place of the plate thickness (10-1000 "
                          "unless --force)")
        ->check(finite_positive());
  if (end)
    add_time_option(app, "--end", end_s,
                    "end time (default " + std::to_string(static_cast<long>(end_s)) +
                        " s; at most 6 h unless --force)");
  app->add_flag("--force", force,
                "accept a DFT, section factor or duration outside the plausible "
                "ranges");
}

void add_layer_rate_option(CLI::App* app, std::string& name) {
  app->add_option("--layer-rate", name,
                  "heating rate each coating layer reads its conductivity at: mean (since the "
                  "start; independent of the step) or step (the thesis's 4.14, which makes the "
                  "result depend on the step) (default " +
                      name + ")")
      ->check(CLI::IsMember({"step", "mean"}));
}

CLI::Option* add_time_option(CLI::App* app, const std::string& name, double& seconds,
                             const std::string& text) {
  return app->add_option(name, seconds, text + "; s, or with its unit: 0.5ms, 90s, 120min, 2h")
      ->transform(unit_transform(
          kSeconds, "a time above zero in s, or with its unit (0.5ms, 90s, 120min, 2h)", "TIME"));
}

void FireEngineerFlags::check() const {
  if (force) return;
  if (has_dft_) check_dft_mm(dft_mm, "--dft");
  // (0: not given where it is optional)
  if (has_section_factor_ && section_factor_per_m > 0)
    check_section_factor(section_factor_per_m, "--section-factor");
  if (has_end_ && end_s > 6 * 3600.0) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "--end: %g s (%.3g h) is longer than the 6 h a fire test lasts", end_s,
                  end_s / 3600.0);
    refuse(text);
  }
}

std::vector<double> parse_list(const std::string& text, const std::string& flag) {
  std::vector<double> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0' || !(v > 0) || !std::isfinite(v))
      throw InputError(flag + ": expected positive numbers separated by commas, got '" + item +
                       "'");
    out.push_back(v);
  }
  if (out.empty()) throw InputError(flag + ": expected at least one value");
  return out;
}

std::vector<double> parse_dft_list_mm(const std::string& text, const std::string& flag,
                                      bool force) {
  std::vector<double> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) {
    const auto mm = with_unit(item, kMillimetres);
    if (!mm)
      throw InputError(flag + ": expected thicknesses in mm (or with a unit: 1mm, 1000um, " +
                       "0.1cm, 0.001m) separated by commas, got '" + echoed(item) + "'");
    if (!force) check_dft_mm(*mm, flag);
    out.push_back(*mm);
  }
  if (out.empty()) throw InputError(flag + ": expected at least one value");
  return out;
}

std::vector<double> parse_section_factor_list(const std::string& text, const std::string& flag,
                                              bool force) {
  std::vector<double> out = parse_list(text, flag);
  if (!force)
    for (double v : out)
      check_section_factor(v, flag);
  return out;
}

void limit_rows(double span, double step, const char* options) {
  if (span / step > 1e7) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "%s: %.3g rows asked for, more than the 10 million an output may hold", options,
                  span / step);
    throw InputError(text);
  }
}

} // namespace intusph::analytic::cli
