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
//
// Every sum is over pairs, so each pair is met once (for_each_particle_forward, the
// interaction pass's tile sweep) and adds to both sides that are fluid particles: C and the
// divergence are symmetric in (i, j) with V_j on i's side and V_i on j's, and the
// difference-form gradients are too (grad_j W_ji = -grad_i W_ij, (C_i - C_j) for
// (C_j - C_i)), while the sum form's term changes sign. The sums arrive in the sweep's fixed
// order, so shifting is the same for any number of threads and ranks.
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
  std::vector<double> gradients; // per particle: grad C, grad C_own, grad rho, grad v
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

  // Both passes list each particle's pairs with the vectorised scan (in float in 3-D, from
  // positions written here: the step has moved the particles since the rates pass); a boundary
  // particle's pairs are its fluid neighbours only (two boundary particles add to neither).
  const auto* scan = write_scan_positions(s, cells, 2.0 * h);
  const auto volume = [&](std::uint32_t i) { return double(s.mass[i]) / double(s.rho[i]); };
  // Pass 1: concentration of fluid particles (boundary particles count as C = 1), self term
  // first, and the own-phase divergence of position.
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (s.kind[i] == kFluid)
      scratch.concentration[i] = volume(static_cast<std::uint32_t>(i)) * w0,
      scratch.divergence[i] = 0.0;
  for_each_particle_forward<Dim>(cells, s, support2, [&](std::uint32_t i, const auto& neighbours) {
    const bool fluid_i = s.kind[i] == kFluid;
    const double volume_i = volume(i);
    double sum = 0.0, divergence = 0.0;
    thread_local PairList<Dim, Real> pairs;
    neighbours.gather(pairs, !fluid_i, scan);
    for (std::size_t k = 0; k < pairs.n; ++k) {
      const std::uint32_t j = pairs.j[k];
      const Real r2 = pairs.r2[k];
      const double r = std::sqrt(r2), volume_j = volume(j);
      const double w = kernel.w(r), F = kernel.grad_factor(r);
      if (fluid_i) {
        sum += volume_j * w;
        if (counts_for_divergence<Dim>(s, i, j))
          divergence += divergence_of_position_term(volume_j, F, r2);
      }
      if (s.kind[j] == kFluid) { // (no other thread reaches j)
        scratch.concentration[j] += volume_i * w;
        if (counts_for_divergence<Dim>(s, j, i))
          scratch.divergence[j] += divergence_of_position_term(volume_i, F, r2);
      }
    }
    if (fluid_i) scratch.concentration[i] += sum, scratch.divergence[i] += divergence;
  });

  // (a distributed run refreshes its ghosts' concentrations here: pass 2 reads them)
  if (between_passes) between_passes(scratch.concentration);
  // Pass 2: gradients of C (and of v, rho for the Taylor correction), then the shift. Each
  // particle's gradients: grad C, grad C_own, grad rho, then grad v (Dim x Dim, [b][a]).
  constexpr std::size_t kC = 0, kOwn = Dim, kRho = 2 * Dim, kV = 3 * Dim,
                        kStride = 3 * Dim + Dim * Dim;
  scratch.gradients.assign(n * kStride, 0.0);
  for_each_particle_forward<Dim>(cells, s, support2, [&](std::uint32_t i, const auto& neighbours) {
    const bool fluid_i = s.kind[i] == kFluid;
    const int phase_i = s.phase[i];
    const double volume_i = volume(i), c_i = scratch.concentration[i];
    double local[kStride] = {};
    thread_local PairList<Dim, Real> pairs;
    neighbours.gather(pairs, !fluid_i, scan);
    for (std::size_t k = 0; k < pairs.n; ++k) {
      const std::uint32_t j = pairs.j[k];
      const bool fluid_j = s.kind[j] == kFluid;
      const double F = kernel.grad_factor(std::sqrt(pairs.r2[k]));
      const double c_ij = scratch.concentration[j] - c_i; // (C_j - C_i)
      const bool own = fluid_i && fluid_j && s.phase[j] == phase_i;
      const double f_i = volume(j) * F, f_j = volume_i * F; // with grad_i W = F dx
      // j's terms have grad_j W_ji = -F dx: the difference form's (C_i - C_j) turns them back
      // to i's sign, the sum form's 1 does not.
      const double dc_i = gradient_sum ? 1.0 : c_ij, dc_j = gradient_sum ? -1.0 : c_ij;
      double* g_j = scratch.gradients.data() + std::size_t{j} * kStride; // (no other thread)
      for (int a = 0; a < Dim; ++a) {
        const double dx = pairs.dx[a][k];
        if (fluid_i) {
          local[kC + a] += dc_i * f_i * dx;
          if (own || !fluid_j) local[kOwn + a] += f_i * dx;
        }
        if (fluid_j) {
          g_j[kC + a] += dc_j * f_j * dx;
          if (own || !fluid_i) g_j[kOwn + a] -= f_j * dx;
        }
        if (taylor && own) { // (the differences, like C's, keep i's sign on both sides)
          const double drho = double(s.rho[j]) - double(s.rho[i]);
          local[kRho + a] += drho * f_i * dx, g_j[kRho + a] += drho * f_j * dx;
          for (int b = 0; b < Dim; ++b) {
            const double dv = double(s.v[b][j]) - double(s.v[b][i]);
            local[kV + b * Dim + a] += dv * f_i * dx, g_j[kV + b * Dim + a] += dv * f_j * dx;
          }
        }
      }
    }
    double* g_i = scratch.gradients.data() + std::size_t{i} * kStride;
    for (std::size_t k = 0; k < kStride; ++k)
      g_i[k] += local[k];
  });

#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (s.kind[i] != kFluid) continue;
    const double* g = scratch.gradients.data() + i * kStride;
    double grad_c[Dim], grad_own[Dim];
    for (int d = 0; d < Dim; ++d)
      grad_c[d] = g[kC + d], grad_own[d] = g[kOwn + d];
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
        scratch.drho[i] += g[kRho + a] * shift[a];
        for (int b = 0; b < Dim; ++b)
          scratch.dv[i * Dim + b] += g[kV + b * Dim + a] * shift[a];
      }
    }
  }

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
