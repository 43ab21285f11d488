// Kernel gradient correction (replaces SPHysics kernel_correction_KGC, pre_celij_KGC,
// pre_self_KGC; Bonet & Lok 1999): grad W_ij is replaced by L_i grad W_ij with
//   L_i = M_i^-1,  M_i = - sum_j V_j grad_i W_ij (x) x_ij,   V_j = m_j / rho_j,
// so that gradients of linear fields are exact on any particle arrangement. Without it the
// SPH divergence of a smooth velocity field is biased on a strained lattice, by an amount set
// by the strain rather than the spacing. Fluid particles are corrected over all their
// neighbours; boundary particles keep L = I. As the original (ac_KGC_2D), M is symmetrised
// first, and corrected only where it is well conditioned: |det M| > 0.01 and every diagonal
// entry above 0.25 in magnitude (M is I on a full support, so the thresholds are absolute).
// Elsewhere, e.g. at a free surface or in a splash, L = I. The 3-D path applies the same test.
#pragma once

#include "sph/physics/cell_list.hpp"
#include "sph/physics/neighbour_loop.hpp"
#include "sph/physics/particle_state.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace intusph {

// grad_i W_ij = F dx (F = kernel.grad_factor(r)), or L_i F dx with the correction: what every
// pass that uses the corrected gradient evaluates per pair.
template <int Dim, bool Corrected, class Real>
inline void kernel_gradient(const Real* L, Real F, const Real* dx, Real* grad) {
  for (int a = 0; a < Dim; ++a) {
    if constexpr (Corrected) {
      grad[a] = 0;
      for (int b = 0; b < Dim; ++b)
        grad[a] += L[a * Dim + b] * F * dx[b];
    } else {
      grad[a] = F * dx[a];
    }
  }
}

// The original's test on the symmetrised M (ac_KGC_2D): invert only a well-conditioned M.
template <class Matrix> bool gradient_correction_applies(const Matrix& symmetric) {
  using Real = typename Matrix::Scalar;
  bool ok = std::fabs(symmetric.determinant()) > Real(0.01);
  for (int a = 0; a < symmetric.rows(); ++a)
    ok = ok && std::fabs(symmetric(a, a)) > Real(0.25);
  return ok;
}

template <int Dim, class Kernel, class Real>
void compute_gradient_correction(ParticleState<Dim, Real>& s, const CellList<Dim>& cells,
                                 const Kernel& kernel) {
  using Matrix = Eigen::Matrix<Real, Dim, Dim>;
  const double support2 = 4.0 * kernel.h * kernel.h;
  for_each_particle<Dim>(cells, s, support2, [&](std::uint32_t i, const auto& neighbours) {
    Matrix L = Matrix::Identity();
    if (s.kind[i] == kFluid) {
      Matrix M = Matrix::Zero();
      neighbours.for_each([&](std::uint32_t j, const Real* dx, Real r2) {
        const Eigen::Map<const Eigen::Matrix<Real, Dim, 1>> r(dx);
        M.noalias() -=
            (s.mass[j] / s.rho[j] * kernel.grad_factor(std::sqrt(r2))) * r * r.transpose();
      });
      const Matrix symmetric = Real(0.5) * (M + M.transpose());
      if (gradient_correction_applies(symmetric)) L = symmetric.inverse();
    }
    for (int a = 0; a < Dim; ++a)
      for (int b = 0; b < Dim; ++b)
        s.correction[a * Dim + b][i] = L(a, b);
  });
}

} // namespace intusph
