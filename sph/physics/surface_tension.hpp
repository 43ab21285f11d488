// Surface tension (thesis addition to SPHysics; thesis 5.58-5.65), after Hu & Adams (2006),
// "A multi-phase SPH method for macroscopic and mesoscopic flows", J. Comput. Phys. 213,
// and its form in Adami et al. (2010) as PySPH implements it (AdamiColorGradient).
//
// For each surface-tension pair (a, b) the colour function is C = 1 on phase b and 0 on
// phase a (5.61); particles of other phases see neither. Its gradient (5.60) uses the
// density-weighted interparticle colour of Hu & Adams,
//   grad C_i = (1/V_i) sum_j (V_i^2 + V_j^2) c_ij grad_i W_ij,
//   c_ij = rho_j/(rho_i+rho_j) C_i + rho_i/(rho_i+rho_j) C_j,   V = m / rho,
// and the surface stress is Hu & Adams's (the thesis's 5.63 is garbled in print):
//   Phi_i = sigma / |grad C| (|grad C|^2 I / d - grad C grad C),
// with d the dimension, or d = 1 (Wu et al.'s sigma (I - n n) |grad C|) as the option
// `surface_tension_model: wu`. The two differ by an isotropic term that leaves the pressure
// jump unchanged. In a thermal run sigma may follow the temperature (a table, sigma(T_i) in
// Phi_i). The momentum term 5.64 is added in the interaction pass:
//   dv_i/dt += sum_j m_j (Phi_i + Phi_j) / (rho_i rho_j) . grad_i W_ij.
#pragma once

#include "materials/property_tables.hpp"
#include "sph/physics/cell_list.hpp"
#include "sph/physics/neighbour_loop.hpp"
#include "sph/physics/particle_state.hpp"

#include <cmath>
#include <vector>

namespace intusph {

struct SurfaceTensionTerm {
  int phase_a, phase_b;
  double sigma;
  // sigma(T) in a thermal run (evaluated at the particle's temperature); null: the constant.
  const materials::TemperatureProperty* sigma_of_temperature = nullptr;
};

// Phi_i from i's colour gradient for each term (grad[t Dim + d], where the term applies to i:
// applies(t)): 5.62-5.63 summed over the terms, and whether any gradient is large enough to
// be an interface.
template <int Dim, class Real, class Applies>
void set_surface_stress(ParticleState<Dim, Real>& s, std::uint32_t i,
                        const std::vector<SurfaceTensionTerm>& pairs, Applies&& applies,
                        const double* grad, double tiny, double d_inv) {
  double phi[Dim * Dim] = {};
  bool stressed = false;
  for (std::size_t t = 0; t < pairs.size(); ++t) {
    if (!applies(t)) continue;
    double norm2 = 0.0;
    for (int d = 0; d < Dim; ++d)
      norm2 += grad[t * Dim + d] * grad[t * Dim + d];
    const double norm = std::sqrt(norm2);
    if (norm < tiny) continue;
    stressed = true;
    const auto& pair = pairs[t];
    const double sigma = pair.sigma_of_temperature
                             ? pair.sigma_of_temperature->at(double(s.temperature[i]))
                             : pair.sigma;
    for (int a = 0; a < Dim; ++a)
      for (int b = 0; b < Dim; ++b)
        phi[a * Dim + b] +=
            sigma / norm * ((a == b ? norm2 * d_inv : 0.0) - grad[t * Dim + a] * grad[t * Dim + b]);
  }
  for (int k = 0; k < Dim * Dim; ++k)
    s.surface_stress[k][i] = phi[k];
  s.on_interface[i] = stressed ? 1 : 0;
}

// The pair-once form: the interparticle colour c_ij and V_i^2 + V_j^2 are symmetric in
// (i, j) and grad_j W_ji = -grad_i W_ij, so each pair is met once and adds to both sides'
// gradients, for each term that applies to that side. A term applies to i where i has one
// of its phases and the other is in i's cell neighbourhood (the gather form's "a candidate
// of the other colour": the same set). Up to 8 terms.
template <int Dim, class Kernel, class Real>
void compute_surface_stress_pair_once(ParticleState<Dim, Real>& s, const CellList<Dim>& cells,
                                      const Kernel& kernel,
                                      const std::vector<SurfaceTensionTerm>& pairs, bool wu_form) {
  // (the rates pass writes the float scan positions after this one: written here too)
  const auto* scan = write_scan_positions(s, cells, 2.0 * kernel.h);
  const double support2 = 4.0 * kernel.h * kernel.h;
  const double tiny = 1e-6 / kernel.h;
  const double d_inv = wu_form ? 1.0 : 1.0 / Dim;
  const std::size_t n = s.size(), n_terms = pairs.size();
  const long total_cells = cells.total_cells();
  // The calling thread's buffers, named by references: the parallel loops and the sweep's
  // threads must all see these, and a thread_local name would be each thread's own.
  static thread_local std::vector<std::uint8_t> terms_buffer, owns_buffer;
  static thread_local std::vector<std::uint64_t> phases_buffer;
  static thread_local std::vector<double> gradients_buffer;
  std::vector<std::uint8_t>& terms_of = terms_buffer;
  std::vector<std::uint8_t>& owns = owns_buffer;
  std::vector<std::uint64_t>& phases = phases_buffer;
  std::vector<double>& gradients = gradients_buffer; // n_terms x Dim per particle
  terms_of.assign(n, 0);
  owns.resize(static_cast<std::size_t>(total_cells));
  gradients.assign(n * n_terms * Dim, 0.0);
  cells.neighbourhood_phases_of_every_cell(phases);
#pragma omp parallel for schedule(static)
  for (long c = 0; c < total_cells; ++c) {
    const std::uint64_t seen = phases[static_cast<std::size_t>(c)];
    bool any = false;
    for (std::uint32_t i = cells.cell_begin(c); i < cells.cell_end(c); ++i) {
      unsigned terms = 0;
      for (std::size_t t = 0; t < n_terms; ++t) {
        const int pi = s.phase[i];
        if (pi != pairs[t].phase_a && pi != pairs[t].phase_b) continue;
        const int other = pi == pairs[t].phase_a ? pairs[t].phase_b : pairs[t].phase_a;
        if (seen & CellList<Dim>::phase_bit(other)) terms |= 1u << t;
      }
      terms_of[i] = static_cast<std::uint8_t>(terms);
      any = any || terms != 0;
    }
    owns[static_cast<std::size_t>(c)] = any;
  }
  cells.dilate_over_neighbours(owns); // a cell owns pairs with the particles next to it
  const auto in_term = [&](std::size_t t, int phase) {
    return phase == pairs[t].phase_a || phase == pairs[t].phase_b;
  };
  for_each_particle_forward_where<Dim>(
      cells, s, support2, [&](long c) { return owns[static_cast<std::size_t>(c)] != 0; },
      [&](std::uint32_t i, const auto& neighbours) {
        const unsigned terms_i = terms_of[i];
        const int pi = s.phase[i];
        const double rho_i = s.rho[i], V_i = s.mass[i] / rho_i;
        double grad_i[8][Dim] = {};
        thread_local PairList<Dim, Real> listed; // (the vectorised scan's list)
        neighbours.gather(listed, false, scan);
        for (std::size_t k = 0; k < listed.n; ++k) {
          const std::uint32_t j = listed.j[k];
          const unsigned terms_j = terms_of[j];
          if ((terms_i | terms_j) == 0) continue;
          const Real r2 = listed.r2[k];
          Real dx[Dim];
          for (int d = 0; d < Dim; ++d)
            dx[d] = listed.dx[d][k];
          const int pj = s.phase[j];
          const double rho_j = s.rho[j];
          double V_j = 0.0, F = 0.0; // (found at the first term that needs them)
          bool weighed = false;
          for (std::size_t t = 0; t < n_terms; ++t) {
            const bool to_i = terms_i >> t & 1u, to_j = terms_j >> t & 1u;
            if (!(to_i || to_j) || !in_term(t, pi) || !in_term(t, pj)) continue;
            const bool colour_i = pi == pairs[t].phase_b, colour_j = pj == pairs[t].phase_b;
            // Both colours 0: c_ij is 0 and the pair adds nothing (skipping it leaves every sum's
            // bits as they were); both 1: c_ij is (rho_j + rho_i) / (rho_i + rho_j), exactly 1.
            if (!colour_i && !colour_j) continue;
            const double c_ij = colour_i && colour_j ? 1.0
                                : colour_i           ? rho_j / (rho_i + rho_j)
                                                     : rho_i / (rho_i + rho_j);
            if (!weighed)
              V_j = s.mass[j] / rho_j, F = kernel.grad_factor(std::sqrt(r2)), weighed = true;
            const double w = (V_i * V_i + V_j * V_j) * c_ij * F;
            double* g_j = gradients.data() + (std::size_t{j} * n_terms + t) * Dim;
            for (int d = 0; d < Dim; ++d) {
              if (to_i) grad_i[t][d] += w / V_i * dx[d];
              if (to_j) g_j[d] -= w / V_j * dx[d]; // (no other thread reaches j)
            }
          }
        }
        double* g_i = gradients.data() + std::size_t{i} * n_terms * Dim;
        for (std::size_t t = 0; t < n_terms; ++t)
          for (int d = 0; d < Dim; ++d)
            g_i[t * Dim + d] += grad_i[t][d];
      });
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double grad[8][Dim];
    for (std::size_t t = 0; t < n_terms; ++t)
      for (int d = 0; d < Dim; ++d)
        grad[t][d] = gradients[(i * n_terms + t) * Dim + d];
    const unsigned terms = terms_of[i];
    set_surface_stress(
        s, static_cast<std::uint32_t>(i), pairs, [&](std::size_t t) { return terms >> t & 1u; },
        &grad[0][0], tiny, d_inv);
  }
}

template <int Dim, class Kernel, class Real>
void compute_surface_stress(ParticleState<Dim, Real>& s, const CellList<Dim>& cells,
                            const Kernel& kernel, const std::vector<SurfaceTensionTerm>& pairs,
                            bool wu_form) {
  if (pairs.size() <= 8)
    return compute_surface_stress_pair_once<Dim>(s, cells, kernel, pairs, wu_form);
  const double support2 = 4.0 * kernel.h * kernel.h;
  const double tiny = 1e-6 / kernel.h; // |grad C| below this is no interface
  const double d_inv = wu_form ? 1.0 : 1.0 / Dim;
  std::uint64_t pair_phases = 0;
  for (const auto& pair : pairs)
    pair_phases |= CellList<Dim>::phase_bit(pair.phase_a) | CellList<Dim>::phase_bit(pair.phase_b);
  // A cell whose neighbourhood holds both phases of some pair can carry stress.
  const auto meets = [&](long c) {
    const std::uint64_t seen = cells.neighbourhood_phases(c) & pair_phases;
    for (const auto& pair : pairs)
      if ((seen & CellList<Dim>::phase_bit(pair.phase_a)) &&
          (seen & CellList<Dim>::phase_bit(pair.phase_b)))
        return true;
    return false;
  };
  const auto unstressed = [&](std::uint32_t i) {
    for (int k = 0; k < Dim * Dim; ++k)
      s.surface_stress[k][i] = 0.0;
    s.on_interface[i] = 0;
  };
  for_each_particle_where<Dim>(
      cells, s, support2, meets,
      [&](std::uint32_t i, const auto& neighbours) {
        // (Each thread's own scratch: this body runs on every thread of the loop.)
        thread_local std::vector<double> grads;
        thread_local std::vector<std::uint8_t> applies;
        grads.assign(pairs.size() * Dim, 0.0);
        applies.assign(pairs.size(), 0);
        for (std::size_t t = 0; t < pairs.size(); ++t) {
          const auto& pair = pairs[t];
          const int pi = s.phase[i];
          if (pi != pair.phase_a && pi != pair.phase_b) continue;
          const int other = pi == pair.phase_a ? pair.phase_b : pair.phase_a;
          // Where no neighbour has the other colour the colour is constant and grad C is zero.
          // Hu & Adams's interparticle average would instead turn lattice disorder deep
          // inside a phase into stress (sum (V_i^2 + V_j^2) grad W is not exactly zero).
          if (!neighbours.any_candidate([&](std::uint32_t j) { return s.phase[j] == other; }))
            continue;
          applies[t] = 1;
          const double colour_i = pi == pair.phase_b ? 1.0 : 0.0;
          const double rho_i = s.rho[i], V_i = s.mass[i] / rho_i;
          double* grad = grads.data() + t * Dim;
          neighbours.for_each([&](std::uint32_t j, const Real* dx, Real r2) {
            const int pj = s.phase[j];
            if (pj != pair.phase_a && pj != pair.phase_b) return;
            const double rho_j = s.rho[j], V_j = s.mass[j] / rho_j;
            const double colour_j = pj == pair.phase_b ? 1.0 : 0.0;
            const double c_ij = (rho_j * colour_i + rho_i * colour_j) / (rho_i + rho_j);
            const double f =
                (V_i * V_i + V_j * V_j) / V_i * c_ij * kernel.grad_factor(std::sqrt(r2));
            for (int d = 0; d < Dim; ++d)
              grad[d] += f * dx[d];
          });
        }
        set_surface_stress(
            s, i, pairs, [&](std::size_t t) { return applies[t] != 0; }, grads.data(), tiny, d_inv);
      },
      unstressed);
}

} // namespace intusph
