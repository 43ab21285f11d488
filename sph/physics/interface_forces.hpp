// Forces that act only where phases meet (the thesis's additions to SPHysics ac): the
// surface-tension momentum term 5.64 of Hu & Adams (2006) and the no-penetration force
// 5.86 of Das & Das (2009).
//
//   5.64: dv_i/dt += sum_j m_j (Phi_i + Phi_j) / (rho_i rho_j) . grad_i W_ij, for pairs
//         where either particle carries stress (surface_tension.hpp computes Phi);
//   5.86: dv_i/dt += xi (P_d^6 - P_d^4) r_ij / (r^2 m_i), P_d = h / r, for particles of
//         different phases closer than h (gas against wall particles included: walls
//         carry the boundary phase).
//
// A pass of its own after the interaction pass, over the cells whose neighbourhood holds
// more than one phase only, so the bulk of each phase pays nothing for them (the
// benchmark's surface-tension rows measure what is left). Gather form, fixed order: the
// same sums for any number of threads.
#pragma once

#include "sph/physics/cell_list.hpp"
#include "sph/physics/kernel_correction.hpp"
#include "sph/physics/neighbour_loop.hpp"
#include "sph/physics/particle_state.hpp"

#include <bit>
#include <cmath>

namespace intusph {

template <int Dim, class Kernel, bool Corrected, class Real>
void add_interface_forces(ParticleState<Dim, Real>& s, const CellList<Dim>& cells,
                          const Kernel& kernel, double no_penetration_xi) {
  const bool tension = !s.surface_stress[0].empty();
  const double h = kernel.h, h2 = h * h;
  const auto mixed = [&](long c) { return std::popcount(cells.neighbourhood_phases(c)) > 1; };
  for_each_particle_where<Dim>(
      cells, s, 4.0 * h2, mixed,
      [&](std::uint32_t i, const auto& neighbours) {
        if (s.kind[i] != kFluid) return;
        const int phase_i = s.phase[i];
        const double rho_i = s.rho[i], mass_i = s.mass[i];
        const bool stressed_i = tension && s.on_interface[i];
        Real L[Dim * Dim];
        if constexpr (Corrected)
          for (int k = 0; k < Dim * Dim; ++k)
            L[k] = s.correction[k][i];
        double acc[Dim] = {};
        // Flags first, distances only for the pairs that can carry a force.
        const auto acts = [&](std::uint32_t j) {
          return stressed_i || (tension && s.on_interface[j]) ||
                 (no_penetration_xi > 0 && s.phase[j] != phase_i);
        };
        neighbours.for_each_if(acts, [&](std::uint32_t j, const Real* dx, Real r2) {
          const bool stressed = stressed_i || (tension && s.on_interface[j]);
          const bool repel = no_penetration_xi > 0 && s.phase[j] != phase_i && r2 < h2;
          if (!stressed && !repel) return;
          if (stressed) {
            const Real F = kernel.grad_factor(std::sqrt(r2));
            Real grad[Dim];
            kernel_gradient<Dim, Corrected>(L, F, dx, grad);
            const double w = s.mass[j] / (rho_i * s.rho[j]);
            for (int a = 0; a < Dim; ++a) {
              double sum = 0.0;
              for (int b = 0; b < Dim; ++b)
                sum +=
                    (s.surface_stress[a * Dim + b][i] + s.surface_stress[a * Dim + b][j]) * grad[b];
              acc[a] += w * sum;
            }
          }
          if (repel) {
            const double pd2 = h2 / r2, pd4 = pd2 * pd2;
            const double f = no_penetration_xi * (pd4 * pd2 - pd4) / (r2 * mass_i);
            for (int d = 0; d < Dim; ++d)
              acc[d] += f * dx[d];
          }
        });
        for (int d = 0; d < Dim; ++d)
          s.acc[d][i] += acc[d];
      },
      [](std::uint32_t) {});
}

} // namespace intusph
