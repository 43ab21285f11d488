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
