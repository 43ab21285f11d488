// The backward-Euler systems of the implicit steps (no SPHysics counterpart), solved
// matrix-free by Eigen's ConjugateGradient:
//
//   (D + dt L) x = D x_old + dt s,   (L x)_i = sum_j w_ij (x_i - x_j)   (pair_operator.hpp),
//
// D = m_i for a velocity component, m_i c_i for the temperature (plus dt h A on the free
// surface), s the sources (walls held at a value, the gas at a free surface). Rows of particles
// whose value is prescribed (walls, inactive particles) are the identity and their columns move
// to the right-hand side, so the system stays symmetric positive definite. The operator's
// action is computed from the pair weights, never assembled into a matrix; the Jacobi
// preconditioner takes its diagonal. Eigen's vector reductions run on one thread and the
// product sums each row in neighbour order, so a solve gives the same bits for any thread count.
#pragma once

#include "sph/physics/pair_operator.hpp"

#include <Eigen/Core>
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <utility>

#include <cstdint>
#include <vector>

namespace intusph {

class PairLaplacianSystem;

} // namespace intusph

namespace Eigen::internal {
// Eigen's matrix-free interface: the operator behaves as a sparse matrix in products.
template <>
struct traits<intusph::PairLaplacianSystem> : public traits<Eigen::SparseMatrix<double>> {};
} // namespace Eigen::internal

namespace intusph {

class PairLaplacianSystem : public Eigen::EigenBase<PairLaplacianSystem> {
public:
  using Scalar = double;
  using RealScalar = double;
  using StorageIndex = int;
  enum {
    ColsAtCompileTime = Eigen::Dynamic,
    MaxColsAtCompileTime = Eigen::Dynamic,
    IsRowMajor = false
  };

  // weights: one of the PairWeights arrays; mass: D's base per row (m_i or m_i c_i); fixed:
  // rows held at their value; extra: a further diagonal term per row (0 where none).
  PairLaplacianSystem(const PairWeights& pairs, const std::vector<double>& weights,
                      const std::vector<double>& mass, const std::vector<std::uint8_t>& fixed,
                      const std::vector<double>& extra, double dt)
      : pairs_(pairs), weights_(weights), mass_(mass), fixed_(fixed), extra_(extra), dt_(dt),
        diagonal_(static_cast<Eigen::Index>(pairs.size())) {
    const auto n = static_cast<std::ptrdiff_t>(pairs.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (fixed_[u]) {
        diagonal_[i] = 1.0;
        continue;
      }
      double sum = 0.0;
      for (std::size_t q = pairs_.row[u]; q < pairs_.row[u + 1]; ++q)
        sum += weights_[q];
      diagonal_[i] = mass_[u] + dt_ * (sum + extra_[u]);
    }
  }

  Eigen::Index rows() const {
    return diagonal_.size();
  }
  Eigen::Index cols() const {
    return diagonal_.size();
  }
  const Eigen::VectorXd& diagonal() const {
    return diagonal_;
  }
  const PairWeights& pairs() const {
    return pairs_;
  }
  const std::vector<double>& weights() const {
    return weights_;
  }
  const std::vector<std::uint8_t>& fixed() const {
    return fixed_;
  }
  double dt() const {
    return dt_;
  }

  // y = A x
  void apply(const double* x, double* y) const {
    const auto n = static_cast<std::ptrdiff_t>(pairs_.size());
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (fixed_[u]) {
        y[i] = x[i];
        continue;
      }
      double off = 0.0;
      for (std::size_t q = pairs_.row[u]; q < pairs_.row[u + 1]; ++q) {
        const std::uint32_t j = pairs_.col[q];
        off += fixed_[j] ? 0.0 : weights_[q] * x[j];
      }
      y[i] = diagonal_[i] * x[i] - dt_ * off;
    }
  }

  // The right-hand side D x_old + dt (sources + sum over prescribed neighbours of w_ij x_j);
  // prescribed rows take their own value. source: per row, W (or kg m/s^2); may be empty.
  Eigen::VectorXd right_hand_side(const Eigen::VectorXd& old_values,
                                  const std::vector<double>& source) const {
    const auto n = static_cast<std::ptrdiff_t>(pairs_.size());
    Eigen::VectorXd b(n);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (fixed_[u]) {
        b[i] = old_values[i];
        continue;
      }
      double held = 0.0;
      for (std::size_t q = pairs_.row[u]; q < pairs_.row[u + 1]; ++q) {
        const std::uint32_t j = pairs_.col[q];
        held += fixed_[j] ? weights_[q] * old_values[j] : 0.0;
      }
      b[i] = mass_[u] * old_values[i] + dt_ * (held + (source.empty() ? 0.0 : source[u]));
    }
    return b;
  }

  template <class Rhs>
  Eigen::Product<PairLaplacianSystem, Rhs, Eigen::AliasFreeProduct>
  operator*(const Eigen::MatrixBase<Rhs>& x) const {
    return Eigen::Product<PairLaplacianSystem, Rhs, Eigen::AliasFreeProduct>(*this, x.derived());
  }

private:
  const PairWeights& pairs_;
  const std::vector<double>& weights_;
  const std::vector<double>& mass_;
  const std::vector<std::uint8_t>& fixed_;
  const std::vector<double>& extra_;
  double dt_;
  Eigen::VectorXd diagonal_;
};

// The Jacobi preconditioner from the operator's diagonal (Eigen's DiagonalPreconditioner reads
// the diagonal of a stored matrix, which a matrix-free operator does not have).
class JacobiPreconditioner : public Eigen::DiagonalPreconditioner<double> {
public:
  JacobiPreconditioner() = default;
  template <class M> JacobiPreconditioner& analyzePattern(const M&) { return *this; }
  template <class M> JacobiPreconditioner& factorize(const M& m) {
    m_invdiag = m.diagonal().cwiseInverse();
    m_isInitialized = true;
    return *this;
  }
  template <class M> JacobiPreconditioner& compute(const M& m) { return factorize(m); }
};

// Two-level smoothed aggregation (Vanek, Mandel & Brezina 1996) for the viscous system of a
// creeping melt. There dt nu / h^2 is 1e6 and more, so A is almost the pair Laplacian alone,
// and Jacobi-CG needs iterations in proportion to the melt's extent in particles (about 1,500
// a solve in the coating's foam, whose cells hang from walls two particles thick: 73 % of its
// step). The coarse space carries those slow, smooth modes:
//   - aggregates: each free particle with its strong neighbours (w_ij at least a quarter of
//     its largest), greedily in index order, the rest joined to a neighbouring aggregate;
//   - prolongator P = (I - omega D^-1 A) P0, P0 the aggregates' indicator, omega = 2/3
//     (D^-1 A has its spectrum in (0, 2]: A is diagonally dominant);
//   - coarse matrix P^T A P, factorised once (sparse LDL^T);
//   - applied as a symmetric two-level cycle: damped Jacobi, coarse correction, damped Jacobi,
//     so CG keeps a symmetric positive definite preconditioner.
// Built sequentially in a fixed order and applied row by row: the same bits for any number of
// threads. Prescribed rows (walls) have no coarse unknown and keep the identity.
class AggregationPreconditioner {
public:
  using StorageIndex = int;
  using RowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
  AggregationPreconditioner() = default;
  template <class M> AggregationPreconditioner& analyzePattern(const M&) { return *this; }
  template <class M> AggregationPreconditioner& factorize(const M& A) { return compute(A); }

  AggregationPreconditioner& compute(const PairLaplacianSystem& A) {
    const std::size_t n = A.pairs().size();
    const auto& rows = A.pairs().row;
    const auto& cols = A.pairs().col;
    const auto& w = A.weights();
    const auto& fixed = A.fixed();
    // A itself, rows sorted by column (Eigen's products expect it).
    std::vector<int> outer(n + 1, 0);
    std::vector<int> inner;
    std::vector<double> values;
    inner.reserve(rows[n] + n), values.reserve(rows[n] + n);
    std::vector<std::pair<int, double>> row;
    for (std::size_t i = 0; i < n; ++i) {
      row.clear();
      row.emplace_back(static_cast<int>(i), A.diagonal()[static_cast<Eigen::Index>(i)]);
      if (!fixed[i])
        for (std::size_t q = rows[i]; q < rows[i + 1]; ++q)
          if (!fixed[cols[q]] && cols[q] != i)
            row.emplace_back(static_cast<int>(cols[q]), -A.dt() * w[q]);
      std::sort(row.begin(), row.end(),
                [](const auto& a, const auto& b) { return a.first < b.first; });
      for (const auto& [j, v] : row)
        inner.push_back(j), values.push_back(v);
      outer[i + 1] = static_cast<int>(inner.size());
    }
    matrix_ = Eigen::Map<const RowMatrix>(
        static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n),
        static_cast<Eigen::Index>(inner.size()), outer.data(), inner.data(), values.data());
    inverse_diagonal_ = A.diagonal().cwiseInverse();
    // Aggregates over the strong connections.
    constexpr double kStrong = 0.25;
    std::vector<int> aggregate(n, -1);
    const auto strong = [&](std::size_t i, std::size_t q, double largest) {
      return !fixed[cols[q]] && cols[q] != i && w[q] >= kStrong * largest;
    };
    std::vector<double> largest(n, 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t q = rows[i]; q < rows[i + 1]; ++q)
        if (!fixed[cols[q]] && cols[q] != i) largest[i] = std::max(largest[i], w[q]);
    int count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (fixed[i] || aggregate[i] >= 0) continue;
      bool free_around = true;
      for (std::size_t q = rows[i]; q < rows[i + 1] && free_around; ++q)
        free_around = !strong(i, q, largest[i]) || aggregate[cols[q]] < 0;
      if (!free_around) continue;
      aggregate[i] = count;
      for (std::size_t q = rows[i]; q < rows[i + 1]; ++q)
        if (strong(i, q, largest[i])) aggregate[cols[q]] = count;
      ++count;
    }
    for (std::size_t i = 0; i < n; ++i) { // the rest join their strongest aggregated neighbour
      if (fixed[i] || aggregate[i] >= 0) continue;
      double best = -1;
      int join = -1;
      for (std::size_t q = rows[i]; q < rows[i + 1]; ++q)
        if (!fixed[cols[q]] && cols[q] != i && aggregate[cols[q]] >= 0 && w[q] > best)
          best = w[q], join = aggregate[cols[q]];
      aggregate[i] = join >= 0 ? -2 - join : -1; // (marked: joined after this sweep)
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (fixed[i]) continue;
      if (aggregate[i] <= -2)
        aggregate[i] = -2 - aggregate[i];
      else if (aggregate[i] < 0)
        aggregate[i] = count++; // isolated: its own
    }
    coarse_size_ = count;
    if (count == 0) {
      info_ = Eigen::Success;
      return *this;
    }
    std::vector<Eigen::Triplet<double, int>> entries;
    entries.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
      if (!fixed[i]) entries.emplace_back(static_cast<int>(i), aggregate[i], 1.0);
    RowMatrix tentative(static_cast<Eigen::Index>(n), count);
    tentative.setFromTriplets(entries.begin(), entries.end());
    constexpr double kOmega = 2.0 / 3.0;
    const RowMatrix smoothing = inverse_diagonal_.asDiagonal() * matrix_;
    prolongation_ = tentative - kOmega * RowMatrix(smoothing * tentative);
    prolongation_.prune(0.0);
    restriction_ = prolongation_.transpose();
    const Eigen::SparseMatrix<double> coarse = restriction_ * RowMatrix(matrix_ * prolongation_);
    coarse_.compute(coarse);
    info_ = coarse_.info();
    return *this;
  }

  template <class Rhs> Eigen::VectorXd solve(const Eigen::MatrixBase<Rhs>& r) const {
    constexpr double kSmoothing = 2.0 / 3.0;
    Eigen::VectorXd z = kSmoothing * inverse_diagonal_.cwiseProduct(r);
    if (coarse_size_ > 0) {
      work_.noalias() = matrix_ * z;
      work_ = r - work_;
      coarse_rhs_.noalias() = restriction_ * work_;
      coarse_x_ = coarse_.solve(coarse_rhs_);
      z.noalias() += prolongation_ * coarse_x_;
    }
    work_.noalias() = matrix_ * z;
    z += kSmoothing * inverse_diagonal_.cwiseProduct(r - work_);
    return z;
  }
  Eigen::ComputationInfo info() const { return info_; }

private:
  RowMatrix matrix_, prolongation_, restriction_;
  Eigen::VectorXd inverse_diagonal_;
  mutable Eigen::VectorXd work_, coarse_rhs_, coarse_x_; // solve()'s (no allocation per call)
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> coarse_;
  Eigen::ComputationInfo info_ = Eigen::Success;
  int coarse_size_ = 0;
};

struct SolveReport {
  bool converged = true;
  long iterations = 0;
  double residual = 0.0; // relative, |b - A x| / |b|
};

// CG on one system, its preconditioner built once for several right-hand sides (the velocity
// components share one A).
template <class Preconditioner> class ImplicitSolver {
public:
  ImplicitSolver(const PairLaplacianSystem& A, double tolerance, int max_iterations) {
    cg_.setTolerance(tolerance);
    cg_.setMaxIterations(max_iterations);
    cg_.compute(A);
  }
  // Solves A x = b from the initial guess x (overwritten with the solution).
  SolveReport solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
    x = cg_.solveWithGuess(b, x);
    SolveReport report;
    report.converged = cg_.info() == Eigen::Success;
    report.iterations = static_cast<long>(cg_.iterations());
    report.residual = cg_.error();
    return report;
  }

private:
  Eigen::ConjugateGradient<PairLaplacianSystem, Eigen::Lower | Eigen::Upper, Preconditioner> cg_;
};

// Solves A x = b from the initial guess x (overwritten with the solution), Jacobi-CG.
inline SolveReport solve_implicit(const PairLaplacianSystem& A, const Eigen::VectorXd& b,
                                  Eigen::VectorXd& x, double tolerance, int max_iterations) {
  return ImplicitSolver<JacobiPreconditioner>(A, tolerance, max_iterations).solve(b, x);
}

} // namespace intusph

namespace Eigen::internal {
// y += alpha A x for the matrix-free operator (how ConjugateGradient applies it).
template <class Rhs>
struct generic_product_impl<intusph::PairLaplacianSystem, Rhs, SparseShape, DenseShape, GemvProduct>
    : generic_product_impl_base<intusph::PairLaplacianSystem, Rhs,
                                generic_product_impl<intusph::PairLaplacianSystem, Rhs>> {
  using Scalar = typename Product<intusph::PairLaplacianSystem, Rhs>::Scalar;
  template <class Dest>
  static void scaleAndAddTo(Dest& dst, const intusph::PairLaplacianSystem& lhs, const Rhs& rhs,
                            const Scalar& alpha) {
    const Eigen::Ref<const Eigen::VectorXd> x(rhs);
    Eigen::VectorXd y(lhs.rows());
    lhs.apply(x.data(), y.data());
    dst += alpha * y;
  }
};
} // namespace Eigen::internal
