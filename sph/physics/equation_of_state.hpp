// Equations of state, per phase (replaces SPHysics EoS_Tait, EoS_Morris, EoS_IdealGas).
//
// Thesis 5.44-5.45 (Tait with background pressure X, gamma 7 for liquid and 1.4 for gas),
// 5.46 and 6.3 (Morris, gamma = 1). The ideal gas here is isothermal, p = B rho / rho0 + X,
// since intusph carries no thermal energy; SPHysics's EoS 2 integrated an energy equation.
// B is stored per phase: rho0 c0^2 / gamma for Tait and the ideal gas, rho0 c0^2 for Morris,
// so that every form reads p = B f(rho / rho0) + X.
#pragma once

#include "sph/io/params.hpp"

#include <cmath>

namespace intusph {

inline double tait_B(double rho0, double sound_speed, double gamma) {
  return rho0 * sound_speed * sound_speed / gamma;
}

inline double phase_B(EosType eos, double rho0, double sound_speed, double gamma) {
  return eos == EosType::Morris ? rho0 * sound_speed * sound_speed
                                : tait_B(rho0, sound_speed, gamma);
}

inline double eos_pressure(const Phase& phase, double rho) {
  if (phase.reservoir) return phase.reservoir_pressure; // a pressure reservoir (orifice case)
  const double ratio = rho / phase.rho0;
  switch (phase.eos) {
  case EosType::Tait:
    return phase.B * (std::pow(ratio, phase.gamma) - 1.0) + phase.background_pressure;
  case EosType::Morris:
    return phase.B * (ratio - 1.0) + phase.background_pressure;
  case EosType::IdealGas:
    return phase.B * ratio + phase.background_pressure;
  }
  return 0.0;
}

// Density at which the phase has pressure p (used for hydrostatic initial states).
inline double eos_density(const Phase& phase, double p) {
  const double excess = (p - phase.background_pressure) / phase.B;
  switch (phase.eos) {
  case EosType::Tait:
    return phase.rho0 * std::pow(1.0 + excess, 1.0 / phase.gamma);
  case EosType::Morris:
    return phase.rho0 * (1.0 + excess);
  case EosType::IdealGas:
    return phase.rho0 * excess;
  }
  return phase.rho0;
}

// Local sound speed c = sqrt(dp/drho), used by the time-step limit and artificial viscosity.
inline double eos_sound_speed(const Phase& phase, double rho) {
  switch (phase.eos) {
  case EosType::Tait:
    return phase.sound_speed * std::pow(rho / phase.rho0, 0.5 * (phase.gamma - 1.0));
  case EosType::Morris:
  case EosType::IdealGas:
    return phase.sound_speed;
  }
  return phase.sound_speed;
}

} // namespace intusph
