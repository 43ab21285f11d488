// Bubble tracking (thesis 6.8; the post-processing the thesis did on SPHysics's PART files,
// done in the solver): the tracked gas phase's mass, volume and centre of mass, and the
// bubble's radius measured two ways. Gas insertion (6.6) feeds the bubble at the same centre,
// from the same moments.
#pragma once

#include "sph/physics/cell_list.hpp"
#include "sph/physics/free_surface.hpp"
#include "sph/physics/kernels.hpp"
#include "sph/physics/particle_state.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace intusph {

// Mass, volume (sum of m / rho) and centre of mass of a phase's active particles.
template <int Dim> struct PhaseMoments {
  double mass = 0, volume = 0;
  std::array<double, Dim> centre{}; // of mass; zero when the phase has no particle
  std::size_t count = 0;
  double particle_mass = 0; // the mass of the phase's last particle (insertion copies it)
};

// The sums run in id order, so the moments (and the insertion placed from them) do not
// depend on the particles' order in memory, nor on how a distributed run holds them.
template <int Dim, class Real>
PhaseMoments<Dim> phase_moments(const ParticleState<Dim, Real>& s, int phase) {
  PhaseMoments<Dim> m;
  std::vector<std::size_t> members;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.kind[i] == kFluid && s.phase[i] == phase) members.push_back(i);
  std::sort(members.begin(), members.end(),
            [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
  for (std::size_t i : members) {
    m.particle_mass = s.mass[i];
    m.mass += s.mass[i];
    m.volume += s.mass[i] / s.rho[i];
    for (int d = 0; d < Dim; ++d)
      m.centre[d] += s.mass[i] * s.x[d][i];
    ++m.count;
  }
  if (m.mass > 0)
    for (int d = 0; d < Dim; ++d)
      m.centre[d] /= m.mass;
  return m;
}

// The radius of the circle (2-D) or sphere (3-D) of this volume (area in 2-D).
template <int Dim> double volume_equivalent_radius(double volume) {
  return Dim == 2 ? std::sqrt(volume / kernels::pi) : std::cbrt(3.0 * volume / (4.0 * kernels::pi));
}

template <int Dim> struct BubbleMeasurement {
  PhaseMoments<Dim> gas;
  double radius_interface = 0; // mean centre distance of the interface particles, plus dx/2
  double radius_volume = 0;    // from the gas volume
  std::size_t interface_particles = 0;
};

// The interface particles are gas particles with a particle of another phase within 1.5 dx
// (among their nearest neighbours); a particle's centre lies half a spacing inside the
// interface it bounds, hence the dx/2. `cells` must be current for `s`.
template <int Dim, class Real>
BubbleMeasurement<Dim> measure_bubble(const ParticleState<Dim, Real>& s, const CellList<Dim>& cells,
                                      int gas_phase, double dx, double h,
                                      std::vector<std::uint8_t>& at_interface) {
  BubbleMeasurement<Dim> b;
  b.gas = phase_moments<Dim>(s, gas_phase);
  if (b.gas.count == 0) return b;
  flag_phase_interface<Dim>(s, cells, gas_phase, dx, h, at_interface);
  std::vector<std::size_t> members;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (at_interface[i]) members.push_back(i);
  std::sort(members.begin(), members.end(),
            [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
  for (std::size_t i : members) {
    double r2 = 0;
    for (int d = 0; d < Dim; ++d)
      r2 += (s.x[d][i] - b.gas.centre[d]) * (s.x[d][i] - b.gas.centre[d]);
    b.radius_interface += std::sqrt(r2);
    ++b.interface_particles;
  }
  if (b.interface_particles > 0)
    b.radius_interface = b.radius_interface / double(b.interface_particles) + 0.5 * dx;
  b.radius_volume = volume_equivalent_radius<Dim>(b.gas.volume);
  return b;
}

} // namespace intusph
