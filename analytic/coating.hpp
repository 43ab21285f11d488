// Material data of an intumescent coating for the analytic model (thesis Chapter 3.3 and
// 4.3): the TGA mass-conversion curve (Fig. 3.1), the melt viscosity (Fig. 3.5) and surface
// tension (Fig. 3.2) against temperature, and the scalar properties of coating.yaml. The
// defaults live in analytic/data/, each file saying where its values come from; a user
// replaces any of them with flags (--tga, --viscosity, --surface-tension, --coating).
#pragma once

#include "analytic/bubble_growth.hpp"
#include "materials/data_dir.hpp"
#include "materials/xy_table.hpp"

#include <string>

namespace intusph::analytic {

enum class TemperatureProfile { Upper, Realistic, Lower };

struct CharModel {                 // 4.1-4.7
  double solid_conductivity = 0.5; // W/(m K)
  double bubble_diameter = 3.5e-3; // m at full expansion
  double gas_emissivity = 1.0;
};

struct CoatingData {
  std::string name; // for tables and the screener (coating.yaml's name, or its file stem)
  materials::XyTable conversion;      // T_C -> fraction converted to gas, 0..1
  materials::XyTable viscosity;       // T_C -> Pa s (interpolated in log10)
  materials::XyTable surface_tension; // T_C -> N/m
  double viscosity_scale = 1.0;
  double gas_retained = 1.0; // fraction of the converted mass that stays in the bubbles (3.2: all)
  double density = 1300.0;
  double specific_heat = 1500.0;
  double gas_molar_mass = 0.030;
  double ambient_pressure = 101325.0;
  double sites_in_plane = 3600.0;
  double plane_area = 0.01;
  int layers = 10;
  double initial_radius_fraction = 0.1;
  // The cells' geometry where a run sets it (intusph-analytic expansion --dimension,
  // --nucleation-density, --R0: the SPH coating's inputs): D = 2 makes each cell a cylinder
  // per unit depth; a density > 0 (sites per m^D) replaces sites_in_plane / plane_area per
  // layer; an initial radius > 0 replaces initial_radius_fraction S0.
  int dimension = 3;
  double nucleation_density = 0.0;
  double initial_radius = 0.0;
  ShellFactor shell_factor = ShellFactor::Printed;
  TemperatureProfile profile = TemperatureProfile::Realistic;
  CharModel char_model;
  double fire_convection = 25.0, fire_emissivity = 0.7;
  double cone_emissivity = 0.9, cone_convection = 10.0, cone_ambient = 20.0, cone_time_shift = 0.0;

  double eta(double T_celsius) const { return viscosity_scale * viscosity.at_log(T_celsius); }
  double sigma(double T_celsius) const { return surface_tension.at(T_celsius); }

  // The shipped defaults (data_dir: analytic/data, or $INTUSPH_DATA), overridden by the
  // files given (empty: keep the default).
  // coating.yaml may name its own tga / viscosity / surface_tension files (relative to it);
  // the flags' files win over both.
  static CoatingData load(const std::string& coating_yaml, const std::string& tga_csv,
                          const std::string& viscosity_csv, const std::string& surface_tension_csv);
};

using materials::default_data_dir;
TemperatureProfile parse_profile(const std::string& name);
const char* to_string(TemperatureProfile profile);

// Temperature at xi through the coating (0 at the steel, 1 at the exposed surface) for the
// three profiles of Figure 3.7, T = Ts + (Tsurf - Ts) xi^n: n = 1 (upper bound: linear),
// 2 (realistic: the gradient steepens towards the fire as the conductivity falls), 4 (lower).
double profile_temperature(TemperatureProfile profile, double T_steel, double T_surface, double xi);

} // namespace intusph::analytic
