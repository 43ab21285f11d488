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

#include <cmath>
#include <numbers>

namespace intusph::kernels {

inline constexpr double pi = std::numbers::pi;

template <int Dim> struct CubicSpline {
  double h, alpha, inv_h;
  explicit CubicSpline(double h_)
      : h(h_), alpha(Dim == 2 ? 10.0 / (7.0 * pi * h_ * h_) : 1.0 / (pi * h_ * h_ * h_)),
        inv_h(1.0 / h_) {}
  double w(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return alpha * (1.0 - 1.5 * q * q + 0.75 * q * q * q);
    if (q < 2.0) {
      const double t = 2.0 - q;
      return 0.25 * alpha * t * t * t;
    }
    return 0.0;
  }
  double grad_factor(double r) const {
    const double q = r * inv_h;
    if (q < 1.0) return alpha * inv_h * (-3.0 * q + 2.25 * q * q) / r;
    if (q < 2.0) {
      const double t = 2.0 - q;
      return -0.75 * alpha * inv_h * t * t / r;
    }
    return 0.0;
  }
  // SPHysics uses Monaghan's (2000) tensile correction with this kernel and the Gaussian;
  // here the reference spacing is Delta p = h / 1.5.
  static constexpr bool tensile_correction = true;
  double w_delta_p() const { return w(h / 1.5); }
};

template <int Dim> struct Quadratic {
  double h, alpha, inv_h;
  explicit Quadratic(double h_)
      : h(h_), alpha(Dim == 2 ? 2.0 / (pi * h_ * h_) : 5.0 / (4.0 * pi * h_ * h_ * h_)),
        inv_h(1.0 / h_) {}
  double w(double r) const {
    const double q = r * inv_h;
    return q < 2.0 ? alpha * (0.1875 * q * q - 0.75 * q + 0.75) : 0.0;
  }
  double grad_factor(double r) const {
    const double q = r * inv_h;
    return q < 2.0 ? alpha * inv_h * (0.375 * q - 0.75) / r : 0.0;
  }
  static constexpr bool tensile_correction = false;
  double w_delta_p() const { return 1.0; }
};

template <int Dim> struct Wendland {
  double h, alpha, inv_h;
  explicit Wendland(double h_)
      : h(h_), alpha(Dim == 2 ? 7.0 / (4.0 * pi * h_ * h_) : 21.0 / (16.0 * pi * h_ * h_ * h_)),
        inv_h(1.0 / h_) {}
  double w(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    const double t2 = t * t;
    return alpha * t2 * t2 * (2.0 * q + 1.0);
  }
  double grad_factor(double r) const {
    const double q = r * inv_h;
    if (q >= 2.0) return 0.0;
    const double t = 1.0 - 0.5 * q;
    return -5.0 * alpha * inv_h * q * t * t * t / r;
  }
  static constexpr bool tensile_correction = false;
  double w_delta_p() const { return 1.0; }
};

template <int Dim> struct Gaussian {
  double h, alpha, inv_h;
  explicit Gaussian(double h_)
      : h(h_), alpha(Dim == 2 ? 1.0 / (pi * h_ * h_) : 1.0 / (std::pow(pi, 1.5) * h_ * h_ * h_)),
        inv_h(1.0 / h_) {}
  double w(double r) const {
    const double q = r * inv_h;
    return q < 2.0 ? alpha * std::exp(-q * q) : 0.0;
  }
  double grad_factor(double r) const {
    const double q = r * inv_h;
    return q < 2.0 ? -2.0 * alpha * inv_h * inv_h * std::exp(-q * q) : 0.0;
  }
  // SPHysics's kernel_gaussian sets index_tensile = 1 as the cubic spline does, with
  // W(Delta p) = a2 exp(-0.5), i.e. Delta p = h / sqrt(2).
  static constexpr bool tensile_correction = true;
  double w_delta_p() const { return alpha * std::exp(-0.5); }
};

// Calls f(kernel) with the kernel object chosen at run time, so inner loops are compiled
// once per kernel and never branch on the kernel type per pair.
template <int Dim, class F> decltype(auto) with_kernel(KernelType type, double h, F&& f) {
  switch (type) {
  case KernelType::CubicSpline:
    return f(CubicSpline<Dim>(h));
  case KernelType::Quadratic:
    return f(Quadratic<Dim>(h));
  case KernelType::Gaussian:
    return f(Gaussian<Dim>(h));
  case KernelType::Wendland:
    break;
  }
  return f(Wendland<Dim>(h));
}

} // namespace intusph::kernels
