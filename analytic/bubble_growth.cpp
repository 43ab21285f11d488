#include "analytic/bubble_growth.hpp"

#include "sph/io/error.hpp"

#include <boost/numeric/odeint.hpp>

#include <array>
#include <cmath>

namespace intusph::analytic {

namespace {
constexpr double kGasConstant = 8.314462618; // J/(mol K)
constexpr double kPi = 3.14159265358979323846;

using State = std::array<double, 2>; // R, and the gas mass m (mass supply) or unused

double bubble_volume(const BubbleParameters& p, double R) {
  return p.dimension == 2 ? kPi * R * R : 4.0 / 3.0 * kPi * R * R * R;
}

struct Rhs {
  const BubbleParameters& p;
  double pressure(const State& y) const {
    const double dim = p.dimension;
    if (p.closure == GasClosure::Closed) return p.Pg0 * std::pow(p.R0 / y[0], dim);
    if (p.closure == GasClosure::ConstantPressure) return p.Pg0;
    const double density = y[1] / bubble_volume(p, y[0]);
    return p.gas_eos == GasEos::Linear
               ? p.gas_sound_speed * p.gas_sound_speed * (density - p.gas_rho0)
               : density * kGasConstant * p.gas_temperature / p.molar_mass;
  }
  double initial_mass() const {
    if (p.initial_gas_mass > 0) return p.initial_gas_mass;
    const double V0 = bubble_volume(p, p.R0);
    return p.gas_eos == GasEos::Linear
               ? (p.Pg0 / (p.gas_sound_speed * p.gas_sound_speed) + p.gas_rho0) * V0
               : p.Pg0 * V0 * p.molar_mass / (kGasConstant * p.gas_temperature);
  }
  // S^D - R^D = S0^D - R0^D (2.9); 0 without cells.
  double melt() const {
    if (p.cell_density <= 0) return 0.0;
    const double S0 = p.initial_shell_radius();
    return std::pow(S0, p.dimension) - std::pow(p.R0, p.dimension);
  }
  double shell_radius(double R) const {
    return std::pow(melt() + std::pow(R, p.dimension), 1.0 / p.dimension);
  }
  void operator()(const State& y, State& dydt, double t) const {
    const double R = y[0], Pg = pressure(y);
    dydt[0] = R * amon_denson_strain_rate(Pg, p.Pa, p.sigma, p.eta, R, melt(), p.shell_factor,
                                          p.dimension);
    const bool supplying =
        p.supply_time > 0 && t >= p.supply_start && t < p.supply_start + p.supply_time;
    dydt[1] =
        p.closure == GasClosure::MassSupply && supplying ? p.supply_mass / p.supply_time : 0.0;
  }
};
} // namespace

double BubbleParameters::initial_shell_radius() const {
  if (!(cell_density > 0)) return 0.0;
  return dimension == 2 ? std::sqrt(1.0 / (kPi * cell_density))
                        : std::cbrt(3.0 / (4.0 * kPi * cell_density));
}

ShellFactor parse_shell_factor(const std::string& name) {
  if (name == "printed") return ShellFactor::Printed;
  if (name == "reciprocal") return ShellFactor::Reciprocal;
  throw InputError("--shell-factor: expected printed or reciprocal, got '" + name + "'");
}

GasClosure parse_closure(const std::string& name) {
  if (name == "closed") return GasClosure::Closed;
  if (name == "constant_pressure") return GasClosure::ConstantPressure;
  if (name == "mass_supply") return GasClosure::MassSupply;
  throw InputError("--gas: expected closed, constant_pressure or mass_supply, got '" + name + "'");
}

BubbleRun integrate_bubble(const BubbleParameters& p, double end_time, double output_interval,
                           Integrator integrator, double fixed_step, double tolerance) {
  if (!(p.R0 > 0)) throw InputError("--R0: expected a positive radius");
  if (!(p.eta > 0)) throw InputError("--eta: expected a positive viscosity");
  if (p.sigma < 0) throw InputError("--sigma: expected a surface tension >= 0");
  if (p.cell_density < 0) throw InputError("--cells: expected a nucleation density >= 0 (per m^3)");
  if (p.dimension != 2 && p.dimension != 3) throw InputError("--dimension: expected 2 or 3");
  if (p.cell_density > 0 && !(p.initial_shell_radius() > p.R0))
    throw InputError(std::string("--cells: the initial shell radius S0 = ") +
                     (p.dimension == 2 ? "(1/(pi N))^(1/2)" : "(3/(4 pi N))^(1/3)") + " = " +
                     std::to_string(p.initial_shell_radius()) + " m must exceed R0");
  if (p.gas_eos == GasEos::Linear && !(p.gas_sound_speed > 0 && p.gas_rho0 > 0))
    throw InputError(
        "--gas-sound-speed and --gas-rho0: expected positive values for the linear gas EoS");
  if (!(end_time > 0) || !(output_interval > 0))
    throw InputError("--end and --every must be positive");
  namespace odeint = boost::numeric::odeint;
  Rhs rhs{p};
  State y{p.R0, rhs.initial_mass()};
  BubbleRun run;
  auto record = [&](double t) {
    State dydt{};
    rhs(y, dydt, t);
    const double S = p.cell_density > 0 ? rhs.shell_radius(y[0]) : 0.0;
    const double S0 = p.initial_shell_radius();
    run.samples.push_back(
        {t, y[0], rhs.pressure(y), dydt[0], S, S0 > 0 ? std::pow(S / S0, p.dimension) : 1.0});
  };
  record(0.0);
  const long outputs = std::lround(end_time / output_interval);
  double t = 0.0;
  for (long k = 1; k <= outputs; ++k) {
    const double t_next = std::min(end_time, k * output_interval);
    if (integrator == Integrator::FixedRk4) {
      odeint::runge_kutta4<State> stepper;
      const long steps = std::lround((t_next - t) / fixed_step);
      for (long s = 0; s < steps; ++s, t += fixed_step)
        stepper.do_step(rhs, y, t, fixed_step);
      t = t_next;
    } else {
      auto stepper =
          odeint::make_controlled(tolerance, tolerance, odeint::runge_kutta_dopri5<State>());
      odeint::integrate_adaptive(stepper, rhs, y, t, t_next, 1e-7);
      t = t_next;
    }
    record(t);
  }
  return run;
}

} // namespace intusph::analytic
