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

// Where the pair terms run vectorised: 3-D. A 2-D particle owns about 10 pairs, too few for
// vectors to gain; there the chunks run in pair order, as the scalar loop did.
template <int Dim> inline constexpr bool kShiftingSimd = Dim == 3;

// What shifting's passes read of each pair's neighbour, copied in pair order (one per thread,
// reused; it grows to the largest neighbour count and then never allocates). fluid and
// same_phase are 1 or 0.
template <int Dim> struct ShiftingNeighbourValues {
  std::vector<double> mass, rho, fluid, same_phase, concentration, v[Dim];
  template <class Real>
  void fill(const ParticleState<Dim, Real>& s, const std::uint32_t* js, std::size_t count,
            std::int32_t phase_i, bool with_gradient_values,
            const double* concentration_of = nullptr) {
    if (mass.size() < count) {
      const std::size_t grown = std::max(count, 2 * mass.size());
      for (auto* a : {&mass, &rho, &fluid, &same_phase, &concentration})
        a->resize(grown);
      for (int d = 0; d < Dim; ++d)
        v[d].resize(grown);
    }
    for (std::size_t k = 0; k < count; ++k) {
      const std::uint32_t j = js[k];
      mass[k] = double(s.mass[j]), rho[k] = double(s.rho[j]);
      fluid[k] = s.kind[j] == kFluid ? 1.0 : 0.0;
      same_phase[k] = s.phase[j] == phase_i ? 1.0 : 0.0;
    }
    if (with_gradient_values)
      for (std::size_t k = 0; k < count; ++k) {
        const std::uint32_t j = js[k];
        concentration[k] = concentration_of[j];
        for (int d = 0; d < Dim; ++d)
          v[d][k] = double(s.v[d][j]);
      }
  }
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
  // What a pass reads of the neighbours is copied next to each other in pair order, and the
  // pair terms run in chunks: in 3-D vectorised (kShiftingSimd), each lane keeping partial
  // sums combined in a fixed order; the far side's terms are kept per chunk on the stack and
  // added to j in pair order after the chunk.
  constexpr bool simd = kShiftingSimd<Dim>;
  constexpr std::size_t kChunk = 64;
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
    thread_local PairList<Dim, Real> pairs;
    thread_local ShiftingNeighbourValues<Dim> nv;
    neighbours.gather(pairs, !fluid_i, scan);
    nv.fill(s, pairs.j.data(), pairs.n, s.phase[i], false);
    const Real* pair_r2 = pairs.r2.data();
    const double *mass_j = nv.mass.data(), *rho_j = nv.rho.data(), *fluid_j = nv.fluid.data(),
                 *same_j = nv.same_phase.data();
    double sum = 0.0, divergence = 0.0;
    for (std::size_t first = 0; first < pairs.n; first += kChunk) {
      const std::size_t last = std::min(pairs.n, first + kChunk);
      double far_w[kChunk], far_F[kChunk];
      const auto pair = [&](std::size_t k, double& sum_i, double& divergence_i) {
        const Real r2 = pair_r2[k];
        const double r = std::sqrt(r2), volume_j = mass_j[k] / rho_j[k];
        const double w = kernel.w(r), F = kernel.grad_factor(r);
        if (fluid_i) {
          sum_i += volume_j * w;
          if (counts_for_divergence(fluid_j[k] == 0.0, same_j[k] != 0.0))
            divergence_i += divergence_of_position_term(volume_j, F, r2);
        }
        far_w[k - first] = w, far_F[k - first] = F;
      };
      const auto far_side = [&](std::size_t k) {
        if (fluid_j[k] == 0.0) return;
        const std::uint32_t j = pairs.j[k]; // (no other thread reaches j)
        scratch.concentration[j] += volume_i * far_w[k - first];
        if (counts_for_divergence(!fluid_i, same_j[k] != 0.0)) // (i is j's partner)
          scratch.divergence[j] +=
              divergence_of_position_term(volume_i, far_F[k - first], pair_r2[k]);
      };
      if constexpr (simd) {
#pragma omp simd reduction(+ : sum, divergence)
        for (std::size_t k = first; k < last; ++k)
          pair(k, sum, divergence);
        for (std::size_t k = first; k < last; ++k)
          far_side(k);
      } else { // (one loop, as the scalar pass always was: the same sums, bit for bit)
        for (std::size_t k = first; k < last; ++k)
          pair(k, sum, divergence), far_side(k);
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
    const double volume_i = volume(i), c_i = scratch.concentration[i], rho_i = double(s.rho[i]);
    // (a double, tested in the loop: a select on a bool keeps the loop scalar)
    const double sum_form = gradient_sum ? 1.0 : 0.0;
    const double i_weight = fluid_i ? 1.0 : 0.0;
    double v_i[Dim];
    for (int b = 0; b < Dim; ++b)
      v_i[b] = double(s.v[b][i]);
    // i's sums: grad C and grad C_own, then grad rho and grad v (arrays of their own, which
    // the vectoriser keeps per lane)
    double gradient_sums[2 * Dim] = {}, taylor_sums[Dim + Dim * Dim] = {};
    thread_local PairList<Dim, Real> pairs;
    thread_local ShiftingNeighbourValues<Dim> nv;
    neighbours.gather(pairs, !fluid_i, scan);
    nv.fill(s, pairs.j.data(), pairs.n, s.phase[i], true, scratch.concentration.data());
    const Real* pair_r2 = pairs.r2.data();
    const Real* pair_dx[Dim];
    for (int a = 0; a < Dim; ++a)
      pair_dx[a] = pairs.dx[a].data();
    const double *mass_j = nv.mass.data(), *rho_j = nv.rho.data(), *fluid_j = nv.fluid.data(),
                 *same_j = nv.same_phase.data(), *c_j = nv.concentration.data();
    const double* v_j[Dim];
    for (int b = 0; b < Dim; ++b)
      v_j[b] = nv.v[b].data();
    for (std::size_t first = 0; first < pairs.n; first += kChunk) {
      const std::size_t last = std::min(pairs.n, first + kChunk);
      // j's terms without their dx (added to j with it, below), and i's kernel factor for the
      // Taylor gradients' loop.
      double far_c[kChunk], far_f[kChunk], near_f[kChunk], far_rho[kChunk], far_v[Dim][kChunk];
      const auto concentration_pair = [&](std::size_t k, double(&sums)[2 * Dim]) {
        const double F = kernel.grad_factor(std::sqrt(pair_r2[k]));
        const double c_ij = c_j[k] - c_i; // (C_j - C_i)
        const bool fluid = fluid_j[k] != 0.0, own = fluid_i & fluid & (same_j[k] != 0.0);
        // grad_i W = F dx; i's terms weighted 0 for a wall i (exactly: times 1 or 0, not a branch
        // around the loop, which would keep it scalar)
        const double f_i = mass_j[k] / rho_j[k] * F * i_weight, f_j = volume_i * F;
        // j's terms have grad_j W_ji = -F dx: the difference form's (C_i - C_j) turns them back
        // to i's sign, the sum form's 1 does not.
        const double dc_i = sum_form > 0.0 ? 1.0 : c_ij, dc_j = sum_form > 0.0 ? -1.0 : c_ij;
        for (int a = 0; a < Dim; ++a) {
          const double dx = pair_dx[a][k];
          sums[kC + a] += dc_i * f_i * dx;
          if (own | !fluid) sums[kOwn + a] += f_i * dx;
        }
        far_c[k - first] = dc_j * f_j, far_f[k - first] = f_j, near_f[k - first] = f_i;
      };
      // The Taylor gradients over i's own phase (the differences, like C's, keep i's sign on
      // both sides).
      const auto taylor_pair = [&](std::size_t k, double(&sums)[Dim + Dim * Dim]) {
        const bool own = (fluid_j[k] != 0.0) & (same_j[k] != 0.0);
        const double f_i = near_f[k - first], f_j = far_f[k - first];
        const double drho = rho_j[k] - rho_i;
        double dv[Dim];
        for (int b = 0; b < Dim; ++b)
          dv[b] = v_j[b][k] - v_i[b];
        if (own) // (sums from grad rho on: grad rho, then grad v)
          for (int a = 0; a < Dim; ++a) {
            const double dx = pair_dx[a][k];
            sums[a] += drho * f_i * dx;
            for (int b = 0; b < Dim; ++b)
              sums[Dim + b * Dim + a] += dv[b] * f_i * dx;
          }
        far_rho[k - first] = drho * f_j;
        for (int b = 0; b < Dim; ++b)
          far_v[b][k - first] = dv[b] * f_j;
      };
      const bool with_taylor = taylor && fluid_i; // (own pairs need a fluid i)
      const auto far_side = [&](std::size_t k) {
        if (fluid_j[k] == 0.0) return;
        const std::uint32_t j = pairs.j[k];
        double* g_j = scratch.gradients.data() + std::size_t{j} * kStride; // (no other thread)
        const bool own = fluid_i && same_j[k] != 0.0;
        for (int a = 0; a < Dim; ++a) {
          const double dx = pair_dx[a][k];
          g_j[kC + a] += far_c[k - first] * dx;
          if (own || !fluid_i) g_j[kOwn + a] -= far_f[k - first] * dx;
          if (with_taylor && own) {
            g_j[kRho + a] += far_rho[k - first] * dx;
            for (int b = 0; b < Dim; ++b)
              g_j[kV + b * Dim + a] += far_v[b][k - first] * dx;
          }
        }
      };
      if constexpr (simd) {
#pragma omp simd reduction(+ : gradient_sums)
        for (std::size_t k = first; k < last; ++k)
          concentration_pair(k, gradient_sums);
        if (with_taylor) {
#pragma omp simd reduction(+ : taylor_sums)
          for (std::size_t k = first; k < last; ++k)
            taylor_pair(k, taylor_sums);
        }
        for (std::size_t k = first; k < last; ++k)
          far_side(k);
      } else { // (one loop, as the scalar pass always was: the same sums, bit for bit)
        for (std::size_t k = first; k < last; ++k) {
          concentration_pair(k, gradient_sums);
          if (with_taylor) taylor_pair(k, taylor_sums);
          far_side(k);
        }
      }
    }
    double* g_i = scratch.gradients.data() + std::size_t{i} * kStride;
    for (std::size_t k = 0; k < 2 * Dim; ++k)
      g_i[k] += gradient_sums[k];
    for (std::size_t k = 0; k < Dim + Dim * Dim; ++k)
      g_i[kRho + k] += taylor_sums[k];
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
