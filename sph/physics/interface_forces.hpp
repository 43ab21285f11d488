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
// For the fluid particles of the cells whose neighbourhood holds more than one phase only
// ("mixed"), so the bulk of each phase pays nothing for them (the benchmark's surface-tension
// rows measure what is left). Both terms are antisymmetric in (i, j) where grad W is (no
// kernel correction): j's term is i's with m_i for m_j, negated. So each pair is met once and
// adds to each side that is a fluid particle of a mixed cell, the sums collected in double and
// added to acc at the end. The solver has the rates pass do it in its own pair-once sweep, on
// the pairs it has listed (InterfaceSweep, compute_rates' `interface`): no sweep and no listing
// of their own. add_interface_forces is the same as a pass of its own after the rates pass
// (for_each_particle_forward_where over the cells that own a pair with a mixed cell, the
// pairs listed by the rates pass's vectorised scan, in float from `scan`); with kernel
// correction L_i grad W and L_j grad W differ and every receiving particle gathers its own
// there. Either way the sums arrive in a fixed order: the same for any number of threads.
#pragma once

#include "sph/physics/cell_list.hpp"
#include "sph/physics/kernel_correction.hpp"
#include "sph/physics/neighbour_loop.hpp"
#include "sph/physics/particle_state.hpp"

#include <bit>
#include <cmath>

namespace intusph {

// 5.64's and 5.86's parts of the pair (i, j), dx = x_i - x_j, each where the pair carries it:
// stress = w (Phi_i + Phi_j) . grad W, with w = 1 / (rho_i rho_j) and grad W = F dx (L_i F dx
// with kernel correction), and repulsion = 5.86's factor c. i gains m_j stress + c dx / m_i;
// without correction j (antisymmetric) loses m_i stress + c dx / m_j.
struct InterfacePair {
  bool stressed, repelled;
};
template <int Dim, bool Corrected, class Kernel, class Real>
inline InterfacePair
interface_pair_terms(const ParticleState<Dim, Real>& s, const Kernel& kernel, const Real* L,
                     std::uint32_t i, std::uint32_t j, const Real* dx, Real r2, bool tension,
                     double no_penetration_xi, double* stress, double& repulsion) {
  const double h2 = kernel.h * kernel.h;
  const bool stressed = tension && (s.on_interface[i] || s.on_interface[j]);
  const bool repelled = no_penetration_xi > 0 && s.phase[j] != s.phase[i] && r2 < h2;
  if (stressed) {
    Real grad[Dim];
    kernel_gradient<Dim, Corrected>(L, kernel.grad_factor(std::sqrt(r2)), dx, grad);
    const double w = 1.0 / (double(s.rho[i]) * double(s.rho[j]));
    for (int a = 0; a < Dim; ++a) {
      double sum = 0.0;
      for (int b = 0; b < Dim; ++b)
        sum += (s.surface_stress[a * Dim + b][i] + s.surface_stress[a * Dim + b][j]) * grad[b];
      stress[a] = w * sum;
    }
  }
  if (repelled) {
    const double pd2 = h2 / r2, pd4 = pd2 * pd2;
    repulsion = no_penetration_xi * (pd4 * pd2 - pd4) / r2;
  }
  return {stressed, repelled};
}

// Which cells are mixed (their neighbourhood holds two phases), and which particles receive the
// terms: the fluid particles of mixed cells.
template <int Dim, class Real>
void mark_interface_receivers(const ParticleState<Dim, Real>& s, const CellList<Dim>& cells,
                              std::vector<std::uint64_t>& phases, std::vector<std::uint8_t>& mixed,
                              std::vector<std::uint8_t>& receives) {
  const long total_cells = cells.total_cells();
  cells.neighbourhood_phases_of_every_cell(phases);
  mixed.resize(static_cast<std::size_t>(total_cells));
  receives.assign(s.size(), 0); // (a particle in no cell, an inactive one, receives nothing)
#pragma omp parallel for schedule(static)
  for (long c = 0; c < total_cells; ++c) {
    const bool two = std::popcount(phases[static_cast<std::size_t>(c)]) > 1;
    mixed[static_cast<std::size_t>(c)] = two;
    for (std::uint32_t i = cells.cell_begin(c); i < cells.cell_end(c); ++i)
      receives[i] = two && s.kind[i] == kFluid;
  }
}

// The pair-once terms' working set for one evaluation (no kernel correction): which particles
// receive, which particles' cells own a pair with a mixed cell (only their pairs can carry a
// term to a receiver), and the sums, in double, Dim per particle. begin_interface_sweep fills
// it; add_pairs(i, pairs) adds the terms of i's forward pairs (i's own after j's, as they are
// met); finish_interface_sweep adds the sums to acc. The rates pass calls add_pairs on its own
// pair lists (compute_rates' `interface`), so the terms cost no sweep and no listing of their
// own; add_interface_forces below is the same as a pass of its own.
template <int Dim, class Real> struct InterfaceSweep {
  bool tension = false;
  double no_penetration_xi = 0.0;
  const std::uint8_t* receives = nullptr;     // per particle
  const std::uint8_t* owner = nullptr;        // per particle: its cell owns pairs with a mixed cell
  const std::uint8_t* owning_cells = nullptr; // per cell: the same
  double* sums = nullptr;                     // Dim per particle

  // i's forward pairs as a pair-once sweep lists them (every partner, or only the fluid ones:
  // a pair with no fluid side has no receiver either way); no other thread reaches j.
  template <class Kernel>
  void add_pairs(const ParticleState<Dim, Real>& s, const Kernel& kernel, std::uint32_t i,
                 const PairList<Dim, Real>& pairs) const {
    const bool to_i = receives[i] != 0;
    const double mass_i = s.mass[i];
    double acc[Dim] = {};
    for (std::size_t k = 0; k < pairs.n; ++k) {
      const std::uint32_t j = pairs.j[k];
      const bool to_j = receives[j] != 0;
      if (!to_i && !to_j) continue;
      Real dx[Dim];
      for (int d = 0; d < Dim; ++d)
        dx[d] = pairs.dx[d][k];
      double stress[Dim], repulsion = 0.0;
      const InterfacePair acts = interface_pair_terms<Dim, false>(
          s, kernel, static_cast<const Real*>(nullptr), i, j, dx, pairs.r2[k], tension,
          no_penetration_xi, stress, repulsion);
      if (!acts.stressed && !acts.repelled) continue;
      const double mass_j = s.mass[j];
      double* sum_j = sums + std::size_t{j} * Dim;
      for (int d = 0; d < Dim; ++d) {
        double on_i = 0.0, on_j = 0.0;
        if (acts.stressed) on_i += mass_j * stress[d], on_j -= mass_i * stress[d];
        if (acts.repelled) on_i += repulsion * dx[d] / mass_i, on_j -= repulsion * dx[d] / mass_j;
        if (to_i) acc[d] += on_i;
        if (to_j) sum_j[d] += on_j;
      }
    }
    double* sum_i = sums + std::size_t{i} * Dim;
    for (int d = 0; d < Dim; ++d)
      sum_i[d] += acc[d];
  }
};

// The receivers, the owners and zeroed sums, in the calling thread's buffers (valid until its
// next call).
template <int Dim, class Real>
InterfaceSweep<Dim, Real> begin_interface_sweep(const ParticleState<Dim, Real>& s,
                                                const CellList<Dim>& cells,
                                                double no_penetration_xi) {
  // (named by references: the loops' threads must all see the calling thread's buffers)
  static thread_local std::vector<std::uint8_t> cells_buffer, receives_buffer, owner_buffer;
  static thread_local std::vector<std::uint64_t> phases_buffer;
  static thread_local std::vector<double> sums_buffer;
  std::vector<std::uint8_t>& owning = cells_buffer;
  std::vector<std::uint8_t>& owner = owner_buffer;
  std::vector<double>& sums = sums_buffer;
  mark_interface_receivers(s, cells, phases_buffer, owning, receives_buffer);
  cells.dilate_over_neighbours(owning); // a cell owns pairs with the particles next to it
  const std::size_t n = s.size();
  owner.resize(n);
  sums.assign(n * Dim, 0.0);
  const long total_cells = cells.total_cells();
#pragma omp parallel for schedule(static)
  for (long c = 0; c < total_cells; ++c)
    for (std::uint32_t i = cells.cell_begin(c); i < cells.cell_end(c); ++i)
      owner[i] = owning[static_cast<std::size_t>(c)];
  InterfaceSweep<Dim, Real> sweep;
  sweep.tension = !s.surface_stress[0].empty();
  sweep.no_penetration_xi = no_penetration_xi;
  sweep.receives = receives_buffer.data();
  sweep.owner = owner.data();
  sweep.owning_cells = owning.data();
  sweep.sums = sums.data();
  return sweep;
}

template <int Dim, class Real>
void finish_interface_sweep(ParticleState<Dim, Real>& s, const InterfaceSweep<Dim, Real>& sweep) {
  const std::size_t n = s.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (sweep.receives[i])
      for (int d = 0; d < Dim; ++d)
        s.acc[d][i] += sweep.sums[i * Dim + d];
}

// The terms as a pass of their own, after the rates pass (its float scan positions in `scan`).
template <int Dim, class Kernel, bool Corrected, class Real>
void add_interface_forces(ParticleState<Dim, Real>& s, const CellList<Dim>& cells,
                          const Kernel& kernel, double no_penetration_xi,
                          const typename ParticleState<Dim, Real>::ScanPositions* scan = nullptr) {
  const double support2 = 4.0 * kernel.h * kernel.h;
  if constexpr (!Corrected) {
    // Pair-once over the cells that own a pair with a mixed cell.
    const InterfaceSweep<Dim, Real> sweep = begin_interface_sweep(s, cells, no_penetration_xi);
    for_each_particle_forward_where<Dim>(
        cells, s, support2,
        [&](long c) { return sweep.owning_cells[static_cast<std::size_t>(c)] != 0; },
        [&](std::uint32_t i, const auto& neighbours) {
          thread_local PairList<Dim, Real> pairs;
          neighbours.gather(pairs, false, scan);
          sweep.add_pairs(s, kernel, i, pairs);
        });
    finish_interface_sweep(s, sweep);
  } else {
    // L_i grad W and L_j grad W differ: every receiving particle gathers its own.
    const bool tension = !s.surface_stress[0].empty();
    static thread_local std::vector<std::uint8_t> cells_buffer, receives_buffer;
    static thread_local std::vector<std::uint64_t> phases_buffer;
    std::vector<std::uint8_t>& wanted = cells_buffer;      // per cell
    std::vector<std::uint8_t>& receives = receives_buffer; // per particle
    mark_interface_receivers(s, cells, phases_buffer, wanted, receives);
    for_each_particle_where<Dim>(
        cells, s, support2, [&](long c) { return wanted[static_cast<std::size_t>(c)] != 0; },
        [&](std::uint32_t i, const auto& neighbours) {
          if (!receives[i]) return;
          Real L[Dim * Dim];
          for (int k = 0; k < Dim * Dim; ++k)
            L[k] = s.correction[k][i];
          const double mass_i = s.mass[i];
          double acc[Dim] = {};
          thread_local PairList<Dim, Real> pairs;
          neighbours.gather(pairs, false, scan);
          for (std::size_t k = 0; k < pairs.n; ++k) {
            const std::uint32_t j = pairs.j[k];
            Real dx[Dim];
            for (int d = 0; d < Dim; ++d)
              dx[d] = pairs.dx[d][k];
            double stress[Dim], repulsion = 0.0;
            const InterfacePair acts = interface_pair_terms<Dim, true>(
                s, kernel, L, i, j, dx, pairs.r2[k], tension, no_penetration_xi, stress, repulsion);
            for (int d = 0; d < Dim; ++d) {
              if (acts.stressed) acc[d] += s.mass[j] * stress[d];
              if (acts.repelled) acc[d] += repulsion * dx[d] / mass_i;
            }
          }
          for (int d = 0; d < Dim; ++d)
            s.acc[d][i] += acc[d];
        },
        [](std::uint32_t) {});
  }
}

} // namespace intusph
