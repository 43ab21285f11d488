// Particle shifting (SPHysics particle_shifting / ac_Shifting / pre_*_Shifting as the thesis
// modified them; thesis 5.66-5.69, after Xu et al. 2009, Lind et al. 2012, Skillen 2013).
//
//   C_i = sum_j V_j W_ij                                   (5.68, self term included)
//   grad C_i = sum_j (C_j - C_i) V_j grad_i W_ij            (5.69, Mokos 2013)
//   or grad C_i = sum_j V_j grad_i W_ij                     (Lind et al. 2012, option `sum`)
//   delta r_i = - D grad C_i,   D = max(A h |u_i| dt, D0)   (5.66-5.67 with 6.7)
// A in [1, 6]; the thesis's printed minus sign in D would reverse the shift. 6.7's three
// branches overlap; we read them as a floor: D never falls below D0 (default 0.01 h^2, the
// thesis's value), which keeps shifting alive where the flow is slow (stagnation points,
// a bubble at rest), as Xenakis et al. (2015) proposed; D0 itself may not be set below
// the thesis's Dmin = 0.001 h^2.
// Boundary particles are neighbours with C = 1, so wall-adjacent fluid keeps full support
// (Section 5.3.4.5). The fields carried by a shifted particle are corrected to first order,
//   v_i += (grad v)_i . delta r_i,   rho_i += (grad rho)_i . delta r_i,
// with the same difference-form gradients, so shifting moves particles through the flow
// rather than dragging the flow along. The shift is limited to max_shift h per step (0.2 by
// default: a fifth of h keeps a particle well inside its neighbourhood).
// The difference form vanishes wherever C is uniform, and continuity densities follow the
// particle spacing, so C stays uniform on a strained lattice (the hyperbolic points of a
// Taylor-Green vortex) and the difference form leaves the strain alone; the sum form sees
// the kernel-sum error of the strained lattice and undoes it.
// Phases and surfaces (5.70-5.71): gradients for the Taylor correction use only the
// particle's own phase (the density jumps a thousandfold across a gas-melt interface). A
// particle whose own-phase divergence of position (5.71) is below the threshold is a
// surface particle; if it is not of a gas phase (a phase whose rho0 is below a tenth of the
// densest one's), it shifts by the interface form 5.70 (Lind et al. 2012, Mokos 2013):
//   delta r = - D (grad C - (grad C . n) n + alpha_n (grad C . n) n),   alpha_n = 0.1,
// with beta_n = 0 and n the outward normal, minus the own-phase gradient of C. Tangential
// shifting survives, normal shifting is cut to a tenth, so melt particles do not cross
// into the gas or off a free surface. Gas particles shift by the bulk form everywhere, as
// the thesis does, so the bubble's gas fills it evenly.
#pragma once

#include "sph/io/params.hpp"
#include "sph/physics/cell_list.hpp"
#include "sph/physics/free_surface.hpp"
#include "sph/physics/neighbour_loop.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/phase_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

namespace intusph {

struct ShiftingScratch {
  std::vector<double> concentration;
  std::vector<double> divergence; // own-phase divergence of position (5.71)
  std::vector<double> shift;      // Dim per particle
  std::vector<double> dv;         // Dim per particle
  std::vector<double> drho;
};

template <int Dim, class Kernel, class Real>
void shift_particles(ParticleState<Dim, Real>& s, const CellList<Dim>& cells, const Kernel& kernel,
                     const PhaseTable& phases, const Params::Shifting& options, double dt,
                     ShiftingScratch& scratch, double surface_threshold,
                     const std::function<void(std::vector<double>&)>& between_passes = {}) {
  auto is_gas = [&](std::int32_t phase) {
    return phases.gas[static_cast<std::size_t>(phase)] != 0;
  };
  const double coefficient = options.coefficient, floor_h2 = options.low_velocity_floor;
  const bool taylor = options.taylor_correction, gradient_sum = options.gradient_sum;
  const double h = kernel.h, support2 = 4.0 * h * h, w0 = kernel.w(0.0),
               max_shift = options.max_shift * h;
  const std::size_t n = s.size();
  scratch.concentration.assign(n, 1.0);
  scratch.divergence.assign(n, double(Dim));
  scratch.shift.assign(n * Dim, 0.0);
  scratch.dv.assign(n * Dim, 0.0);
  scratch.drho.assign(n, 0.0);

  // Both passes list each particle's neighbours with the vectorised scan (in float in 3-D,
  // from positions written here: the step has moved the particles since the rates pass), in
  // the order, and with the separations, of a candidate-by-candidate sweep.
  const auto* scan = Dim == 3 ? write_scan_positions(s, cells, 2.0 * h) : nullptr;
  // Pass 1: concentration of fluid particles (boundary particles count as C = 1).
  for_each_particle<Dim>(cells, s, support2, [&](std::uint32_t i, const auto& neighbours) {
    if (s.kind[i] != kFluid) return;
    double sum = s.mass[i] / s.rho[i] * w0, divergence = 0;
    thread_local PairList<Dim, Real> pairs;
    neighbours.gather(pairs, false, scan);
    for (std::size_t k = 0; k < pairs.n; ++k) {
      const std::uint32_t j = pairs.j[k];
      const Real r2 = pairs.r2[k];
      const double r = std::sqrt(r2), volume = s.mass[j] / s.rho[j];
      sum += volume * kernel.w(r);
      if (counts_for_divergence<Dim>(s, i, j))
        divergence += divergence_of_position_term(volume, kernel.grad_factor(r), r2);
    }
    scratch.concentration[i] = sum;
    scratch.divergence[i] = divergence;
  });

  // (a distributed run refreshes its ghosts' concentrations here: pass 2 reads them)
  if (between_passes) between_passes(scratch.concentration);
  // Pass 2: gradients of C (and of v, rho for the Taylor correction), then the shift.
  for_each_particle<Dim>(cells, s, support2, [&](std::uint32_t i, const auto& neighbours) {
    if (s.kind[i] != kFluid) return;
    double grad_c[Dim] = {}, grad_own[Dim] = {}, grad_rho[Dim] = {}, grad_v[Dim][Dim] = {};
    thread_local PairList<Dim, Real> pairs;
    neighbours.gather(pairs, false, scan);
    for (std::size_t k = 0; k < pairs.n; ++k) {
      const std::uint32_t j = pairs.j[k];
      const Real r2 = pairs.r2[k];
      Real dx[Dim];
      for (int d = 0; d < Dim; ++d)
        dx[d] = pairs.dx[d][k];
      const double f = s.mass[j] / s.rho[j] * kernel.grad_factor(std::sqrt(r2));
      const double dc = gradient_sum ? 1.0 : scratch.concentration[j] - scratch.concentration[i];
      const bool own = s.kind[j] == kFluid && s.phase[j] == s.phase[i];
      for (int a = 0; a < Dim; ++a) {
        grad_c[a] += dc * f * dx[a];
        if (own || s.kind[j] != kFluid) grad_own[a] += f * dx[a];
        if (taylor && own) {
          grad_rho[a] += (s.rho[j] - s.rho[i]) * f * dx[a];
          for (int b = 0; b < Dim; ++b)
            grad_v[b][a] += (s.v[b][j] - s.v[b][i]) * f * dx[a];
        }
      }
    }
    double speed2 = 0;
    for (int d = 0; d < Dim; ++d)
      speed2 += s.v[d][i] * s.v[d][i];
    const double D = std::max(coefficient * h * std::sqrt(speed2) * dt, floor_h2 * h * h);
    double shift[Dim], length2 = 0;
    if (scratch.divergence[i] < surface_threshold && !is_gas(s.phase[i])) {
      // 5.70: n = - grad C_own / |grad C_own| points out of the particle's phase.
      double norm2 = 0, along = 0;
      for (int d = 0; d < Dim; ++d)
        norm2 += grad_own[d] * grad_own[d];
      const double norm = std::sqrt(norm2);
      double normal[Dim] = {};
      if (norm > 0)
        for (int d = 0; d < Dim; ++d)
          normal[d] = -grad_own[d] / norm, along += grad_c[d] * normal[d];
      for (int d = 0; d < Dim; ++d)
        grad_c[d] += (options.surface_alpha - 1.0) * along * normal[d];
    }
    for (int d = 0; d < Dim; ++d)
      shift[d] = -D * grad_c[d], length2 += shift[d] * shift[d];
    const double length = std::sqrt(length2);
    if (length > max_shift)
      for (int d = 0; d < Dim; ++d)
        shift[d] *= max_shift / length;
    for (int a = 0; a < Dim; ++a) {
      scratch.shift[i * Dim + a] = shift[a];
      if (taylor) {
        scratch.drho[i] += grad_rho[a] * shift[a];
        for (int b = 0; b < Dim; ++b)
          scratch.dv[i * Dim + b] += grad_v[b][a] * shift[a];
      }
    }
  });

  for (std::size_t i = 0; i < n; ++i) {
    if (s.kind[i] != kFluid) continue;
    for (int d = 0; d < Dim; ++d) {
      s.x[d][i] += scratch.shift[i * Dim + d];
      s.v[d][i] += scratch.dv[i * Dim + d];
    }
    if (taylor) {
      s.rho[i] += scratch.drho[i];
      phases.refresh_pressure(s, i);
    }
  }
}

} // namespace intusph
