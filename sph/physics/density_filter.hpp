// Density re-initialisation every N steps (replaces SPHysics densityFilter_Shepard,
// densityFilter_MLS, ac_Shepard, ac_MLS, pre_celij_* and LU_decomposition).
//
// Thesis 5.47-5.48 (Shepard): rho_i = sum_j m_j W_ij / sum_j (m_j / rho_j) W_ij, self term
// included. MLS (Dilts; Colagrossi & Landrini) as SPHysics has it: the first column beta of
// A^-1, A = sum_j W_ij V_j [1, r_ij; r_ij, r_ij r_ij^T], gives rho_i = sum_j m_j W_ij
// (beta_0 + beta . r_ij); a singular A falls back to Shepard's beta_0 = 1 / A_00. As in
// SPHysics only fluid particles take part, as centres and as neighbours.
#pragma once

#include "cell_list.hpp"
#include "kernels.hpp"
#include "particle_state.hpp"
#include "phase_table.hpp"

#include <Eigen/Dense>

#include <cmath>

#include <vector>

namespace intusph {

template <int Dim, class Kernel>
void density_filter(ParticleState<Dim>& s, const CellList<Dim>& cells, const Kernel& kernel,
                    const PhaseTable& phases, DensityFilterType type,
                    std::vector<double>& scratch) {
  const double support2 = 4.0 * kernel.h * kernel.h;
  const double w0 = kernel.w(0.0);
  const long total_cells = cells.total_cells();
  scratch.assign(s.size(), 0.0);
  using Matrix = Eigen::Matrix<double, Dim + 1, Dim + 1>;

#pragma omp parallel for schedule(dynamic, 16)
  for (long c = 0; c < total_cells; ++c) {
    const std::uint32_t begin = cells.cell_begin(c), end = cells.cell_end(c);
    if (begin == end) continue;
    typename CellList<Dim>::NeighbourRange ranges[27];
    const int nranges = cells.neighbours(c, ranges);
    for (std::uint32_t i = begin; i < end; ++i) {
      if (s.kind[i] != kFluid) {
        scratch[i] = s.rho[i];
        continue;
      }
      // Pass over neighbours; MLS needs two (matrix, then corrected sum), done with one
      // loop body parameterised by `sweep`.
      Matrix A = Matrix::Zero();
      double shepard_num = s.mass[i] * w0, shepard_den = s.mass[i] / s.rho[i] * w0;
      Eigen::Matrix<double, Dim + 1, 1> beta = Eigen::Matrix<double, Dim + 1, 1>::Zero();
      double mls_sum = 0.0;
      const int sweeps = type == DensityFilterType::Mls ? 2 : 1;
      for (int sweep = 0; sweep < sweeps; ++sweep) {
        for (int r = 0; r < nranges; ++r) {
          const auto& range = ranges[r];
          for (std::uint32_t j = range.begin; j < range.end; ++j) {
            if (j == i || s.kind[j] != kFluid) continue;
            Eigen::Matrix<double, Dim + 1, 1> basis;
            double r2 = 0.0;
            basis[0] = 1.0;
            for (int d = 0; d < Dim; ++d) {
              basis[d + 1] = s.x[d][i] - (s.x[d][j] + range.shift[d]);
              r2 += basis[d + 1] * basis[d + 1];
            }
            if (r2 >= support2 || r2 < 1e-18) continue;
            const double w = kernel.w(std::sqrt(r2));
            if (type == DensityFilterType::Shepard) {
              shepard_num += s.mass[j] * w;
              shepard_den += s.mass[j] / s.rho[j] * w;
            } else if (sweep == 0) {
              A.noalias() += (w * s.mass[j] / s.rho[j]) * basis * basis.transpose();
            } else {
              mls_sum += s.mass[j] * w * beta.dot(basis);
            }
          }
        }
        if (type == DensityFilterType::Mls && sweep == 0) {
          A(0, 0) += w0 * s.mass[i] / s.rho[i];
          const double scale = A.cwiseAbs().maxCoeff();
          if (scale > 0 && std::fabs(A.determinant()) > 1e-12 * std::pow(scale, Dim + 1)) {
            beta = A.inverse().col(0);
          } else {
            beta.setZero();
            beta[0] = 1.0 / A(0, 0);
          }
        }
      }
      scratch[i] = type == DensityFilterType::Shepard ? shepard_num / shepard_den
                                                      : mls_sum + beta[0] * w0 * s.mass[i];
    }
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] != kFluid) continue;
    s.rho[i] = scratch[i];
    s.p[i] = phases.pressure(s.phase[i], s.rho[i]);
    s.cs[i] = phases.sound_speed(s.phase[i], s.rho[i]);
  }
}

} // namespace intusph
