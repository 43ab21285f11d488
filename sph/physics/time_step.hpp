// Variable time step (replaces SPHysics variable_time_step).
//
// Thesis 5.81 (force), 5.82-5.83 (sound speed and viscous term), 5.84 (surface tension,
// Brackbill et al., with the mean reference density of the pair), 5.85 (CFL factor), plus
// the explicit laminar-viscosity limit 0.125 h^2 / nu. As in SPHysics the force criterion
// takes the fluid particle with the largest |a| (without gravity) and uses |a + g| there;
// the sound-speed criterion uses the largest fluid sound speed. max_visc_rate is SPHysics's
// visc_dt: the largest v_ij . r_ij / (r^2 + eta^2) over the step's interaction passes so far.
#pragma once

#include "sph/physics/kernels.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/phase_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace intusph {

enum class DtLimit {
  Initial,
  Force,
  SoundViscous,
  SurfaceTension,
  LaminarViscosity,
  Fixed,
  Velocity,     // implicit viscosity: h / max |v|
  Conduction,   // explicit conduction: 0.1 rho c h^2 / k
  Temperature,  // implicit conduction: thermal.max_temperature_step per step
  BubbleVolume, // bubble gas: bubble_gas.volume_step of a bubble's volume per step
};
inline constexpr DtLimit kLargestDtLimit = DtLimit::BubbleVolume;

inline const char* to_string(DtLimit limit) {
  switch (limit) {
  case DtLimit::Initial:
    return "initial";
  case DtLimit::Force:
    return "force";
  case DtLimit::SoundViscous:
    return "sound_viscous";
  case DtLimit::SurfaceTension:
    return "surface_tension";
  case DtLimit::LaminarViscosity:
    return "laminar_viscosity";
  case DtLimit::Fixed:
    return "fixed";
  case DtLimit::Velocity:
    return "velocity";
  case DtLimit::Conduction:
    return "conduction";
  case DtLimit::Temperature:
    return "temperature";
  case DtLimit::BubbleVolume:
    return "bubble_volume";
  }
  return "?";
}

struct DtEstimate {
  double dt_force = 0, dt_sound_viscous = 0, dt_new = 0;
  DtLimit limit = DtLimit::Initial;
};

struct DtLimits {
  double h = 0, cfl = 0.2;
  double surface_tension_dt = 0; // 5.84 before the CFL factor, 0 when there is none
  double laminar_dt = 0;         // 0.125 h^2 / nu_max, 0 when there is none
  double conduction_dt = 0;      // explicit conduction: 0.1 h^2 min(rho c / k), 0 when none
};

// The run's fixed limits: 5.84 for each surface-tension pair (mean reference density of the
// pair), the laminar limit from the largest kinematic viscosity, the CFL factor 5.85.
inline DtLimits dt_limits_for(const Params& prm, const PhaseTable& phases) {
  DtLimits limits;
  limits.h = prm.h;
  limits.cfl = prm.time.cfl;
  for (const auto& pair : prm.surface_tension) {
    if (pair.sigma <= 0) continue;
    const double rho = 0.5 * (prm.phases[pair.phase_a].rho0 + prm.phases[pair.phase_b].rho0);
    const double dt = std::sqrt(rho * prm.h * prm.h * prm.h / (2.0 * kernels::pi * pair.sigma));
    limits.surface_tension_dt =
        limits.surface_tension_dt > 0 ? std::min(limits.surface_tension_dt, dt) : dt;
  }
  double nu_max = 0;
  for (double nu : phases.nu)
    nu_max = std::max(nu_max, nu);
  if (nu_max > 0) limits.laminar_dt = 0.125 * prm.h * prm.h / nu_max;
  if (prm.implicit_viscosity.enabled) limits.laminar_dt = 0; // the step is implicit
  if (prm.thermal.enabled && prm.thermal.solver == ThermalOptions::Solver::Explicit) {
    double diffusivity = 0;
    for (const auto& ph : prm.phases)
      diffusivity = std::max(diffusivity, ph.conductivity / (ph.rho0 * ph.heat_capacity));
    if (diffusivity > 0) limits.conduction_dt = 0.1 * prm.h * prm.h / diffusivity;
  }
  return limits;
}

// The largest nominal sound speed of the run's phases.
inline double largest_sound_speed(const Params& prm) {
  double c_max = 0;
  for (const auto& ph : prm.phases)
    c_max = std::max(c_max, ph.sound_speed);
  return c_max;
}

// A time step a millionth of the CFL sound-speed step means the run has broken down.
// (Or of the explicit laminar limit 0.125 h^2 / nu, where that is the smaller: an explicit run
// of a melt steps at it by design.)
inline double dt_floor(const Params& prm) {
  double floor = 1e-6 * prm.time.cfl * prm.h / largest_sound_speed(prm);
  if (!prm.implicit_viscosity.enabled)
    for (const auto& ph : prm.phases)
      if (ph.viscosity_model == ViscosityModel::Laminar && ph.viscosity > 0)
        floor = std::min(floor, 1e-6 * 0.125 * prm.h * prm.h / ph.viscosity);
  return floor;
}

// SPHysics takes the smaller of the predictor- and corrector-stage estimates (the predictor's
// on a tie); a fixed step keeps its own value.
inline DtEstimate next_time_step(const DtEstimate& predicted, const DtEstimate& corrected,
                                 bool variable_dt, double dt) {
  if (!variable_dt) {
    DtEstimate fixed = corrected;
    fixed.dt_new = dt, fixed.limit = DtLimit::Fixed;
    return fixed;
  }
  return predicted.dt_new <= corrected.dt_new ? predicted : corrected;
}

// The particle-level inputs of the estimate: the fluid particle with the largest |a| (the
// largest id among equals, so the choice does not depend on the order in memory), |a + g|^2
// there, and the largest sound speed. A distributed run combines the ranks' values.
struct DtCriteria {
  double fa_max = -1.0;
  std::int64_t fa_id = -1;
  double a_plus_g2 = 0; // |g|^2 when there is no fluid particle
  double cs_max = 0;
};

template <int Dim, class Real>
DtCriteria dt_criteria(const ParticleState<Dim, Real>& s, const std::array<double, Dim>& gravity) {
  DtCriteria c;
  std::size_t i_fa = s.size();
  for (std::size_t i = 0; i < s.size(); ++i) {
    // A deactivated particle keeps its frozen sound speed in the criterion, as in
    // SPHysics's loop over nbp1..np; its acceleration there is zero.
    if (s.kind[i] == kInactive) c.cs_max = std::max(c.cs_max, double(s.cs[i]));
    if (s.kind[i] != kFluid) continue;
    double a2 = 0;
    for (int d = 0; d < Dim; ++d)
      a2 += s.acc[d][i] * s.acc[d][i];
    const double fa = std::sqrt(a2);
    if (fa > c.fa_max || (fa == c.fa_max && s.id[i] > c.fa_id))
      c.fa_max = fa, c.fa_id = s.id[i], i_fa = i;
    c.cs_max = std::max(c.cs_max, double(s.cs[i]));
  }
  for (int d = 0; d < Dim; ++d) {
    const double a = (i_fa < s.size() ? s.acc[d][i_fa] : 0.0) + gravity[d];
    c.a_plus_g2 += a * a;
  }
  return c;
}

// The ranks' criteria combined as one process would find them.
inline DtCriteria combine(const DtCriteria& a, const DtCriteria& b) {
  DtCriteria c = (b.fa_max > a.fa_max || (b.fa_max == a.fa_max && b.fa_id > a.fa_id)) ? b : a;
  c.cs_max = std::max(a.cs_max, b.cs_max);
  return c;
}

inline DtEstimate dt_from_criteria(const DtCriteria& c, double max_visc_rate,
                                   const DtLimits& limits) {
  DtEstimate e;
  const double h = limits.h;
  e.dt_force = c.a_plus_g2 > 0 ? std::sqrt(h) / std::pow(c.a_plus_g2, 0.25) : 1e300;
  e.dt_sound_viscous = c.cs_max > 0 ? h / (c.cs_max + h * max_visc_rate) : e.dt_force;
  double best = e.dt_force;
  e.limit = DtLimit::Force;
  if (e.dt_sound_viscous < best) best = e.dt_sound_viscous, e.limit = DtLimit::SoundViscous;
  if (limits.surface_tension_dt > 0 && limits.surface_tension_dt < best)
    best = limits.surface_tension_dt, e.limit = DtLimit::SurfaceTension;
  e.dt_new = limits.cfl * best;
  if (limits.laminar_dt > 0 && limits.laminar_dt < e.dt_new)
    e.dt_new = limits.laminar_dt, e.limit = DtLimit::LaminarViscosity;
  if (limits.conduction_dt > 0 && limits.conduction_dt < e.dt_new)
    e.dt_new = limits.conduction_dt, e.limit = DtLimit::Conduction;
  return e;
}

// The step limits of a creeping, highly viscous flow with the implicit viscous step
// (docs/thermal-melt.md derives them), each times the CFL factor:
//   force:     min_i max(sqrt(h / |a_i|), nu_i / (h |a_i|)): a particle pushed from rest by the
//              explicit forces moves at most h, whether inertially or at its viscous terminal
//              speed a h^2 / nu;
//   velocity:  h / max |v| (the advective limit, on the speeds the solve produced);
//   sound:     min_i [C nu_i / c_i^2 + sqrt((C nu_i / c_i^2)^2 + (h / c_i)^2)], C = pi / 2: the
//              explicit pressure wave damped by implicit viscosity is stable for
//              dt < nu / c^2 + sqrt((nu / c^2)^2 + 4 / (c k)^2) at every wavenumber k <= pi / h,
//              so a melt steps at ~ nu / c^2 instead of h / c;
//   capillary: per surface-tension pair, a + sqrt(a^2 + tau^2) with a = C_mu (mu_a + mu_b) h /
//              sigma and tau = sqrt(rho h^3 / (2 pi sigma)) (5.84), the visco-capillary limit
//              of Galusinski & Vigneaux (2008) in the same form, C_mu = 1 / pi.
// nu = 0 gives back the explicit limits (h / c; 5.84).
struct ImplicitDtCriteria {
  double force = 1e300, speed_max = 0, sound = 1e300, capillary = 1e300;
};

inline double visco_acoustic_dt(double nu, double c, double h) {
  const double a = 0.5 * kernels::pi * nu / (c * c);
  return a + std::sqrt(a * a + (h / c) * (h / c));
}
inline double visco_capillary_dt(double mu_sum, double sigma, double rho, double h) {
  const double a = mu_sum * h / (kernels::pi * sigma);
  const double tau2 = rho * h * h * h / (2.0 * kernels::pi * sigma);
  return a + std::sqrt(a * a + tau2);
}

inline DtEstimate implicit_dt_from_criteria(const ImplicitDtCriteria& c, const DtLimits& limits) {
  DtEstimate e;
  e.dt_force = c.force;
  e.dt_sound_viscous = c.sound;
  double best = c.force;
  e.limit = DtLimit::Force;
  if (c.speed_max > 0 && limits.h / c.speed_max < best)
    best = limits.h / c.speed_max, e.limit = DtLimit::Velocity;
  if (c.sound < best) best = c.sound, e.limit = DtLimit::SoundViscous;
  if (c.capillary < best) best = c.capillary, e.limit = DtLimit::SurfaceTension;
  e.dt_new = limits.cfl * best;
  if (limits.conduction_dt > 0 && limits.conduction_dt < e.dt_new)
    e.dt_new = limits.conduction_dt, e.limit = DtLimit::Conduction;
  return e;
}

template <int Dim, class Real>
DtEstimate variable_time_step(const ParticleState<Dim, Real>& s,
                              const std::array<double, Dim>& gravity, double max_visc_rate,
                              const DtLimits& limits) {
  return dt_from_criteria(dt_criteria<Dim>(s, gravity), max_visc_rate, limits);
}

} // namespace intusph
