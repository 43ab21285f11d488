// Heat conduction (no SPHysics counterpart: the thesis recommends it, Section 7.3.2), after
// Cleary & Monaghan (1999), "Conduction modelling using smoothed particle hydrodynamics",
// J. Comput. Phys. 148:
//
//   c_i dT_i/dt = sum_j m_j / (rho_i rho_j) kappa_ij (T_i - T_j) (x_ij . grad_i W_ij) / (r^2 +
//   eta^2), kappa_ij = 4 k_i k_j / (k_i + k_j),   eta^2 = 0.01 h^2,
//
// i.e. rho c dT/dt = div(k grad T) with the conductivity at a phase interface set by the two
// sides in series (twice their harmonic mean; 2 k inside a phase). x_ij . grad_i W = F r^2 < 0,
// so heat flows from the hotter particle. Wall particles held at a temperature (an entry of
// thermal.walls names their face) exchange heat with a fluid particle at kappa = 2 k of the
// fluid (the fluid's own resistance governs the contact with a wall much more conductive than
// the melt, as a steel substrate is); adiabatic walls (named by no entry) exchange none.
//
// On a lattice the SPH Laplacian's coefficient is not exactly 1: at h = 1.3 dx the sum
// sum_j V_j r^2 G_ij (G = -x . grad W / (r^2 + eta^2)), which is d in the continuum, is 3.7 %
// short (2.6 % from the lattice, 1.1 % from eta^2), so heat diffuses 3.7 % too slowly at any
// resolution and the error stops falling with dx. Conduction is therefore renormalised,
// kappa_ij -> kappa_ij (c_i + c_j) / 2 with c_i = d / sum_j V_j r^2 G_ij over the neighbours
// that conduct, clamped to [1/1.1, 1.1] so that a truncated support (a free surface, an
// adiabatic wall) is not amplified; the symmetric factor keeps the pair terms antisymmetric.
// The explicit pass uses the c of the pass before (it sums the next one's as it goes; the
// first pass uses 1), the implicit operator the c of its own pass.
//
// Explicitly the pair terms are summed inside the interaction pass (interactions.hpp: the
// momentum terms' own pair loop, reusing its kernel gradient and reciprocals; no neighbour
// search of its own), each pair once with its terms to both particles: m_i c_i dT_i + m_j c_j dT_j
// = 0 per pair, so the fluid's heat changes only through the walls and the free surface. The same
// pair weights make the implicit operator (pair_operator.hpp).
//
// A free-surface particle (divergence of position 5.71 below the threshold) exchanges heat with a
// gas at T_g through the area dx^(d-1) it stands for: convection h_c (T_g - T) and radiation
// e sigma_SB (T_g^4 - T^4) in kelvin (EN 1991-1-2's net flux; the thesis's 4.10-4.11).
#pragma once

#include "sph/physics/neighbour_loop.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/phase_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace intusph {

inline constexpr double kStefanBoltzmann = 5.670374419e-8; // W/(m^2 K^4)

// kappa_ij of a pair: twice the harmonic mean of two fluids' conductivities, or 2 k of the
// fluid particle against a wall held at a temperature (0 against an adiabatic wall).
template <class Real>
inline Real pair_conductance(Real k_i, Real k_j, bool fluid_i, bool fluid_j, bool wall_conducts) {
  if (fluid_i && fluid_j) return Real(4.0) * k_i * k_j / (k_i + k_j);
  if (!wall_conducts) return Real(0.0);
  return Real(2.0) * (fluid_i ? k_i : k_j);
}

// Whether particle j conducts: a fluid particle, or a wall held at a temperature.
template <class State> inline bool conducts(const State& s, std::size_t j) {
  return s.kind[j] == kFluid || s.thermal_group[j] >= 0;
}

// The run's conduction constants (Real: the inner loop's precision), by thermal class: a fluid
// particle's class is its phase p (0..P-1), a wall held at a temperature is P, an adiabatic
// wall (or an inactive particle) P + 1. The pair's conductance kappa_ij and the far side's 1/c
// are table look-ups by class, so the pair loop has no division of its own.
template <class Real> struct ConductionConstants {
  std::vector<Real> conductivity;          // per phase, W/(m K)
  std::vector<Real> inverse_heat_capacity; // per class (0 for walls)
  std::vector<Real> conducting;            // per class: 1, or 0 for an adiabatic wall
  std::vector<Real> kappa;                 // classes x classes

  std::size_t phases = 0, classes = 0;
  bool with_div_r = false; // also sum the divergence of position (free-surface exchange)
  // Each particle's temperature, renormalisation and class side by side, made at the start of
  // every explicit pass: the pair loop's neighbour copies then read one place per neighbour
  // instead of three arrays (scratch, reused).
  struct Packed {
    Real T, scale;
    std::int32_t klass;
  };
  mutable std::vector<Packed> packed;

  ConductionConstants() = default;
  ConductionConstants(const PhaseTable& table, bool surface) : with_div_r(surface) {
    phases = table.phase.size(), classes = phases + 2;
    for (std::size_t p = 0; p < phases; ++p)
      conductivity.push_back(static_cast<Real>(table.conductivity[p]));
    inverse_heat_capacity.assign(classes, Real(0));
    conducting.assign(classes, Real(1));
    conducting[phases + 1] = Real(0);
    kappa.assign(classes * classes, Real(0));
    for (std::size_t p = 0; p < phases; ++p) {
      if (table.heat_capacity[p] > 0)
        inverse_heat_capacity[p] = static_cast<Real>(1.0 / table.heat_capacity[p]);
      for (std::size_t q = 0; q < phases; ++q)
        kappa[p * classes + q] = static_cast<Real>(
            pair_conductance(table.conductivity[p], table.conductivity[q], true, true, true));
      const Real wall = static_cast<Real>(2.0 * table.conductivity[p]); // a wall held at T
      kappa[p * classes + phases] = kappa[phases * classes + p] = wall;
    }
  }

  template <class State> std::int32_t class_of(const State& s, std::size_t i) const {
    if (s.kind[i] == kFluid) return s.phase[i];
    const bool held = s.kind[i] != kInactive && s.thermal_group[i] >= 0;
    return static_cast<std::int32_t>(held ? phases : phases + 1);
  }
};

// c_i = d / sum_j V_j r^2 G_ij, clamped to [1/1.1, 1.1] (1 without neighbours that conduct).
template <int Dim> inline double conduction_scale_from(double norm) {
  if (!(norm > 0)) return 1.0;
  return std::clamp(Dim / norm, 1.0 / 1.1, 1.1);
}

// The explicit pass's geometric sums over particle i's listed pairs (and, PairOnce, the far
// sides): the renormalisation's sum_j V_j r^2 G over the neighbours that conduct, and the
// divergence of position (5.71: walls and the particle's own phase; with_div). They follow the
// particle arrangement, not the temperature, so the driver asks for them only every few steps
// (and every pass where the free surface exchanges heat).
template <int Dim, bool PairOnce, class Kernel, class Real>
void conduction_geometry_pairs(ParticleState<Dim, Real>& s, std::uint32_t i,
                               const PairList<Dim, Real>& pairs, const Kernel& kernel,
                               const Real* m_js, const Real* rho_js, const Real* fluid_js,
                               const Real* conducting_js, const Real* class_js, Real conducting_i,
                               Real class_i, Real wall_class, bool with_div) {
  const bool fluid_i = s.kind[i] == kFluid;
  const Real eta2 = Real(0.01) * kernel.h * kernel.h, m_i = s.mass[i];
  const Real inv_rho_i = Real(1.0) / s.rho[i];
  const Real* r2s = pairs.r2.data();
  const std::uint32_t* js = pairs.j.data();
  Real norm = Real(0.0), div = Real(0.0);
  constexpr std::size_t kChunk = 64;
  for (std::size_t first = 0; first < pairs.n; first += kChunk) {
    const std::size_t last = std::min(pairs.n, first + kChunk);
    Real far_norm[kChunk], far_div[kChunk];
#pragma omp simd reduction(+ : norm, div)
    for (std::size_t q = first; q < last; ++q) {
      const Real r2 = r2s[q], r2_F = kernel.grad_factor(std::sqrt(r2)) * r2;
      const Real r2_G = -r2_F * r2 / (r2 + eta2); // V r^2 G without the volume
      const bool fluid_j = fluid_js[q] > Real(0.0);
      const Real V_j = m_js[q] / rho_js[q], V_i = m_i * inv_rho_i;
      norm += conducting_js[q] * V_j * r2_G;
      far_norm[q - first] = fluid_j ? conducting_i * V_i * r2_G : Real(0.0);
      const bool counts_i = !fluid_j || class_js[q] == class_i;
      const bool counts_j = !fluid_i || class_js[q] == class_i || class_i >= wall_class;
      div += counts_i ? -V_j * r2_F : Real(0.0);
      far_div[q - first] = fluid_j && counts_j ? -V_i * r2_F : Real(0.0);
    }
    if constexpr (PairOnce)
      for (std::size_t q = 0; q < last - first; ++q) {
        const std::uint32_t j = js[first + q];
        s.conduction_norm[j] += far_norm[q];
        if (with_div) s.div_r[j] += far_div[q];
      }
  }
  if (fluid_i) {
    s.conduction_norm[i] += norm;
    if (with_div) s.div_r[i] += div;
  }
}

// After an explicit rates pass: the renormalisation the next pass uses.
template <int Dim, class Real> void update_conduction_scale(ParticleState<Dim, Real>& s) {
  const std::size_t n = s.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (s.kind[i] == kFluid)
      s.conduction_scale[i] = static_cast<Real>(conduction_scale_from<Dim>(s.conduction_norm[i]));
}

// The net heat flux into a free surface from a gas at T_gas, W/m^2 (temperatures in C).
inline double surface_heat_flux(double h_c, double emissivity, double T_gas, double T) {
  const double Tg = T_gas + kCelsiusZero, Ts = T + kCelsiusZero;
  return h_c * (T_gas - T) +
         emissivity * kStefanBoltzmann * (Tg * Tg * Tg * Tg - Ts * Ts * Ts * Ts);
}

// Its linearisation about T, q ~ h_eff (T_gas - T') for the implicit step:
// h_eff = h_c + e sigma (Tg^2 + T^2)(Tg + T) (the thesis's 4.11), exact at T' = T.
inline double surface_heat_coefficient(double h_c, double emissivity, double T_gas, double T) {
  const double Tg = T_gas + kCelsiusZero, Ts = T + kCelsiusZero;
  return h_c + emissivity * kStefanBoltzmann * (Tg * Tg + Ts * Ts) * (Tg + Ts);
}

// The thesis's quasi-steady temperature through a layer (Section 3.4.1, Fig. 3.7):
// T = Tb + (Tt - Tb) xi^n, xi the height above the layer's bottom over its thickness, clamped
// to [0, 1]; n = 1 linear (steady conduction at one conductivity), 2 realistic, 4 lower bound.
inline double quasi_steady_temperature(double T_bottom, double T_top, double xi, int exponent) {
  const double x = std::clamp(xi, 0.0, 1.0);
  return T_bottom + (T_top - T_bottom) * std::pow(x, exponent);
}

} // namespace intusph
