// The interaction pass: continuity, momentum, viscosity and XSPH in one neighbour loop
// (replaces SPHysics ac, celij, self, viscosity_artificial, viscosity_laminar and the
// XSPH part of correct).
//
// Thesis equations: continuity 5.33 (standard) or 5.34 (multiphase, Colagrossi & Landrini);
// momentum 5.43 with Monaghan's artificial viscosity 5.50-5.53, alpha averaged across
// phases 5.54 and eta^2 = 0.01 h^2 (the thesis's "0.01h" is SPHysics's eta = 0.1 h);
// laminar viscosity 5.55-5.57 in the Lo & Shao form SPHysics uses,
//   a_i += sum_j m_j 4 nu_ij / (rho_i + rho_j) (r_ij . grad W) / (r^2 + eta^2) v_ij,
// with nu_ij = 2 nu_i nu_j / (nu_i + nu_j) (5.57 with its missing factor 2 restored);
// Monaghan's (2000) tensile correction with the cubic spline and the Gaussian, as SPHysics
// applies it.
//
// Gather form: each particle sums over its neighbours and writes only its own rates, so
// threads never contend and every sum runs in the same (cell) order for any thread count.
// Boundary particles gain density from fluid neighbours only, as in SPHysics. With
// Corrected, grad W is replaced by L_i grad W throughout (kernel_correction.hpp).
#pragma once

#include "sph/physics/cell_list.hpp"
#include "sph/physics/kernel_correction.hpp"
#include "sph/physics/kernels.hpp"
#include "sph/physics/neighbour_loop.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/phase_table.hpp"

#include <algorithm>
#include <cmath>

namespace intusph {

struct RateSummary {
  double max_visc_rate = 0.0; // max over pairs of v_ij . r_ij / (r^2 + eta^2), time-step 5.83
  std::size_t pair_count = 0; // interacting pairs counted from both sides
};

// The interface terms (surface tension 5.64, no-penetration 5.86) are added afterwards by
// add_interface_forces (interface_forces.hpp), over the cells where phases meet.
template <int Dim, class Kernel, ViscosityModel Visc, ContinuityForm Cont, bool Corrected,
          class Real>
RateSummary compute_rates(ParticleState<Dim, Real>& s, const CellList<Dim>& cells,
                          const Kernel& kernel, const PhaseTable& phases, bool with_xsph) {
  const Real h = kernel.h;
  const double support2 = 4.0 * kernel.h * kernel.h;
  const Real eta2 = Real(0.01) * h * h;
  const Real inv_w_delta_p = Real(1.0) / kernel.w_delta_p();
  const auto alpha_of = [&](int phase) {
    return static_cast<Real>(phases.alpha[static_cast<std::size_t>(phase)]);
  };
  const auto nu_of = [&](int phase) {
    return static_cast<Real>(phases.nu[static_cast<std::size_t>(phase)]);
  };
  for_each_particle<Dim>(cells, s, support2, [&](std::uint32_t i, const auto& neighbours) {
    const bool fluid_i = s.kind[i] == kFluid;
    const Real rho_i = s.rho[i];
    const Real pr_i = s.p[i] / (rho_i * rho_i);
    const int phase_i = s.phase[i];
    const Real alpha_i = alpha_of(phase_i);
    const Real nu_i = nu_of(phase_i);
    const Real cs_i = s.cs[i];
    Real vi[Dim], acc[Dim] = {}, xsph[Dim] = {};
    for (int d = 0; d < Dim; ++d)
      vi[d] = s.v[d][i];
    std::uint32_t count = 0;
    Real drho = Real(0.0), visc_rate = Real(0.0);
    const Real tensile_i = s.p[i] > 0 ? Real(0.01) * pr_i : Real(0.2) * std::fabs(pr_i);
    Real L[Dim * Dim];
    if constexpr (Corrected)
      for (int k = 0; k < Dim * Dim; ++k)
        L[k] = s.correction[k][i];

    double xi[Dim];
    for (int d = 0; d < Dim; ++d)
      xi[d] = s.x[d][i];
    // Vectorised over the candidates of each neighbour range (contiguous in memory): the
    // distance test is a mask, each lane keeps partial sums, combined in a fixed order, so
    // the result is the same for any number of threads.
    neighbours.for_each_range([&](std::uint32_t begin, std::uint32_t end, const double* shift) {
#pragma omp simd reduction(+ : count, drho, acc[:Dim], xsph[:Dim]) reduction(max : visc_rate)
      for (std::uint32_t j = begin; j < end; ++j) {
        Real dx[Dim];
        double r2_exact = 0.0;
        for (int d = 0; d < Dim; ++d) {
          const double dx_exact = xi[d] - (s.x[d][j] + shift[d]);
          r2_exact += dx_exact * dx_exact;
          dx[d] = static_cast<Real>(dx_exact);
        }
        // Boundary particles gain density from fluid neighbours only.
        if (!(r2_exact < support2 && r2_exact >= 1e-18 && j != i &&
              (fluid_i || s.kind[j] == kFluid)))
          continue;
        const Real r2 = static_cast<Real>(r2_exact);
        ++count;
        const Real rad = std::sqrt(r2);
        const Real F = kernel.grad_factor(rad); // grad_i W_ij = F dx
        Real grad[Dim];
        kernel_gradient<Dim, Corrected>(L, F, dx, grad);
        Real dv[Dim], dot_vr = Real(0.0), dot_v_grad = Real(0.0), dot_r_grad = Real(0.0);
        for (int d = 0; d < Dim; ++d) {
          dv[d] = vi[d] - s.v[d][j];
          dot_vr += dv[d] * dx[d];
          dot_v_grad += dv[d] * grad[d];
          dot_r_grad += dx[d] * grad[d];
        }
        visc_rate = std::max(visc_rate, dot_vr / (r2 + eta2));
        const Real m_j = s.mass[j];
        const Real rho_j = s.rho[j];
        if constexpr (Cont == ContinuityForm::Standard)
          drho += m_j * dot_v_grad;
        else
          drho += (m_j / rho_j) * dot_v_grad;
        if (!fluid_i) continue;

        const Real pr_j = s.p[j] / (rho_j * rho_j);
        // 5.43 (SPHysics) for one fluid; the multiphase form 5.39/5.65 uses
        // (P_i + P_j) / (rho_i rho_j), which stays smooth across a density jump.
        Real p_v =
            Cont == ContinuityForm::Standard ? pr_i + pr_j : (s.p[i] + s.p[j]) / (rho_i * rho_j);
        if constexpr (Kernel::tensile_correction) {
          Real fab = kernel.w(rad) * inv_w_delta_p;
          fab *= fab;
          fab *= fab;
          const Real tensile_j = s.p[j] > 0 ? Real(0.01) * pr_j : Real(0.2) * std::fabs(pr_j);
          p_v += (tensile_i + tensile_j) * fab;
        }
        const Real inv_rho_bar = Real(2.0) / (rho_i + rho_j);
        if constexpr (Visc == ViscosityModel::Artificial) {
          // Only approaching pairs (v_ij . r_ij < 0) are damped: a select, not a branch.
          const Real mu = dot_vr <= Real(0.0) ? h * dot_vr / (r2 + eta2) : Real(0.0);
          const Real alpha = Real(0.5) * (alpha_i + alpha_of(s.phase[j]));
          const Real c_bar = Real(0.5) * (cs_i + s.cs[j]);
          p_v += -alpha * c_bar * mu * inv_rho_bar;
        }
        for (int d = 0; d < Dim; ++d)
          acc[d] -= m_j * p_v * grad[d];
        if constexpr (Visc == ViscosityModel::Laminar) {
          const Real nu_j = nu_of(s.phase[j]);
          const Real nu_ij = nu_i + nu_j > 0 ? Real(2.0) * nu_i * nu_j / (nu_i + nu_j) : Real(0.0);
          const Real lam = m_j * Real(2.0) * nu_ij * inv_rho_bar * dot_r_grad / (r2 + eta2);
          for (int d = 0; d < Dim; ++d)
            acc[d] += lam * dv[d];
        }
        if (with_xsph) {
          const Real wx = m_j * kernel.w(rad) * inv_rho_bar;
          for (int d = 0; d < Dim; ++d)
            xsph[d] -= wx * dv[d];
        }
      }
    });
    s.drho[i] = Cont == ContinuityForm::Standard ? drho : rho_i * drho;
    s.visc_rate[i] = visc_rate;
    s.neighbour_count[i] = count;
    for (int d = 0; d < Dim; ++d)
      s.acc[d][i] = acc[d];
    if (with_xsph)
      for (int d = 0; d < Dim; ++d)
        s.xsph[d][i] = xsph[d];
  });
  // Reductions in a fixed order after the loop: the same result for any thread count.
  RateSummary summary;
  // Inactive particles are in no cell, so their entries are stale: skip them.
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == kInactive) continue;
    summary.max_visc_rate = std::max(summary.max_visc_rate, double(s.visc_rate[i]));
    summary.pair_count += s.neighbour_count[i];
  }
  return summary;
}

} // namespace intusph

namespace intusph {

// Density by summation, thesis 5.30: rho_i = sum_j m_j W_ij over all neighbours (boundary
// particles included, so wall-adjacent fluid has full support) plus the self term. For
// flows without a free surface (periodic boxes), where the kernel support is complete;
// boundary particles keep their continuity density.
template <int Dim, class Kernel, class Real>
void density_summation(ParticleState<Dim, Real>& s, const CellList<Dim>& cells,
                       const Kernel& kernel, const PhaseTable& phases) {
  const Real w0 = kernel.w(Real(0));
  for_each_particle<Dim>(
      cells, s, 4.0 * kernel.h * kernel.h, [&](std::uint32_t i, const auto& neighbours) {
        if (s.kind[i] != kFluid) return;
        Real sum = s.mass[i] * w0;
        neighbours.for_each([&](std::uint32_t j, const Real*, Real r2) {
          sum += s.mass[j] * kernel.w(std::sqrt(r2));
        });
        s.drho[i] = sum; // staged: rho is read by neighbours until every sum is done
      });
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != kFluid) continue;
    s.rho[i] = s.drho[i];
    phases.refresh_pressure(s, i);
  }
}

} // namespace intusph
