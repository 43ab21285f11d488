// Protected steel temperature by EN 1993-1-2 (thesis 4.8-4.11), the calculation fire
// engineers use daily, with the coating's conductivity constant or tabulated against its
// temperature.
//
//   dTs = (Tg - Ts) (Ap/V) / (R c_a rho_a (1 + phi/3)) dt - (e^(phi/10) - 1) dTg,  dTs >= 0
//   phi = c_p rho_p d_p (Ap/V) / (c_a rho_a)
// with R = d_p / lambda_p (4.8, EN 1993-1-2 eq. 4.27) or R = 1/h + d_p / lambda_p with
// h = h_conv + e sigma (Tg^2 + Ts^2)(Tg + Ts) (4.9-4.11, the fire-side resistance the thesis
// adds). Steel specific heat c_a(T) from EN 1993-1-2 3.4.1.2; rho_a = 7850 kg/m^3.
#pragma once

#include "materials/fire_curves.hpp"

#include <string>
#include <vector>

namespace intusph::materials {

double steel_specific_heat(double T_celsius); // EN 1993-1-2, J/(kg K), 20..1200 C

// Coating conductivity: constant, or linear interpolation in a (T_C, lambda) table.
struct Conductivity {
  double constant = 0.1;
  XyTable table; // T_C -> lambda, W/(m K); empty: the constant
  double at(double T_celsius) const;
  static Conductivity from_csv(const std::string& file);
};

struct SteelProblem {
  double section_factor = 200.0; // Ap/V, 1/m
  double thickness = 0.001;      // coating d_p, m
  double coating_density = 0.0;  // rho_p, kg/m^3 (0: heat capacity neglected, phi = 0)
  double coating_specific_heat = 1000.0;
  Conductivity conductivity;
  bool fire_side_resistance = false; // 4.9 instead of 4.8
  double h_conv = 25.0, emissivity = 0.7;
  double T0 = 20.0;
  double dt = 10.0;       // s (EN 1993-1-2 allows up to 30 s)
  double end = 7200.0;    // s
  bool hold_last = false; // a tabulated fire shorter than `end` holds its last temperature
};

struct SteelSample {
  double t, Tg, Ts;
};

std::vector<SteelSample> protected_steel(const SteelProblem& problem, const FireCurve& fire);

// First time the steel reaches T_limit (linear in time between steps), or < 0 if never.
double time_to_reach(const std::vector<SteelSample>& history, double T_limit);

} // namespace intusph::materials
