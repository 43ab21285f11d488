// The thermal, highly viscous melt's parts of a step (no SPHysics counterpart; the thesis's
// recommendations of Section 7.3.2), between the driver's rates passes and integrator updates:
//
//   before each rates pass: walls at their temperature history, the quasi-steady profile
//     (thermal.solver quasi_steady), nu_i = eta(T_i) / rho0 where eta follows T, the thermal
//     gas's pressure from its temperature;
//   after a rates pass: explicit conduction's free-surface exchange, or the pair weights of the
//     implicit solves (pair_operator.hpp) on the pass's cell list;
//   the implicit viscous step: the velocities the integrator produced, v* = v^n + dt a (a
//     without viscosity), are the right-hand side of (M + dt L) v = M v*, solved by CG
//     (implicit_solver.hpp) for each component, walls held at rest;
//   the implicit conduction step: (M c + dt L) T^{n+1} = M c T^n + dt (walls, surface), once per
//     step on the corrector pass's weights, in kelvin;
//   the time-step limits of a creeping melt (time_step.hpp).
//
// Backward Euler, not the predictor-corrector's extrapolation 2 v^{n+1/2} - v^n: that would be
// Crank-Nicolson for the viscous term, whose stiffest modes flip sign every step instead of
// decaying (not L-stable). The viscous operator is the explicit path's own (Lo & Shao / Morris,
// interactions.hpp), so implicit and explicit runs discretise the same equations.
#pragma once

#include "sph/io/material_inputs.hpp"
#include "sph/io/params.hpp"
#include "sph/physics/cell_list.hpp"
#include "sph/physics/free_surface.hpp"
#include "sph/physics/heat_conduction.hpp"
#include "sph/physics/implicit_solver.hpp"
#include "sph/physics/pair_operator.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/phase_table.hpp"
#include "sph/physics/time_step.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace intusph {

template <int Dim, class Real> class MeltStages {
public:
  using State = ParticleState<Dim, Real>;

  MeltStages(const Params& prm, const PhaseTable& phases, const MaterialInputs& materials)
      : prm_(prm), phases_(phases), materials_(materials),
        conduction_rates_(phases, prm.thermal.surface.enabled),
        conduction_weights_(phases, prm.thermal.surface.enabled) {
    const auto& t = prm.thermal;
    thermal_ = t.enabled;
    explicit_conduction_ = thermal_ && t.solver == ThermalOptions::Solver::Explicit;
    implicit_conduction_ = thermal_ && t.solver == ThermalOptions::Solver::Implicit;
    quasi_steady_ = thermal_ && t.solver == ThermalOptions::Solver::QuasiSteady;
    implicit_viscosity_ = prm.implicit_viscosity.enabled;
    varying_viscosity_ = materials.any_viscosity_table();
    surface_area_ = std::pow(prm.spacing, Dim - 1);
    surface_threshold_ = free_surface_threshold(Dim, prm.free_surface_threshold);
  }

  bool thermal() const { return thermal_; }
  bool implicit_viscosity() const { return implicit_viscosity_; }
  bool explicit_conduction() const { return explicit_conduction_; }
  // The constants of conduction inside the rates pass (explicit conduction only).
  const ConductionConstants<Real>* rates_conduction() const {
    return explicit_conduction_ ? &conduction_rates_ : nullptr;
  }

  // t = 0: every particle at the initial temperature (walls at their history), then the
  // fields that follow T.
  // Each wall's group (which thermal.walls entry holds it) comes from where it stands: beyond
  // or on a face of the domain (a container wall), or inside it (a plate).
  void start(State& s, double t) const {
    if (thermal_) {
      std::fill(s.temperature.begin(), s.temperature.end(),
                static_cast<Real>(prm_.thermal.initial_temperature));
      std::fill(s.conduction_scale.begin(), s.conduction_scale.end(), Real(1.0));
      for (std::size_t i = 0; i < s.size(); ++i)
        s.thermal_group[i] = s.kind[i] == kFluid ? -1 : wall_group(s, i);
    }
    before_rates(s, t);
  }

  // Before a rates pass at time t (and at the end of a step, for the outputs).
  void before_rates(State& s, double t) const {
    if (thermal_) {
      set_walls(s, t);
      if (quasi_steady_) apply_quasi_steady(s, t);
    }
    refresh_fields(s);
  }

  // After a rates pass on `cells`: the free-surface exchange of explicit conduction, or the
  // pair weights the coming implicit solves use (`viscous`: this stage has a viscous solve;
  // `thermal`: it has the conduction solve).
  // Whether a rates pass of step `step` (the predictor's, or the corrector's) sums explicit
  // conduction's geometric terms: every pass where the free surface exchanges heat (it needs
  // the divergence of position), else the renormalisation every fourth step's predictor (it
  // follows the particle arrangement, which changes over many steps).
  bool conduction_geometry_due(long step, bool corrector) const {
    return explicit_conduction_ && (materials_.surface_gas || (!corrector && step % 4 == 0));
  }

  // Whether step `step` evaluates explicit conduction's rates (both of its passes). Where the
  // step is far below conduction's own limit (a water column heated through its walls steps
  // at the acoustic dt), the rates of one evaluation are held over N steps, N dt <=
  // conduction_dt (0.1 rho c h^2 / k) and N <= thermal.rate_interval: the held rate is a
  // forward-Euler step of N dt, itself within the explicit limit, and the pair loop sums
  // conduction on one step in N. Stateless (the step count and dt decide), so a restart
  // continues the same schedule with the held rates from its checkpoint.
  bool conduction_rates_due(long step, double conduction_dt, double dt) const {
    if (!explicit_conduction_) return false;
    const double steps = conduction_dt > 0 && dt > 0 ? std::floor(conduction_dt / dt) : 1.0;
    const long interval =
        static_cast<long>(std::clamp(steps, 1.0, static_cast<double>(prm_.thermal.rate_interval)));
    return step % interval == 0;
  }

  template <class Kernel>
  void after_rates(State& s, const CellList<Dim>& cells, const Kernel& kernel, double t,
                   bool viscous, bool thermal, bool conduction_rates, bool geometry) {
    if (explicit_conduction_ && conduction_rates) {
      if (materials_.surface_gas) add_surface_exchange(s, t);
      if (geometry) update_conduction_scale(s); // for the next passes
    }
    const bool need_thermal = thermal && implicit_conduction_;
    const bool need_viscous = viscous && implicit_viscosity_;
    if (!need_thermal && !need_viscous) return;
    PairWeightOptions options;
    options.viscous = need_viscous;
    options.renormalised_viscosity = prm_.implicit_viscosity.renormalised;
    options.conduction = need_thermal ? &conduction_weights_ : nullptr;
    build_pair_weights<Dim>(s, cells, kernel, phases_, options, weights_);
  }

  // The implicit viscous step over dt: s.v holds v* = v^n + dt (a + g) on entry (fluid), the
  // solution on exit; CG starts from v^n or from the remembered velocities. Returns "" or the
  // failure's message.
  //
  // Without walls (periodic or free boundaries) a uniform velocity is in the viscous
  // operator's null space: nothing damps an error in the total momentum, and the rounding of
  // v* (~ dt a, which in a creeping melt is 1e15 times the velocity the solve returns) would
  // become a drift (in float, 3e-4 m/s on a 1e-9 m/s drop). The internal forces conserve
  // momentum, so the total is set to sum m (v^n + dt g) exactly.
  enum class Guess { StartOfStep, Remembered }; // v^n, or what remember_velocities() kept
  // The velocities now (v^{n+1/2} after the corrector pass) as the next solve's initial guess.
  void remember_velocities(const State& s) {
    for (int d = 0; d < Dim; ++d)
      remembered_[d].assign(s.v[d].begin(), s.v[d].end());
  }
  std::string solve_velocity(State& s, double dt, Guess from,
                             const std::array<double, Dim>& gravity) {
    const std::size_t n = s.size();
    fixed_.assign(n, 0);
    mass_.resize(n);
    extra_.assign(n, 0.0);
    walls_ = 0;
    for (std::size_t i = 0; i < n; ++i) {
      fixed_[i] = s.kind[i] != kFluid;
      mass_[i] = s.mass[i];
      walls_ += s.kind[i] == kFixedBoundary || s.kind[i] == kMovingBoundary;
    }
    const PairLaplacianSystem A(weights_, weights_.viscous, mass_, fixed_, extra_, dt);
    const double tolerance = prm_.implicit_viscosity.tolerance;
    const int most = prm_.implicit_viscosity.max_iterations;
    if (prm_.implicit_viscosity.aggregation) {
      ImplicitSolver<AggregationPreconditioner> solver(A, tolerance, most);
      return solve_velocity_components(s, A, solver, dt, from, gravity);
    }
    ImplicitSolver<JacobiPreconditioner> solver(A, tolerance, most);
    return solve_velocity_components(s, A, solver, dt, from, gravity);
  }

  template <class Solver>
  std::string solve_velocity_components(State& s, const PairLaplacianSystem& A, Solver& solver,
                                        double dt, Guess from,
                                        const std::array<double, Dim>& gravity) {
    const std::size_t n = s.size();
    for (int d = 0; d < Dim; ++d) {
      Eigen::VectorXd star(static_cast<Eigen::Index>(n)), x(static_cast<Eigen::Index>(n));
      for (std::size_t i = 0; i < n; ++i) {
        const auto k = static_cast<Eigen::Index>(i);
        star[k] = s.v[d][i];
        x[k] = fixed_[i]                    ? star[k]
               : from == Guess::StartOfStep ? double(s.v_old[d][i])
                                            : remembered_[d][i];
      }
      const Eigen::VectorXd b = A.right_hand_side(star, {});
      const SolveReport r = solver.solve(b, x);
      viscous_iterations_ += r.iterations, step_viscous_ += r.iterations;
      if (!r.converged || !x.allFinite()) {
        char text[256];
        std::snprintf(text, sizeof text,
                      "implicit viscous solve did not converge: relative residual %.3g after %ld "
                      "iterations (velocity component %d; implicit_viscosity.tolerance %.3g, "
                      "max_iterations %d)",
                      r.residual, r.iterations, d, prm_.implicit_viscosity.tolerance,
                      prm_.implicit_viscosity.max_iterations);
        return text;
      }
      if (walls_ == 0) {
        double mass = 0, momentum = 0, target = 0;
        for (std::size_t i = 0; i < n; ++i)
          if (s.kind[i] == kFluid) {
            mass += s.mass[i];
            momentum += s.mass[i] * x[static_cast<Eigen::Index>(i)];
            target +=
                s.mass[i] * (double(s.v_old[d][i]) + dt * gravity[static_cast<std::size_t>(d)]);
          }
        if (mass > 0) x.array() += (target - momentum) / mass;
      }
      for (std::size_t i = 0; i < n; ++i)
        if (!fixed_[i]) s.v[d][i] = static_cast<Real>(x[static_cast<Eigen::Index>(i)]);
    }
    ++viscous_solves_;
    return "";
  }

  // The implicit conduction step from T^n (temperature_old) over dt to t_new, on the weights of
  // the last after_rates(thermal). Sets every fluid temperature; "" or the failure's message.
  std::string solve_temperature(State& s, double dt, double t_new) {
    if (!implicit_conduction_) return "";
    const std::size_t n = s.size();
    set_walls(s, t_new);
    fixed_.assign(n, 0);
    mass_.resize(n);
    extra_.assign(n, 0.0);
    source_.assign(n, 0.0);
    Eigen::VectorXd old(static_cast<Eigen::Index>(n)), x(static_cast<Eigen::Index>(n));
    const double T_gas = materials_.surface_gas ? materials_.surface_gas->at(t_new) : 0.0;
    const auto& surface = prm_.thermal.surface;
    for (std::size_t i = 0; i < n; ++i) {
      const auto k = static_cast<Eigen::Index>(i);
      const bool fluid = s.kind[i] == kFluid;
      fixed_[i] = !fluid;
      mass_[i] = s.mass[i] * phases_.heat_capacity[static_cast<std::size_t>(s.phase[i])];
      // Solved in kelvin: the relative residual is then relative to absolute temperatures.
      old[k] = (fluid ? double(s.temperature_old[i]) : double(s.temperature[i])) + kCelsiusZero;
      x[k] = double(s.temperature[i]) + kCelsiusZero;
      if (fluid && materials_.surface_gas && s.div_r[i] < surface_threshold_) {
        const double h_eff = surface_heat_coefficient(surface.h_c, surface.emissivity, T_gas,
                                                      double(s.temperature_old[i]));
        extra_[i] = h_eff * surface_area_;
        source_[i] = h_eff * surface_area_ * (T_gas + kCelsiusZero);
      }
    }
    const PairLaplacianSystem A(weights_, weights_.thermal, mass_, fixed_, extra_, dt);
    const Eigen::VectorXd b = A.right_hand_side(old, source_);
    const SolveReport r =
        solve_implicit(A, b, x, prm_.thermal.tolerance, prm_.thermal.max_iterations);
    thermal_iterations_ += r.iterations, step_thermal_ += r.iterations;
    ++thermal_solves_;
    if (!r.converged || !x.allFinite()) {
      char text[256];
      std::snprintf(text, sizeof text,
                    "implicit conduction solve did not converge: relative residual %.3g after "
                    "%ld iterations (thermal.tolerance %.3g, max_iterations %d)",
                    r.residual, r.iterations, prm_.thermal.tolerance, prm_.thermal.max_iterations);
      return text;
    }
    temperature_step_ = 0.0;
    for (std::size_t i = 0; i < n; ++i)
      if (!fixed_[i]) {
        s.temperature[i] = static_cast<Real>(x[static_cast<Eigen::Index>(i)] - kCelsiusZero);
        temperature_step_ = std::max(
            temperature_step_, std::fabs(double(s.temperature[i]) - double(s.temperature_old[i])));
      }
    refresh_fields(s);
    return "";
  }

  // Shortens the step after one of length dt so that implicit conduction changes no fluid
  // particle's temperature by more than thermal.max_temperature_step (the change scales with
  // dt while the heating is smooth). Backward Euler is stable at any step,
  // but a step longer than the layer's diffusion time D^2 / alpha smears a fire's first
  // minutes: this is the accuracy limit it lacks.
  void limit_by_temperature(DtEstimate& next, double dt) const {
    if (!implicit_conduction_ || !(temperature_step_ > 0)) return;
    const double dt_T = dt * prm_.thermal.max_temperature_step / temperature_step_;
    if (dt_T < next.dt_new) next.dt_new = dt_T, next.limit = DtLimit::Temperature;
  }

  // The step limits with the implicit viscous step (time_step.hpp), from the state after a
  // rates pass.
  DtEstimate implicit_dt(const State& s, const std::array<double, Dim>& gravity,
                         const DtLimits& limits) const {
    ImplicitDtCriteria c;
    const double h = prm_.h;
    std::vector<double> mu_min(prm_.phases.size(), 1e300);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] != kFluid) continue;
      const double nu = nu_of(s, i), cs = s.cs[i];
      double a2 = 0, v2 = 0;
      for (int d = 0; d < Dim; ++d) {
        const double a = double(s.acc[d][i]) + gravity[d];
        a2 += a * a, v2 += double(s.v[d][i]) * double(s.v[d][i]);
      }
      if (a2 > 0) {
        const double a = std::sqrt(a2);
        c.force = std::min(c.force, std::max(std::sqrt(h / a), nu / (h * a)));
      }
      c.speed_max = std::max(c.speed_max, std::sqrt(v2));
      if (cs > 0) c.sound = std::min(c.sound, visco_acoustic_dt(nu, cs, h));
      auto& mu = mu_min[static_cast<std::size_t>(s.phase[i])];
      mu = std::min(mu, nu * double(s.rho[i]));
    }
    for (std::size_t k = 0; k < prm_.surface_tension.size(); ++k) {
      const auto& pair = prm_.surface_tension[k];
      const auto& sigma = materials_.sigma[k];
      const double sigma_max =
          sigma.is_constant() ? pair.sigma
                              : *std::max_element(sigma.table().y.begin(), sigma.table().y.end());
      if (!(sigma_max > 0)) continue;
      const double mu_a = mu_min[static_cast<std::size_t>(pair.phase_a)],
                   mu_b = mu_min[static_cast<std::size_t>(pair.phase_b)];
      const double mu_sum = (mu_a < 1e300 ? mu_a : 0.0) + (mu_b < 1e300 ? mu_b : 0.0);
      const double rho = 0.5 * (prm_.phases[static_cast<std::size_t>(pair.phase_a)].rho0 +
                                prm_.phases[static_cast<std::size_t>(pair.phase_b)].rho0);
      c.capillary = std::min(c.capillary, visco_capillary_dt(mu_sum, sigma_max, rho, h));
    }
    return implicit_dt_from_criteria(c, limits);
  }

  // The explicit laminar limit where nu follows T: 0.125 h^2 / the largest nu now.
  double explicit_laminar_dt(const State& s) const {
    double nu_max = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] == kFluid) nu_max = std::max(nu_max, double(s.nu[i]));
    return nu_max > 0 ? 0.125 * prm_.h * prm_.h / nu_max : 0.0;
  }
  bool varying_viscosity() const { return varying_viscosity_; }

  // The CG work: totals of this process, and the iterations of the current step (what
  // diagnostics.csv records, the same with or without a restart).
  struct Counters {
    long viscous_solves = 0, viscous_iterations = 0, thermal_solves = 0, thermal_iterations = 0;
    long step_viscous = 0, step_thermal = 0;
  };
  Counters counters() const {
    return {viscous_solves_,     viscous_iterations_, thermal_solves_,
            thermal_iterations_, step_viscous_,       step_thermal_};
  }
  void begin_step() { step_viscous_ = step_thermal_ = 0; }

private:
  double nu_of(const State& s, std::size_t i) const {
    return s.nu.empty() ? phases_.nu[static_cast<std::size_t>(s.phase[i])] : double(s.nu[i]);
  }

  // Walls held at a temperature take their history's value at t.
  void set_walls(State& s, double t) const {
    if (materials_.walls.empty()) return;
    std::vector<double> T(materials_.walls.size());
    for (std::size_t k = 0; k < T.size(); ++k)
      T[k] = materials_.walls[k].at(t);
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] != kFluid && s.thermal_group[i] >= 0)
        s.temperature[i] = static_cast<Real>(T[static_cast<std::size_t>(s.thermal_group[i])]);
  }

  // The first thermal.walls entry naming the wall's face (or plates), -1 for none.
  std::int32_t wall_group(const State& s, std::size_t i) const {
    constexpr std::array<int, 3> axes =
        Dim == 2 ? std::array<int, 3>{0, 2, -1} : std::array<int, 3>{0, 1, 2};
    unsigned faces = 0;
    const double tol = 0.25 * prm_.spacing;
    for (int d = 0; d < Dim; ++d) {
      const int a = axes[static_cast<std::size_t>(d)];
      const auto u = static_cast<std::size_t>(a);
      if (s.x[d][i] < prm_.domain_min[u] + tol) faces |= kWallFace(a, false);
      if (s.x[d][i] > prm_.domain_max[u] - tol) faces |= kWallFace(a, true);
    }
    if (faces == 0) faces = kPlateWalls;
    for (std::size_t k = 0; k < prm_.thermal.walls.size(); ++k)
      if (prm_.thermal.walls[k].faces & faces) return static_cast<std::int32_t>(k);
    return -1;
  }

  // T = Tb + (Tt - Tb) xi^n through the layer: xi from the substrate face (half a spacing
  // below the lowest fluid particle) to the top (half a spacing above the highest), along the
  // last axis (z, up).
  void apply_quasi_steady(State& s, double t) const {
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] == kFluid)
        lo = std::min(lo, s.x[Dim - 1][i]), hi = std::max(hi, s.x[Dim - 1][i]);
    if (!(hi >= lo)) return;
    lo -= 0.5 * prm_.spacing, hi += 0.5 * prm_.spacing;
    const double Tb = materials_.bottom->at(t), Tt = materials_.top->at(t);
    const int n = prm_.thermal.quasi_steady.exponent;
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s.kind[i] == kFluid)
        s.temperature[i] = static_cast<Real>(
            quasi_steady_temperature(Tb, Tt, (s.x[Dim - 1][i] - lo) / (hi - lo), n));
  }

  // nu = eta(T) / rho0 where eta follows T; the thermal gas's pressure and sound speed.
  void refresh_fields(State& s) const {
    if (varying_viscosity_)
      for (std::size_t i = 0; i < s.size(); ++i) {
        const auto p = static_cast<std::size_t>(s.phase[i]);
        s.nu[i] = static_cast<Real>(materials_.dynamic_viscosity[p].at(double(s.temperature[i])) /
                                    prm_.phases[p].rho0);
      }
    if (thermal_)
      for (std::size_t i = 0; i < s.size(); ++i)
        if (s.kind[i] != kInactive && phases_.thermal_gas[static_cast<std::size_t>(s.phase[i])])
          phases_.refresh_pressure(s, i);
  }

  // Explicit conduction: the net flux from the gas into each free-surface particle, as a
  // temperature rate q A / (m c).
  void add_surface_exchange(State& s, double t) const {
    const auto& surface = prm_.thermal.surface;
    const double T_gas = materials_.surface_gas->at(t);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.kind[i] != kFluid || !(s.div_r[i] < surface_threshold_)) continue;
      const double q =
          surface_heat_flux(surface.h_c, surface.emissivity, T_gas, double(s.temperature[i]));
      s.dtemp[i] += static_cast<Real>(
          q * surface_area_ /
          (s.mass[i] * phases_.heat_capacity[static_cast<std::size_t>(s.phase[i])]));
    }
  }

  const Params& prm_;
  const PhaseTable& phases_;
  const MaterialInputs& materials_;
  ConductionConstants<Real> conduction_rates_;
  ConductionConstants<double> conduction_weights_;
  bool thermal_ = false, explicit_conduction_ = false, implicit_conduction_ = false;
  double temperature_step_ = 0.0; // the last implicit solve's largest |T^{n+1} - T^n| (K)
  bool quasi_steady_ = false, implicit_viscosity_ = false, varying_viscosity_ = false;
  double surface_area_ = 0, surface_threshold_ = 0;
  PairWeights weights_;
  std::array<std::vector<double>, Dim> remembered_; // the final viscous solve's initial guess
  std::size_t walls_ = 0;                           // wall particles of the last viscous solve
  std::vector<std::uint8_t> fixed_;
  std::vector<double> mass_, extra_, source_;
  long viscous_solves_ = 0, viscous_iterations_ = 0, thermal_solves_ = 0, thermal_iterations_ = 0;
  long step_viscous_ = 0, step_thermal_ = 0;
};

} // namespace intusph
