// intusph-analytic: the thesis's analytic models (Chapters 2-4, Appendix B). This first part
// has the single-bubble growth model, the fire curves and the EN 1993-1-2 protected-steel
// calculation; CSV goes to standard output or to --output (written whole, then renamed).
#include "bubble_growth.hpp"
#include "error.hpp"
#include "fire_curves.hpp"
#include "steel.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace intusph;
using namespace intusph::analytic;

namespace {

void emit(const std::string& text, const std::string& file) {
  if (file.empty()) {
    std::cout << text;
    return;
  }
  const std::string temporary = file + ".part";
  {
    std::ofstream out(temporary);
    if (!out) throw InputError(file + ": cannot write");
    out << text;
    if (!out) throw InputError(file + ": write failed");
  }
  std::filesystem::rename(temporary, file);
}

FireCurve fire_from(const std::string& spec) {
  if (spec.find('.') != std::string::npos || spec.find('/') != std::string::npos)
    return FireCurve::from_csv(spec);
  return FireCurve::named(spec);
}

} // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "intusph-analytic: analytic models of intumescent coating expansion and protected steel\n"
      "temperature (thesis Chapters 2-4, Appendix B). Each subcommand writes CSV."};
  app.require_subcommand(1);
  std::string output;

  // ---- patel
  auto* patel =
      app.add_subcommand("patel", "single bubble growth, Patel (1980), thesis 2.8 / Appendix B");
  BubbleParameters bubble;
  std::string gas = "closed", integrator = "adaptive";
  double end = 0.05, every = 0.001, atm_pg0 = 1.35;
  patel->add_option("--R0", bubble.R0, "initial radius, m (default 0.01)");
  patel->add_option("--Pg0", atm_pg0, "initial gas pressure, atm (default 1.35)");
  patel->add_option("--eta", bubble.eta, "melt viscosity, Pa s (default 4000)");
  patel->add_option("--sigma", bubble.sigma, "surface tension, N/m (default 0.028)");
  patel->add_option(
      "--gas", gas,
      "gas closure: closed (Pg R^3 fixed), constant_pressure, mass_supply (default closed)");
  patel->add_option("--supply-mass", bubble.supply_mass, "mass_supply: gas mass added, kg");
  patel->add_option("--supply-time", bubble.supply_time, "mass_supply: over this time, s");
  patel->add_option("--gas-temperature", bubble.gas_temperature,
                    "mass_supply: gas temperature, K (default 293.15)");
  patel->add_option("--molar-mass", bubble.molar_mass,
                    "mass_supply: gas molar mass, kg/mol (default 0.029)");
  std::string shell = "printed";
  patel->add_option(
      "--cells", bubble.cell_density,
      "nucleation sites per m^3: Amon & Denson cell model (2.9-2.11); 0 = single bubble");
  patel->add_option("--shell-factor", shell,
                    "cell model growth factor: printed (2.11 as in the thesis) or reciprocal");
  patel->add_option("--end", end, "end time, s (default 0.05)");
  patel->add_option("--every", every, "output interval, s (default 0.001)");
  patel
      ->add_option("--integrator", integrator,
                   "adaptive (Dormand-Prince 5(4)) or rk4 (fixed 1e-6 s, as the thesis)")
      ->check(CLI::IsMember({"adaptive", "rk4"}));
  patel->add_option("-o,--output", output, "CSV file (default: standard output)");

  // ---- fire
  auto* fire = app.add_subcommand("fire", "fire curve: gas temperature against time");
  std::string fire_name = "iso834";
  double fire_end = 7200, fire_every = 60;
  fire->add_option("curve", fire_name,
                   "iso834 | hydrocarbon | smouldering | FILE.csv (time_s,temperature_C)");
  fire->add_option("--end", fire_end, "end time, s (default 7200)");
  fire->add_option("--every", fire_every, "interval, s (default 60)");
  fire->add_option("-o,--output", output, "CSV file (default: standard output)");

  // ---- steel
  auto* steel =
      app.add_subcommand("steel", "protected steel temperature, EN 1993-1-2 (thesis 4.8-4.11)");
  SteelProblem problem;
  std::string steel_fire = "iso834", lambda_file;
  double lambda = 0.1, limit = 550.0;
  steel->add_option("--fire", steel_fire,
                    "iso834 | hydrocarbon | smouldering | FILE.csv (default iso834)");
  steel->add_option("--section-factor", problem.section_factor, "Ap/V, 1/m (default 200)");
  steel->add_option("--dft", problem.thickness, "coating thickness, m (default 0.001)");
  steel->add_option("--lambda", lambda, "coating conductivity, W/(m K), constant (default 0.1)");
  steel->add_option("--lambda-table", lambda_file,
                    "CSV T_C,lambda: conductivity against coating temperature");
  steel->add_option("--coating-density", problem.coating_density,
                    "kg/m^3 (default 0: heat capacity neglected)");
  steel->add_option("--coating-specific-heat", problem.coating_specific_heat,
                    "J/(kg K) (default 1000)");
  steel->add_flag("--fire-resistance", problem.fire_side_resistance,
                  "add the fire-side resistance 1/h, h = 25 + e sigma (...) (thesis 4.9-4.11)");
  steel->add_option("--dt", problem.dt, "time step, s (default 10; at most 30)");
  steel->add_option("--end", problem.end, "end time, s (default 7200)");
  steel->add_option("--limit", limit,
                    "report the time to reach this steel temperature, C (default 550)");
  steel->add_option("-o,--output", output, "CSV file (default: standard output)");

  CLI11_PARSE(app, argc, argv);
  try {
    std::ostringstream csv;
    csv.precision(10);
    if (*patel) {
      bubble.Pg0 = atm_pg0 * 101325.0;
      bubble.closure = parse_closure(gas);
      bubble.shell_factor = parse_shell_factor(shell);
      const BubbleRun run = integrate_bubble(
          bubble, end, every, integrator == "rk4" ? Integrator::FixedRk4 : Integrator::Adaptive);
      csv << "# intusph-analytic patel: gas " << gas << ", integrator " << integrator << "\n";
      csv << "time_s,radius_m,gas_pressure_Pa,growth_rate_m_per_s,shell_radius_m,expansion_ratio\n";
      for (const auto& s : run.samples)
        csv << s.t << "," << s.R << "," << s.Pg << "," << s.dRdt << "," << s.S << "," << s.expansion
            << "\n";
      std::fprintf(stderr, "R(%g s) = %.6g mm\n", run.samples.back().t, run.samples.back().R * 1e3);
    } else if (*fire) {
      const FireCurve curve = fire_from(fire_name);
      csv << "time_s,temperature_C\n";
      for (double t = 0; t <= fire_end + 1e-9; t += fire_every)
        csv << t << "," << curve.temperature(t) << "\n";
    } else if (*steel) {
      if (!lambda_file.empty())
        problem.conductivity = Conductivity::from_csv(lambda_file);
      else if (!(lambda > 0))
        throw InputError("--lambda: expected a positive conductivity");
      else
        problem.conductivity.constant = lambda;
      const auto history = protected_steel(problem, fire_from(steel_fire));
      csv << "time_s,gas_C,steel_C\n";
      for (const auto& s : history)
        csv << s.t << "," << s.Tg << "," << s.Ts << "\n";
      const double t_limit = time_to_reach(history, limit);
      if (t_limit >= 0)
        std::fprintf(stderr, "steel reaches %g C at %.1f min\n", limit, t_limit / 60.0);
      else
        std::fprintf(stderr, "steel stays below %g C (%.1f C at %.1f min)\n", limit,
                     history.back().Ts, history.back().t / 60.0);
    }
    emit(csv.str(), output);
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "intusph-analytic: error: %s\n", e.what());
    return 2;
  }
}
