// Smoothing kernels, support 2h (replaces SPHysics kernel_gaussian, kernel_quadratic,
// kernel_cubic, kernel_wendland5 and their constants in getdata).
//
// Thesis 5.10-5.12 (cubic spline of Monaghan & Lattanzio), 5.19 (quintic Wendland) plus the
// quadratic (Johnson et al.) and Gaussian kernels SPHysics offers, each normalised in 2-D and
// 3-D. w(r) is W(r, h); grad_factor(r) is F with grad_i W_ij = F(r) (x_i - x_j). The exact
// normalisation constants are used (SPHysics truncates Wendland's 7/(4 pi) to 0.557).
// The Gaussian is truncated at 2h like the cell search; its 2-D mass defect there is 2e-2.
#pragma once

#include "sph/io/params.hpp"

#include <algorithm>

#include <cmath>
#include <numbers>

namespace intusph::kernels {

inline constexpr double pi = std::numbers::pi;

template <int Dim, class Real = double> struct CubicSpline {
  Real h, alpha, inv_h;
  explicit CubicSpline(double h_)
      : h(h_), alpha(Dim == 2 ? 10.0 / (7.0 * pi * h_ * h_) : 1.0 / (pi * h_ * h_ * h_)),
        inv_h(1.0 / h_) {}
  Real w(Real r) const {
    const Real q = r * inv_h;
    if (q < Real(1.0)) return alpha * (Real(1.0) - Real(1.5) * q * q + Real(0.75) * q * q * q);
    if (q < Real(2.0)) {
      const Real t = Real(2.0) - q;
      return Real(0.25) * alpha * t * t * t;
    }
    return Real(0.0);
  }
  Real grad_factor(Real r) const {
    const Real q = r * inv_h;
    if (q < Real(1.0)) return alpha * inv_h * (-Real(3.0) * q + Real(2.25) * q * q) / r;
    if (q < Real(2.0)) {
      const Real t = Real(2.0) - q;
      return -Real(0.75) * alpha * inv_h * t * t / r;
    }
    return Real(0.0);
  }
  // SPHysics uses Monaghan's (2000) tensile correction with this kernel and the Gaussian;
  // here the reference spacing is Delta p = h / 1.5.
  static constexpr bool tensile_correction = true;
  Real w_delta_p() const { return w(h / Real(1.5)); }
};

template <int Dim, class Real = double> struct Quadratic {
  Real h, alpha, inv_h;
  explicit Quadratic(double h_)
      : h(h_), alpha(Dim == 2 ? 2.0 / (pi * h_ * h_) : 5.0 / (4.0 * pi * h_ * h_ * h_)),
        inv_h(1.0 / h_) {}
  Real w(Real r) const {
    const Real q = r * inv_h;
    return q < Real(2.0) ? alpha * (Real(0.1875) * q * q - Real(0.75) * q + Real(0.75)) : Real(0.0);
  }
  Real grad_factor(Real r) const {
    const Real q = r * inv_h;
    return q < Real(2.0) ? alpha * inv_h * (Real(0.375) * q - Real(0.75)) / r : Real(0.0);
  }
  static constexpr bool tensile_correction = false;
  Real w_delta_p() const { return Real(1.0); }
};

template <int Dim, class Real = double> struct Wendland {
  Real h, alpha, inv_h;
  explicit Wendland(double h_)
      : h(h_), alpha(Dim == 2 ? 7.0 / (4.0 * pi * h_ * h_) : 21.0 / (16.0 * pi * h_ * h_ * h_)),
        inv_h(1.0 / h_) {}
  // Branch-free (t is clamped at 0 beyond the support), so pair loops that call these
  // vectorise: a compiler may not speculate floating-point work past a branch.
  Real w(Real r) const {
    const Real q = r * inv_h;
    const Real t = std::max(Real(0.0), Real(1.0) - Real(0.5) * q);
    const Real t2 = t * t;
    return alpha * t2 * t2 * (Real(2.0) * q + Real(1.0));
  }
  // -5 alpha q t^3 / (h r) with q / r = 1 / h: no division in the pair loop.
  Real grad_factor(Real r) const {
    const Real q = r * inv_h;
    const Real t = std::max(Real(0.0), Real(1.0) - Real(0.5) * q);
    return -Real(5.0) * alpha * inv_h * inv_h * t * t * t;
  }
  static constexpr bool tensile_correction = false;
  Real w_delta_p() const { return Real(1.0); }
};

template <int Dim, class Real = double> struct Gaussian {
  Real h, alpha, inv_h;
  explicit Gaussian(double h_)
      : h(h_), alpha(Dim == 2 ? 1.0 / (pi * h_ * h_) : 1.0 / (std::pow(pi, 1.5) * h_ * h_ * h_)),
        inv_h(1.0 / h_) {}
  Real w(Real r) const {
    const Real q = r * inv_h;
    return q < Real(2.0) ? alpha * std::exp(-q * q) : Real(0.0);
  }
  Real grad_factor(Real r) const {
    const Real q = r * inv_h;
    return q < Real(2.0) ? -Real(2.0) * alpha * inv_h * inv_h * std::exp(-q * q) : Real(0.0);
  }
  // SPHysics's kernel_gaussian sets index_tensile = 1 as the cubic spline does, with
  // W(Delta p) = a2 exp(-0.5), i.e. Delta p = h / sqrt(2).
  static constexpr bool tensile_correction = true;
  Real w_delta_p() const { return alpha * std::exp(Real(-0.5)); }
};

// Calls f(kernel) with the kernel object chosen at run time, so inner loops are compiled
// once per kernel and never branch on the kernel type per pair.
template <int Dim, class Real = double, class F>
decltype(auto) with_kernel(KernelType type, double h, F&& f) {
  switch (type) {
  case KernelType::CubicSpline:
    return f(CubicSpline<Dim, Real>(h));
  case KernelType::Quadratic:
    return f(Quadratic<Dim, Real>(h));
  case KernelType::Gaussian:
    return f(Gaussian<Dim, Real>(h));
  case KernelType::Wendland:
    break;
  }
  return f(Wendland<Dim, Real>(h));
}

} // namespace intusph::kernels
