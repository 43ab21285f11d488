// Per-phase constants in small arrays indexed by phase id, read by the inner loops
// (rho0, B, gamma, background pressure X, c0, alpha, nu; thesis 5.44-5.46, 5.50-5.57).
#pragma once

#include "sph/io/params.hpp"
#include "sph/physics/equation_of_state.hpp"

#include <algorithm>
#include <vector>

namespace intusph {

struct PhaseTable {
  std::vector<Phase> phase;
  std::vector<double> alpha; // artificial viscosity coefficient (0 when laminar)
  std::vector<double> nu;    // kinematic viscosity (0 when artificial)
  std::vector<char> gas;     // rho0 below a tenth of the densest phase's: a gas, not a liquid

  explicit PhaseTable(const std::vector<Phase>& phases) : phase(phases) {
    double rho_max = 0;
    for (const auto& ph : phases)
      rho_max = std::max(rho_max, ph.rho0);
    for (const auto& ph : phases) {
      alpha.push_back(ph.viscosity_model == ViscosityModel::Artificial ? ph.viscosity : 0.0);
      nu.push_back(ph.viscosity_model == ViscosityModel::Laminar ? ph.viscosity : 0.0);
      gas.push_back(ph.rho0 < 0.1 * rho_max);
    }
  }
  double pressure(int id, double rho) const {
    return eos_pressure(phase[static_cast<std::size_t>(id)], rho);
  }
  double sound_speed(int id, double rho) const {
    return eos_sound_speed(phase[static_cast<std::size_t>(id)], rho);
  }
  // Particle i's pressure and sound speed from its density: after every change of density
  // (integration, shifting's Taylor correction, a density filter or summation, insertion).
  template <class State> void refresh_pressure(State& s, std::size_t i) const {
    s.p[i] = pressure(s.phase[i], s.rho[i]);
    s.cs[i] = sound_speed(s.phase[i], s.rho[i]);
  }
};

} // namespace intusph
