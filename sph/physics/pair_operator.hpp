// The pair weights of the implicit steps (no SPHysics counterpart): for every fluid particle
// its neighbours and, per pair, the weight of the laminar viscous term and of conduction,
//
//   viscous:  w_ij = m_i m_j 4 nu_ij / (rho_i + rho_j) G_ij   (the explicit term of
//             interactions.hpp, nu_ij = 2 nu_i nu_j / (nu_i + nu_j): 5.55-5.57),
//   thermal:  w_ij = m_i m_j / (rho_i rho_j) kappa_ij (c_i + c_j) / 2 G_ij (heat_conduction.hpp:
//             the renormalised conduction, c from this pass),
//   G_ij = -(x_ij . grad_i W_ij) / (r^2 + eta^2) >= 0,
//
// (implicit_viscosity.renormalised: times (c_i + c_j) / 2 over all neighbours, walls included,
// the lattice correction conduction uses; off, exactly the explicit path's operator)
// so that m_i dv_i/dt = -sum_j w_ij (v_i - v_j) and m_i c_i dT_i/dt = -sum_j w_ij (T_i - T_j):
// both a weighted graph Laplacian, symmetric in (i, j) and positive semi-definite, which is what
// makes the backward-Euler systems of implicit_solver.hpp symmetric positive definite.
// Compressed rows in particle order, built on the current cell list (the one the rates pass
// just used: a row holds exactly the neighbours that pass counted). The divergence of position
// (5.71) comes out of the same pass where free-surface particles exchange heat.
#pragma once

#include "sph/physics/cell_list.hpp"
#include "sph/physics/heat_conduction.hpp"
#include "sph/physics/neighbour_loop.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/phase_table.hpp"

#include <atomic>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace intusph {

struct PairWeights {
  std::vector<std::size_t> row;         // row i is [row[i], row[i + 1])
  std::vector<std::uint32_t> col;       // neighbour j
  std::vector<double> viscous, thermal; // w_ij; empty when the run does not use it
  std::vector<double> viscous_scale;    // c_i of the renormalised viscosity (scratch)
  std::size_t size() const { return row.empty() ? 0 : row.size() - 1; }
};

struct PairWeightOptions {
  bool viscous = false;
  bool renormalised_viscosity = false; // viscous weights times (c_i + c_j) / 2, as conduction's
  const ConductionConstants<double>* conduction = nullptr; // thermal weights (and div r)
};

template <int Dim, class Kernel, class Real>
void build_pair_weights(ParticleState<Dim, Real>& s, const CellList<Dim>& cells,
                        const Kernel& kernel, const PhaseTable& phases,
                        const PairWeightOptions& options, PairWeights& out) {
  const std::size_t n = s.size();
  out.row.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    out.row[i + 1] = out.row[i] + (s.kind[i] == kFluid ? s.neighbour_count[i] : 0);
  const std::size_t pairs = out.row[n];
  out.col.resize(pairs);
  out.viscous.resize(options.viscous ? pairs : 0);
  out.viscous_scale.assign(options.viscous && options.renormalised_viscosity ? n : 0, 1.0);
  out.thermal.resize(options.conduction ? pairs : 0);
  const bool with_div = options.conduction && options.conduction->with_div_r;
  const double h = kernel.h, eta2 = 0.01 * h * h;
  const auto nu_of = [&](std::uint32_t j) {
    return s.nu.empty() ? phases.nu[static_cast<std::size_t>(s.phase[j])] : double(s.nu[j]);
  };
  std::atomic<bool> changed{false};
  for_each_particle<Dim>(cells, s, 4.0 * h * h, [&](std::uint32_t i, const auto& neighbours) {
    if (s.kind[i] != kFluid) return;
    thread_local PairList<Dim, Real> list;
    neighbours.gather(list, false);
    const std::size_t first = out.row[i];
    if (list.n != out.row[i + 1] - first) { // (no throw inside the parallel loop)
      changed = true;
      return;
    }
    const double m_i = s.mass[i], rho_i = s.rho[i], nu_i = nu_of(i);
    const auto p_i = static_cast<std::size_t>(s.phase[i]);
    double div = 0.0, norm = 0.0, viscous_norm = 0.0;
    for (std::size_t q = 0; q < list.n; ++q) {
      const std::uint32_t j = list.j[q];
      const double r2 = list.r2[q];
      const double r_grad = double(kernel.grad_factor(std::sqrt(list.r2[q]))) * r2;
      const double G = -r_grad / (r2 + eta2);
      const double m_j = s.mass[j], rho_j = s.rho[j];
      out.col[first + q] = j;
      if (options.viscous) {
        const double nu_j = nu_of(j), nu_sum = nu_i + nu_j;
        const double nu_ij = nu_sum > 0 ? 2.0 * nu_i * nu_j / nu_sum : 0.0;
        out.viscous[first + q] = m_i * m_j * 4.0 * nu_ij / (rho_i + rho_j) * G;
        viscous_norm += (m_j / rho_j) * r2 * G; // walls too: the no-slip holds at them
      }
      if (options.conduction) {
        const auto& c = *options.conduction;
        const bool fluid_j = s.kind[j] == kFluid;
        const bool conducting_j = conducts(s, j);
        const double kappa = pair_conductance(c.conductivity[p_i],
                                              c.conductivity[static_cast<std::size_t>(s.phase[j])],
                                              true, fluid_j, conducting_j);
        out.thermal[first + q] = m_i * m_j / (rho_i * rho_j) * kappa * G;
        if (conducting_j) norm += (m_j / rho_j) * r2 * G;
        if (with_div && (!fluid_j || s.phase[j] == s.phase[i])) div += -(m_j / rho_j) * r_grad;
      }
    }
    if (with_div) s.div_r[i] = static_cast<Real>(div);
    if (options.conduction)
      s.conduction_scale[i] = static_cast<Real>(conduction_scale_from<Dim>(norm));
    if (options.renormalised_viscosity)
      out.viscous_scale[i] = conduction_scale_from<Dim>(viscous_norm);
  });
  if (changed) throw std::logic_error("pair weights: the cell list changed since the rates pass");
  // The renormalised viscosity, likewise (walls: c_i).
  if (options.viscous && options.renormalised_viscosity) {
    const auto rows = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t r = 0; r < rows; ++r) {
      const auto i = static_cast<std::size_t>(r);
      const double c_i = out.viscous_scale[i];
      for (std::size_t q = out.row[i]; q < out.row[i + 1]; ++q) {
        const std::uint32_t j = out.col[q];
        out.viscous[q] *= s.kind[j] == kFluid ? 0.5 * (c_i + out.viscous_scale[j]) : c_i;
      }
    }
  }
  // The conduction renormalisation, (c_i + c_j) / 2 (c_i against a wall): heat_conduction.hpp.
  if (options.conduction) {
    const auto rows = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t r = 0; r < rows; ++r) {
      const auto i = static_cast<std::size_t>(r);
      const double c_i = s.kind[i] == kFluid ? double(s.conduction_scale[i]) : 1.0;
      for (std::size_t q = out.row[i]; q < out.row[i + 1]; ++q) {
        const std::uint32_t j = out.col[q];
        out.thermal[q] *= s.kind[j] == kFluid ? 0.5 * (c_i + double(s.conduction_scale[j])) : c_i;
      }
    }
  }
}

} // namespace intusph
