// Free-surface / interface detection by the divergence of position (thesis 5.71, Lee et al.
// 2008), used by the shifting's surface treatment and written to the VTU output:
//   div r_i = - sum_j V_j (x_i - x_j) . grad_i W_ij,   V_j = m_j / rho_j,
// over wall particles and the neighbours of the particle's own phase (so fluid at a wall has
// full support, and a phase's particles at an interface with another phase see their
// support cut as at a free surface; with one phase this is every neighbour). It is about
// d (2 or 3) inside a phase and falls towards its surface; a particle with div r below the
// threshold (1.5 in 2-D, 2.5 in 3-D by default) counts as a surface particle.
#pragma once

#include "sph/physics/neighbour_loop.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

namespace intusph {

// The pair term of 5.71 and the neighbours it sums over: shared by the output field below and
// the shifting's surface test (particle_shifting.hpp), so the two cannot drift apart.
// (the rule from the partner's two flags, for a pass that has copied them next to each other)
inline bool counts_for_divergence(bool partner_is_wall, bool same_phase) {
  return partner_is_wall || same_phase;
}
template <int Dim, class Real>
inline bool counts_for_divergence(const ParticleState<Dim, Real>& s, std::uint32_t i,
                                  std::uint32_t j) {
  return counts_for_divergence(s.kind[j] != kFluid, s.phase[j] == s.phase[i]);
}
inline double divergence_of_position_term(double volume_j, double grad_factor, double r2) {
  return -volume_j * grad_factor * r2;
}

// The threshold below which div r marks a surface particle: the run's
// `free_surface_threshold` when set (> 0), else 1.5 in 2-D and 2.5 in 3-D. The shifting's
// surface treatment (5.70) and the VTU's free_surface field both use it.
inline double free_surface_threshold(int dimension, double configured) {
  if (configured > 0) return configured;
  return dimension == 2 ? 1.5 : 2.5;
}

template <int Dim, class Kernel, class Real>
void divergence_of_position(const ParticleState<Dim, Real>& s, const CellList<Dim>& cells,
                            const Kernel& kernel, std::vector<double>& out) {
  out.assign(s.size(), 0.0);
  for_each_particle<Dim>(cells, s, 4.0 * kernel.h * kernel.h, [&](std::uint32_t i, const auto& nb) {
    double sum = 0.0;
    nb.for_each_if([&](std::uint32_t j) { return counts_for_divergence<Dim>(s, i, j); },
                   [&](std::uint32_t j, const Real*, Real r2) {
                     sum += divergence_of_position_term(s.mass[j] / s.rho[j],
                                                        kernel.grad_factor(std::sqrt(r2)), r2);
                   });
    out[i] = sum;
  });
}

// Particles of `phase` at its interface: those with a particle of anything else within
// 1.5 dx, i.e. among their nearest neighbours (bubble tracking 6.8 and interface insertion
// share this). The cell list must be current.
template <int Dim, class Real>
void flag_phase_interface(const ParticleState<Dim, Real>& s, const CellList<Dim>& cells, int phase,
                          double dx, double h, std::vector<std::uint8_t>& flags) {
  flags.assign(s.size(), 0);
  const double near2 = 2.25 * dx * dx;
  for_each_particle<Dim>(cells, s, 4.0 * h * h, [&](std::uint32_t i, const auto& nb) {
    if (s.kind[i] != kFluid || s.phase[i] != phase) return;
    bool other = false;
    nb.for_each([&](std::uint32_t j, const Real*, Real r2) {
      other = other || (r2 < near2 && s.phase[j] != phase);
    });
    flags[i] = other;
  });
}

} // namespace intusph
