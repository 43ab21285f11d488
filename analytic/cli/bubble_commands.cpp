// intusph-analytic patel, cell. Chapter 2 and Appendix B: one bubble (Patel 1980, thesis 2.8) and
// one Amon & Denson cell (2.9-2.11).
#include "analytic/bubble_growth.hpp"
#include "analytic/cli/command.hpp"
#include "sph/io/command_line.hpp"
#include "sph/io/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>

namespace intusph::analytic::cli {

namespace {

class PatelCommand final : public Command {
public:
  PatelCommand(CLI::App& app, std::string& output) {
    CLI::App* patel =
        app.add_subcommand("patel", "single bubble growth, Patel (1980), thesis 2.8 / Appendix B");
    patel->add_option("--R0", bubble.R0, "initial radius, m (default 0.01)");
    patel->add_option("--Pg0", atm_pg0, "initial gas pressure, atm (default 1.35)");
    patel->add_option("--eta", bubble.eta, "melt viscosity, Pa s (default 4000)")
        ->check(finite_positive());
    patel->add_option("--sigma", bubble.sigma, "surface tension, N/m (default 0.028)")
        ->check(finite_non_negative());
    patel->add_option(
        "--gas", gas,
        "gas closure: closed (Pg R^3 fixed), constant_pressure, mass_supply (default closed)");
    patel->add_option("--supply-mass", bubble.supply_mass, "mass_supply: gas mass added, kg")
        ->check(finite_non_negative());
    patel->add_option("--supply-time", bubble.supply_time, "mass_supply: over this time, s")
        ->check(finite_positive());
    patel
        ->add_option("--supply-start", bubble.supply_start,
                     "mass_supply: starting at this time, s (default 0)")
        ->check(finite_non_negative());
    patel->add_option(
        "--gas-eos", gas_eos,
        "mass_supply: ideal (isothermal ideal gas) or linear (Pg = c^2 (rho - rho0), the SPH "
        "gas's Morris EoS)");
    patel
        ->add_option("--gas-sound-speed", bubble.gas_sound_speed,
                     "linear gas EoS: c, m/s (default 30)")
        ->check(finite_positive());
    patel->add_option("--gas-rho0", bubble.gas_rho0, "linear gas EoS: rho0, kg/m^3 (default 1.9)");
    patel
        ->add_option("--gas-mass", bubble.initial_gas_mass,
                     "mass_supply: initial gas mass, kg (kg/m in 2-D; default from Pg0 and R0)")
        ->check(finite_non_negative());
    patel->add_option("--Pa", bubble.Pa, "ambient (liquid) pressure, Pa (default 101325)")
        ->check(finite_non_negative());
    patel->add_option("--dimension", bubble.dimension,
                      "3 (sphere, default) or 2 (cylinder per unit depth)");
    patel
        ->add_option("--gas-temperature", bubble.gas_temperature,
                     "mass_supply: gas temperature, K (default 293.15)")
        ->check(finite_positive());
    patel
        ->add_option("--molar-mass", bubble.molar_mass,
                     "mass_supply: gas molar mass, kg/mol (default 0.029)")
        ->check(finite_positive());
    patel
        ->add_option(
            "--cells", bubble.cell_density,
            "nucleation sites per m^3: Amon & Denson cell model (2.9-2.11); 0 = single bubble")
        ->check(finite_non_negative());
    patel->add_option("--shell-factor", shell,
                      "cell model growth factor: printed (2.11 as in the thesis) or reciprocal");
    add_time_option(patel, "--end", end, "end time (default 0.05 s)");
    add_time_option(patel, "--every", every, "output interval (default 0.001 s)");
    patel
        ->add_option("--integrator", integrator,
                     "adaptive (Dormand-Prince 5(4)) or rk4 (fixed 1e-6 s, as the thesis)")
        ->check(CLI::IsMember({"adaptive", "rk4"}));
    patel->add_option("-o,--output", output, "CSV file (default: standard output)");
    app_ = patel;
  }

  void run(std::ostringstream& csv) override {
    limit_rows(end, every, "--end / --every");
    bubble.Pg0 = atm_pg0 * 101325.0;
    bubble.closure = parse_closure(gas);
    if (gas_eos != "ideal" && gas_eos != "linear")
      throw InputError("--gas-eos: expected ideal or linear, got '" + gas_eos + "'");
    bubble.gas_eos = gas_eos == "linear" ? GasEos::Linear : GasEos::IdealGas;
    bubble.shell_factor = parse_shell_factor(shell);
    const BubbleRun run = integrate_bubble(
        bubble, end, every, integrator == "rk4" ? Integrator::FixedRk4 : Integrator::Adaptive);
    csv << "# intusph-analytic patel: gas " << gas << ", integrator " << integrator << "\n";
    csv << "time_s,radius_m,gas_pressure_Pa,growth_rate_m_per_s,shell_radius_m,expansion_ratio\n";
    for (const auto& s : run.samples)
      csv << s.t << "," << s.R << "," << s.Pg << "," << s.dRdt << "," << s.S << "," << s.expansion
          << "\n";
    std::fprintf(stderr, "R(%g s) = %.6g mm\n", run.samples.back().t, run.samples.back().R * 1e3);
  }

private:
  BubbleParameters bubble;
  std::string gas = "closed", integrator = "adaptive";
  double end = 0.05, every = 0.001, atm_pg0 = 1.35;
  std::string gas_eos = "ideal";
  std::string shell = "printed";
};

class CellCommand final : public Command {
public:
  CellCommand(CLI::App& app, std::string& output) {
    CLI::App* cell = app.add_subcommand(
        "cell", "one Amon & Denson cell at fixed temperature (2.9-2.11): a bubble in a melt shell");
    cell->add_option("--R0", cell_bubble.R0, "initial bubble radius, m (default 0.01)");
    cell->add_option("--S0", cell_S0, "initial shell radius, m (default 0.02; N = 3/(4 pi S0^3))");
    cell->add_option("--Pg0", cell_pg0, "initial gas pressure, atm (default 1.35; closed bubble)");
    cell->add_option("--eta", cell_bubble.eta, "melt viscosity, Pa s (default 4000)")
        ->check(finite_positive());
    cell->add_option("--sigma", cell_bubble.sigma, "surface tension, N/m (default 0.028)")
        ->check(finite_non_negative());
    cell->add_option("--shell-factor", cell_shell, "printed (2.11 as printed) | reciprocal");
    cell->add_option("--dimension", cell_bubble.dimension,
                     "3: a spherical cell (default); 2: a cylindrical cell per unit depth, "
                     "S^2 = S0^2 + R^2 - R0^2 (docs/coating-expansion.md)")
        ->check(CLI::IsMember({2, 3}));
    add_time_option(cell, "--end", cell_end, "end time (default 0.05 s)");
    add_time_option(cell, "--every", cell_every, "output interval (default 0.001 s)");
    cell->add_option("-o,--output", output, "CSV file (default: standard output)");
    app_ = cell;
  }

  void run(std::ostringstream& csv) override {
    limit_rows(cell_end, cell_every, "--end / --every");
    if (!(cell_S0 > cell_bubble.R0))
      throw InputError("--S0: expected a shell radius larger than --R0");
    cell_bubble.cell_density = cell_bubble.dimension == 2
                                   ? 1.0 / (std::numbers::pi * cell_S0 * cell_S0)
                                   : 3.0 / (4.0 * std::numbers::pi * cell_S0 * cell_S0 * cell_S0);
    cell_bubble.Pg0 = cell_pg0 * 101325.0;
    cell_bubble.shell_factor = parse_shell_factor(cell_shell);
    const BubbleRun run = integrate_bubble(cell_bubble, cell_end, cell_every, Integrator::Adaptive);
    csv << "# intusph-analytic cell: closed bubble, " << cell_bubble.dimension
        << "-D, S0 = " << cell_S0 << " m, shell factor " << cell_shell << "\n";
    csv << "time_s,radius_m,gas_pressure_Pa,growth_rate_m_per_s,shell_radius_m,expansion_ratio\n";
    for (const auto& r : run.samples)
      csv << r.t << "," << r.R << "," << r.Pg << "," << r.dRdt << "," << r.S << "," << r.expansion
          << "\n";
    std::fprintf(stderr, "R(%g s) = %.6g mm, cell expansion %.4g\n", run.samples.back().t,
                 run.samples.back().R * 1e3, run.samples.back().expansion);
  }

private:
  BubbleParameters cell_bubble;
  double cell_S0 = 0.02, cell_pg0 = 1.35, cell_end = 0.05, cell_every = 0.001;
  std::string cell_shell = "printed";
};

} // namespace

void add_bubble_commands(CLI::App& app, std::string& output, const std::string&,
                         Commands& commands) {
  commands.push_back(std::make_unique<PatelCommand>(app, output));
  commands.push_back(std::make_unique<CellCommand>(app, output));
}

} // namespace intusph::analytic::cli
