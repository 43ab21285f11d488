// Single-bubble growth (Patel 1980, thesis 2.8 and Appendix B).
//
//   dR/dt = R (Pg - Pa - 2 sigma / R) / (4 eta)                                  (2.8, B.3)
//
// with the gas pressure closed in one of three ways:
//   closed            the bubble's gas mass is fixed, isothermal: Pg R^3 = Pg0 R0^3;
//   constant_pressure Pg = Pg0 throughout (an unlimited gas supply);
//   mass_supply       a prescribed mass rate into the bubble (docs/analytic-model.md: B.4 as
//   printed
//                     lost terms); the gas mass m(t) is integrated and the pressure follows
//                     from m / V by the gas's equation of state: isothermal ideal gas,
//                     Pg = (m / V) Rg T / M (equivalently dPg/dt = (Rg T / M) mdot / V
//                     - 3 Pg R'/R), or linear, Pg = c^2 (m / V - rho0) as the SPH gas's
//                     Morris EoS (6.3), for a like-for-like comparison with intusph-sph.
// In 2-D (a cylinder per unit depth) V = pi R^2 and dR/dt = R (Pg - Pa - sigma / R) / (2 eta)
// (radial Stokes flow u = R R'/r: wall stress 2 eta R'/R), the SPH bubble's analogue.
// The cell model of Amon & Denson (1984), thesis 2.9-2.11, surrounds each bubble with a melt
// shell of outer radius S, S^3 = S0^3 + R^3 - R0^3 (2.9 as corrected in docs/analytic-model.md; the
// thesis prints R for R^3), S0 = (3 / (4 pi N))^(1/3) for N nucleation sites per m^3 (2.10),
// and multiplies the growth rate by a shell factor: printed, (S^3 - R^3)/S^3 as 2.11 is
// printed (the thesis's tables come from it), or reciprocal, S^3/(S^3 - R^3), which a
// finite-shell viscous derivation gives. N = 0 is Patel's single bubble. In 2-D the cell is a
// cylinder: N sites per m^2, S0 = (1 / (pi N))^(1/2), S^2 = S0^2 + R^2 - R0^2.
// Integrated with Boost.Odeint's adaptive Dormand-Prince 5(4) (error-controlled) or, as the
// thesis did, fixed-step fourth-order Runge-Kutta at 1e-6 s.
#pragma once

#include <string>
#include <vector>

namespace intusph::analytic {

enum class GasClosure { Closed, ConstantPressure, MassSupply };
enum class GasEos { IdealGas, Linear };
enum class Integrator { Adaptive, FixedRk4 };
enum class ShellFactor { Printed, Reciprocal };

struct BubbleParameters {
  double R0 = 0.01;             // initial radius, m
  double Pg0 = 1.35 * 101325.0; // initial gas pressure, Pa
  double Pa = 101325.0;         // ambient pressure, Pa
  double eta = 4000.0;          // melt viscosity, Pa s
  double sigma = 0.028;         // surface tension, N/m
  GasClosure closure = GasClosure::Closed;
  // mass_supply: total mass added over [0, supply_time] at a constant rate
  double supply_mass = 0.0;  // kg
  double supply_time = 0.0;  // s
  double supply_start = 0.0; // s: the supply runs over [supply_start, supply_start + supply_time]
  GasEos gas_eos = GasEos::IdealGas;
  double gas_sound_speed = 30.0; // linear EoS: c, m/s
  double gas_rho0 = 1.9;         // linear EoS: rho0, kg/m^3
  double initial_gas_mass = 0.0; // kg (kg/m in 2-D); 0: from Pg0 and R0 by the EoS
  int dimension = 3;
  double gas_temperature = 293.15; // K
  double molar_mass = 0.029;       // kg/mol (air; 0.044 for CO2)
  double cell_density = 0.0;       // nucleation sites per m^3 (m^2 in 2-D); 0: single bubble
  ShellFactor shell_factor = ShellFactor::Printed;

  double initial_shell_radius() const; // S0 of 2.10 (its cylinder in 2-D)
};

struct BubbleSample {
  double t, R, Pg, dRdt;
  double S;         // outer shell radius (cell model), 0 for a single bubble
  double expansion; // cell volume over its initial volume, (S / S0)^D (1 for a single bubble)
};

struct BubbleRun {
  std::vector<BubbleSample> samples;
};

// Samples at every output_interval from 0 to end_time (inclusive).
BubbleRun integrate_bubble(const BubbleParameters& p, double end_time, double output_interval,
                           Integrator integrator, double fixed_step = 1e-6,
                           double tolerance = 1e-10);

GasClosure parse_closure(const std::string& name); // throws InputError
ShellFactor parse_shell_factor(const std::string& name);

// The growth law both analytic paths use (this single bubble and the coating's cells of
// expansion.hpp): Amon & Denson's cell model on Patel's equation, as a strain rate
//   d(ln R)/dt = (Pg - Pa - d' sigma / R) / (2 d' eta) * shell,
// d' = 2 in 3-D (2.8), 1 in 2-D. `melt` is S^D - R^D = S0^D - R0^D in D dimensions (the melt
// is incompressible, 2.9; in 2-D a cylindrical cell per unit depth, derived in
// docs/coating-expansion.md); 0 means no shell (a single bubble, shell factor 1). The reciprocal
// factor S^D / (S^D - R^D) is what the creeping radial flow u = R^(D-1) R' / r^(D-1) in a shell
// of finite S gives in both dimensions.
inline double amon_denson_shell(double R, double melt, ShellFactor form, int dimension = 3) {
  if (melt <= 0) return 1.0;
  const double SD = melt + (dimension == 2 ? R * R : R * R * R);
  return form == ShellFactor::Printed ? melt / SD : SD / melt;
}
inline double amon_denson_strain_rate(double Pg, double Pa, double sigma, double eta, double R,
                                      double melt, ShellFactor form, int dimension = 3) {
  const double laplace = (dimension == 2 ? 1.0 : 2.0) * sigma / R;
  const double viscous = dimension == 2 ? 2.0 * eta : 4.0 * eta;
  return (Pg - Pa - laplace) / viscous * amon_denson_shell(R, melt, form, dimension);
}

} // namespace intusph::analytic
