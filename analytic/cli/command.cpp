#include "analytic/cli/command.hpp"

#include "sph/io/command_line.hpp"
#include "sph/io/error.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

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

void FireEngineerFlags::add_to(CLI::App* app, bool dft, bool section_factor, bool end) {
  has_dft_ = dft, has_section_factor_ = section_factor, has_end_ = end;
  const auto units = [](std::map<std::string, double> table, const std::string& unit) {
    return CLI::AsNumberWithUnit(std::move(table), CLI::AsNumberWithUnit::CASE_SENSITIVE, unit);
  };
  if (dft)
    app->add_option("--dft", dft_mm,
                    "dry film thickness, mm; or with its unit: 1mm, 1000um, 0.1cm, 0.001m "
                    "(default 1; 0.05-20 mm unless --force)")
        ->transform(units({{"mm", 1.0}, {"um", 1e-3}, {"cm", 10.0}, {"m", 1000.0}}, "LENGTH"))
        ->check(finite_positive());
  if (section_factor)
    app->add_option("--section-factor", section_factor_per_m,
                    section_factor_per_m > 0
                        ? "section factor Ap/V, 1/m (default 200; 10-1000 unless --force)"
                        : "section factor Ap/V, 1/m, in place of the plate thickness (10-1000 "
                          "unless --force)")
        ->check(finite_positive());
  if (end)
    app->add_option("--end", end_s,
                    "end time, s; or with its unit: 120min, 2h (default " +
                        std::to_string(static_cast<long>(end_s)) +
                        " s; at most 6 h unless --force)")
        ->transform(units({{"s", 1.0}, {"min", 60.0}, {"h", 3600.0}}, "TIME"))
        ->check(finite_positive());
  app->add_flag("--force", force,
                "accept a DFT, section factor or duration outside the plausible "
                "ranges");
}

void FireEngineerFlags::check() const {
  const auto refuse = [&](const std::string& text) {
    throw InputError(text + " (give --force to run it anyway)");
  };
  if (force) return;
  char text[320];
  if (has_dft_ && (dft_mm < 0.05 || dft_mm > 20.0)) {
    std::snprintf(
        text, sizeof text, "--dft: %g mm is outside the 0.05-20 mm of an intumescent coating%s",
        dft_mm, dft_mm < 0.05 ? " (a bare number is in mm: 1 mm is --dft 1, or --dft 0.001m)" : "");
    refuse(text);
  }
  // (0: not given where it is optional)
  if (has_section_factor_ && section_factor_per_m > 0 &&
      (section_factor_per_m < 10.0 || section_factor_per_m > 1000.0)) {
    std::snprintf(text, sizeof text,
                  "--section-factor: %g 1/m is outside the 10-1000 1/m of steel sections",
                  section_factor_per_m);
    refuse(text);
  }
  if (has_end_ && end_s > 6 * 3600.0) {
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
