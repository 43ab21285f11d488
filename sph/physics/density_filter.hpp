// Density re-initialisation every N steps (replaces SPHysics densityFilter_Shepard,
// densityFilter_MLS, ac_Shepard, ac_MLS, pre_celij_* and LU_decomposition).
//
// Thesis 5.47-5.48 (Shepard): rho_i = sum_j m_j W_ij / sum_j (m_j / rho_j) W_ij, self term
// included. MLS (Dilts; Colagrossi & Landrini) as SPHysics has it: the first column beta of
// A^-1, A = sum_j W_ij V_j [1, r_ij; r_ij, r_ij r_ij^T], gives rho_i = sum_j m_j W_ij
// (beta_0 + beta . r_ij); a singular A falls back to Shepard's beta_0 = 1 / A_00. As in
// SPHysics only fluid particles take part, as centres and as neighbours.
#pragma once

#include "sph/physics/cell_list.hpp"
#include "sph/physics/kernels.hpp"
#include "sph/physics/neighbour_loop.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/phase_table.hpp"

#include <Eigen/Dense>

#include <cmath>

#include <vector>

namespace intusph {

template <int Dim, class Kernel, class Real>
void density_filter(ParticleState<Dim, Real>& s, const CellList<Dim>& cells, const Kernel& kernel,
                    const PhaseTable& phases, DensityFilterType type,
                    std::vector<double>& scratch) {
  const double support2 = 4.0 * kernel.h * kernel.h;
  const double w0 = kernel.w(0.0);
  scratch.assign(s.size(), 0.0);
  using Matrix = Eigen::Matrix<double, Dim + 1, Dim + 1>;
  using Basis = Eigen::Matrix<double, Dim + 1, 1>;
  for_each_particle<Dim>(cells, s, support2, [&](std::uint32_t i, const auto& neighbours) {
    if (s.kind[i] != kFluid) {
      scratch[i] = s.rho[i];
      return;
    }
    auto fluid_neighbours = [&](auto&& f) {
      neighbours.for_each([&](std::uint32_t j, const Real* dx, Real r2) {
        if (s.kind[j] != kFluid) return;
        Basis basis;
        basis[0] = 1.0;
        for (int d = 0; d < Dim; ++d)
          basis[d + 1] = dx[d];
        f(j, basis, kernel.w(std::sqrt(r2)));
      });
    };
    if (type == DensityFilterType::Shepard) {
      double num = s.mass[i] * w0, den = s.mass[i] / s.rho[i] * w0;
      fluid_neighbours([&](std::uint32_t j, const Basis&, double w) {
        num += s.mass[j] * w;
        den += s.mass[j] / s.rho[j] * w;
      });
      scratch[i] = num / den;
      return;
    }
    // MLS: first sweep builds A, the second sums with the corrected kernel.
    Matrix A = Matrix::Zero();
    fluid_neighbours([&](std::uint32_t j, const Basis& basis, double w) {
      A.noalias() += (w * s.mass[j] / s.rho[j]) * basis * basis.transpose();
    });
    A(0, 0) += w0 * s.mass[i] / s.rho[i];
    Basis beta = Basis::Zero();
    const double scale = A.cwiseAbs().maxCoeff();
    if (scale > 0 && std::fabs(A.determinant()) > 1e-12 * std::pow(scale, Dim + 1))
      beta = A.inverse().col(0);
    else
      beta[0] = 1.0 / A(0, 0);
    double sum = beta[0] * w0 * s.mass[i];
    fluid_neighbours([&](std::uint32_t j, const Basis& basis, double w) {
      sum += s.mass[j] * w * beta.dot(basis);
    });
    scratch[i] = sum;
  });
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != kFluid) continue;
    s.rho[i] = scratch[i];
    phases.refresh_pressure(s, i);
  }
}

} // namespace intusph
