// Particle state of the solver, structure-of-arrays (the SPHysics common-block arrays
// xp, zp, up, wp, rhop, p, pm, cs and the predictor copies xo, uo, rhoo, made legible).
//
// Dim is 2 (axes x, z as in SPHysics 2-D) or 3. Boundary and fluid particles share the
// arrays and are told apart by `kind`, so every loop has one shape. All per-particle
// arrays are listed in for_each_array(), which is how the cell-list reorder keeps them in
// step: a new field must be added there.
//
// Real is the precision of the fields (double, or float for the fast path). Positions are
// double in both: a float position in a 1 m domain resolves 6e-8 m, too coarse for a step's
// displacement of 1e-7 m (what GPU SPH codes handle with cell-relative positions).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

namespace intusph {

enum : std::uint8_t { kFluid = 0, kFixedBoundary = 1, kMovingBoundary = 2, kInactive = 3 };

// The float candidate scan's squared distances (neighbour_loop.hpp, scan_bounds).
struct ScanBounds {
  float outer2 = 0.0f;    // below it a pair may be inside the support
  float inner2 = 0.0f;    // below it a pair is inside the support for certain
  float apart2 = 0.0f;    // at or above it a pair is not coincident (the exact test's 1e-18)
                          // for certain
  float together2 = 0.0f; // below it a pair is coincident for certain
  bool usable() const { return outer2 > 0.0f; }
};

template <int Dim, class Real = double> struct ParticleState {
  using Scalar = Real;
  using Positions = std::array<std::vector<double>, Dim>;
  using Vec = std::array<std::vector<Real>, Dim>;
  Positions x;           // position
  Vec v;                 // velocity
  std::vector<Real> rho; // density
  std::vector<Real> p;   // pressure (from the EoS)
  std::vector<Real> cs;  // local sound speed
  std::vector<Real> mass;
  std::vector<std::int32_t> phase;
  std::vector<std::uint8_t> kind;
  std::vector<std::int64_t> id; // original row, fixed for the particle's life

  // Start-of-step copies for the two-stage integrators.
  Positions x_old;
  Vec v_old;
  std::vector<Real> rho_old;

  // Rates from the interaction pass.
  Vec acc;                     // dv/dt without gravity
  Vec xsph;                    // XSPH velocity correction (epsilon applied later)
  std::vector<Real> drho;      // d(rho)/dt
  std::vector<Real> visc_rate; // max_j v_ij . r_ij / (r^2 + eta^2) (time-step limit 5.83)
  std::vector<std::uint32_t> neighbour_count;          // interacting neighbours in the last pass
  std::array<std::vector<Real>, Dim * Dim> correction; // kernel gradient correction L_i
  std::array<std::vector<Real>, Dim * Dim> surface_stress; // Hu & Adams stress Phi_i
  std::vector<std::uint8_t> on_interface; // Phi_i != 0 (only the interface carries stress)

  // Thermal runs (heat_conduction.hpp): temperature in C, its start-of-step copy and its rate
  // (explicit conduction); the kinematic viscosity per particle where eta follows T; the
  // divergence of position (5.71) where free-surface particles exchange heat with a gas.
  std::vector<Real> temperature, temperature_old, dtemp;
  // The conduction Laplacian's renormalisation c_i = d / sum_j V_j r^2 G_ij (heat_conduction.hpp)
  // and the sum it is made from.
  std::vector<Real> conduction_scale, conduction_norm;
  // A wall's entry of thermal.walls that holds its temperature (-1: adiabatic, and fluid).
  std::vector<std::int32_t> thermal_group;
  std::vector<std::int32_t> thermal_class; // the explicit pass's class (heat_conduction.hpp)
  std::vector<Real> nu;
  std::vector<Real> div_r;
  // The bubble-pressure model (bubble_gas.hpp): the fraction of the melt converted to gas, the
  // largest TGA(T) the particle's history has reached.
  std::vector<Real> conversion;

  // Scratch, not a particle field (not in for_each_array: never reordered, never saved): the
  // positions in float for the rates pass's candidate scan, written at that pass's start and
  // read only inside it (neighbour_loop.hpp, ScanPositions).
  struct ScanPositions {
    // x - origin, rounded to float, and 1 for a fluid particle (0 otherwise); each with 8
    // entries more than particles (the scan reads whole vectors past a range's end, and
    // never counts those lanes)
    std::array<std::vector<float>, Dim> x;
    std::vector<std::uint8_t> fluid;
    std::array<double, Dim> origin{};
    ScanBounds bounds;
  } scan;

  std::size_t size() const { return rho.size(); }
  bool thermal() const { return !temperature.empty(); }

  void resize(std::size_t n) {
    for_each_array([n](auto& a) { a.resize(n); });
  }

  // The optional fields a run's passes use; the others stay empty (never allocated, never
  // moved by the reorder: a third of the memory of a 3-D run that uses none of them).
  struct Optional {
    bool correction = true, surface_stress = true, xsph = true;
    bool thermal = false, varying_viscosity = false, surface_detection = false;
    bool conversion = false;
  };
  void resize(std::size_t n, const Optional& used) {
    for_each_array([&](auto& a) {
      if (!is_unused_optional(&a, used)) a.resize(n);
    });
  }

  template <class F> void for_each_array(F&& f) { visit_arrays(*this, f); }
  template <class F> void for_each_array(F&& f) const { visit_arrays(*this, f); }

private:
  bool is_unused_optional(const void* array, const Optional& used) const {
    if ((!used.thermal && (array == &temperature || array == &temperature_old || array == &dtemp ||
                           array == &conduction_scale || array == &conduction_norm ||
                           array == &thermal_group || array == &thermal_class)) ||
        (!used.varying_viscosity && array == &nu) || (!used.surface_detection && array == &div_r) ||
        (!used.conversion && array == &conversion))
      return true;
    for (int k = 0; k < Dim * Dim; ++k)
      if ((!used.correction && array == &correction[k]) ||
          (!used.surface_stress && array == &surface_stress[k]))
        return true;
    for (int d = 0; d < Dim; ++d)
      if (!used.xsph && array == &xsph[d]) return true;
    return false;
  }

  // One list for both the mutable and the const visit (Self is ParticleState or const of it).
  template <class Self, class F> static void visit_arrays(Self& s, F& f) {
    for (int d = 0; d < Dim; ++d) {
      f(s.x[d]), f(s.v[d]), f(s.x_old[d]), f(s.v_old[d]), f(s.acc[d]), f(s.xsph[d]);
    }
    for (auto& component : s.correction)
      f(component);
    for (auto& component : s.surface_stress)
      f(component);
    f(s.rho), f(s.p), f(s.cs), f(s.mass), f(s.phase), f(s.kind), f(s.id), f(s.rho_old), f(s.drho),
        f(s.visc_rate), f(s.neighbour_count), f(s.on_interface);
    f(s.temperature), f(s.temperature_old), f(s.dtemp), f(s.conduction_scale), f(s.conduction_norm),
        f(s.thermal_group), f(s.thermal_class), f(s.nu), f(s.div_r), f(s.conversion);
  }
};

} // namespace intusph
