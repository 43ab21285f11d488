// intusph-analytic: the thesis's analytic models (Chapters 2-4, Appendix B): single-bubble
// and cell growth, fire curves, the layer expansion model of Chapter 3, the char
// conductivity and protected steel of Chapter 4 with its parametric study, the EN 13381-4
// inverse, the specimen tables, a formulation screener and an explicit calibration. CSV
// goes to standard output or to --output (written whole, then renamed).
#include "analytic/bubble_growth.hpp"
#include "analytic/coating.hpp"
#include "analytic/expansion.hpp"
#include "analytic/fire_curves.hpp"
#include "analytic/reconstruct.hpp"
#include "analytic/specimens.hpp"
#include "analytic/steel.hpp"
#include "analytic/studies.hpp"
#include "sph/io/command_line.hpp"
#include "sph/io/error.hpp"
#include "sph/io/interrupt_cleanup.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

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
  // A device or pipe (-o /dev/stdout, a FIFO) is written in place: renaming a file over it
  // would replace the device node itself.
  std::error_code status_ec;
  if (std::filesystem::exists(file, status_ec) &&
      !std::filesystem::is_regular_file(file, status_ec)) {
    std::ofstream out(file);
    out << text;
    out.flush();
    if (!out) throw OutputError(file + ": write failed");
    return;
  }
  const std::string temporary = file + ".part";
  RemovedOnInterrupt removed(temporary);
  std::error_code ec;
  {
    std::ofstream out(temporary);
    if (!out) throw OutputError(file + ": cannot write");
    out << text;
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(temporary, ec);
      throw OutputError(file + ": write failed (disk full?); nothing was written");
    }
  }
  {
    std::lock_guard<std::mutex> hold(RemovedOnInterrupt::commit_lock());
    std::filesystem::rename(temporary, file, ec);
    if (!ec) removed.release();
  }
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw OutputError(file + ": cannot be replaced (" + ec.message() + ")");
  }
}

// -o names a file: refuse a folder (or a path under a missing folder) before any work.
void check_output(const std::string& file) {
  if (file.empty()) return;
  const std::filesystem::path path(file);
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(file + ": is a folder; -o expects the name of the CSV file to write");
  const std::filesystem::path parent = path.parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
    throw InputError(file + ": folder " + parent.string() + " does not exist");
}

// The material-data flags every coating command takes.
struct CoatingFlags {
  std::string coating, tga, viscosity, surface_tension, profile, shell;
  double viscosity_scale = 1.0;
  void add_to(CLI::App* app) {
    app->add_option("--coating", coating,
                    "coating properties YAML (default analytic/data/coating.yaml)");
    app->add_option(
        "--tga", tga,
        "CSV temperature_C,fraction_converted (default analytic/data/tga_conversion.csv)");
    app->add_option("--viscosity", viscosity,
                    "CSV temperature_C,viscosity_Pa_s (default analytic/data/viscosity.csv)");
    app->add_option(
        "--surface-tension", surface_tension,
        "CSV temperature_C,surface_tension_N_per_m (default analytic/data/surface_tension.csv)");
    app->add_option("--viscosity-scale", viscosity_scale,
                    "multiply the viscosity curve by this (default 1)")
        ->check(finite_positive());
    app->add_option(
        "--profile", profile,
        "temperature profile through the coating: upper | realistic | lower (Fig. 3.7)");
    app->add_option("--shell-factor", shell,
                    "cell growth factor: printed (2.11 as printed) | reciprocal");
  }
  CoatingData load() const {
    CoatingData c = CoatingData::load(coating, tga, viscosity, surface_tension);
    if (!(viscosity_scale > 0)) throw InputError("--viscosity-scale: expected a positive factor");
    c.viscosity_scale = viscosity_scale;
    if (!profile.empty()) c.profile = parse_profile(profile);
    if (!shell.empty()) c.shell_factor = parse_shell_factor(shell);
    return c;
  }
};

std::vector<double> parse_list(const std::string& text, const std::string& flag) {
  std::vector<double> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (end == item.c_str() || *end != '\0' || !(v > 0) || !std::isfinite(v))
      throw InputError(flag + ": expected positive numbers separated by commas, got '" + item +
                       "'");
    out.push_back(v);
  }
  if (out.empty()) throw InputError(flag + ": expected at least one value");
  return out;
}

} // namespace

int main(int argc, char** argv) {
  clean_up_on_interrupt("intusph-analytic");
  CLI::App app{
      "intusph-analytic: analytic models of intumescent coating expansion and protected steel\n"
      "temperature (thesis Chapters 2-4, Appendix B). Each subcommand writes CSV.\n"
      "Exit status: 0 done, 2 bad input, 3 a computation failed, 4 the output could not be "
      "written,\n"
      "130 interrupted (an -o file is then left as it was)."};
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
  std::string gas_eos = "ideal";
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
  std::string shell = "printed";
  patel
      ->add_option(
          "--cells", bubble.cell_density,
          "nucleation sites per m^3: Amon & Denson cell model (2.9-2.11); 0 = single bubble")
      ->check(finite_non_negative());
  patel->add_option("--shell-factor", shell,
                    "cell model growth factor: printed (2.11 as in the thesis) or reciprocal");
  patel->add_option("--end", end, "end time, s (default 0.05)")->check(finite_positive());
  patel->add_option("--every", every, "output interval, s (default 0.001)")
      ->check(finite_positive());
  patel
      ->add_option("--integrator", integrator,
                   "adaptive (Dormand-Prince 5(4)) or rk4 (fixed 1e-6 s, as the thesis)")
      ->check(CLI::IsMember({"adaptive", "rk4"}));
  patel->add_option("-o,--output", output, "CSV file (default: standard output)");

  // ---- fire
  auto* fire = app.add_subcommand("fire", "fire curve: gas temperature against time");
  std::string fire_name = "iso834";
  double fire_end = 7200, fire_every = 60;
  fire->add_option(
      "curve", fire_name,
      "iso834 | hydrocarbon | smouldering | slow | fast | FILE.csv (time_s,temperature_C)");
  fire->add_option("--end", fire_end, "end time, s (default 7200)")->check(finite_positive());
  fire->add_option("--every", fire_every, "interval, s (default 60)")->check(finite_positive());
  fire->add_option("-o,--output", output, "CSV file (default: standard output)");

  // ---- steel
  auto* steel =
      app.add_subcommand("steel", "protected steel temperature, EN 1993-1-2 (thesis 4.8-4.11)");
  SteelProblem problem;
  std::string steel_fire = "iso834", lambda_file;
  double lambda = 0.1, limit = 550.0;
  steel->add_option("--fire", steel_fire,
                    "iso834 | hydrocarbon | smouldering | slow | fast | FILE.csv (default iso834)");
  steel->add_option("--section-factor", problem.section_factor, "Ap/V, 1/m (default 200)")
      ->check(finite_positive());
  steel->add_option("--dft", problem.thickness, "coating thickness, m (default 0.001)")
      ->check(finite_positive());
  steel->add_option("--lambda", lambda, "coating conductivity, W/(m K), constant (default 0.1)")
      ->check(finite_positive());
  steel->add_option("--lambda-table", lambda_file,
                    "CSV T_C,lambda: conductivity against coating temperature");
  steel
      ->add_option("--coating-density", problem.coating_density,
                   "kg/m^3 (default 0: heat capacity neglected)")
      ->check(finite_non_negative());
  steel
      ->add_option("--coating-specific-heat", problem.coating_specific_heat,
                   "J/(kg K) (default 1000)")
      ->check(finite_non_negative());
  steel->add_flag("--fire-resistance", problem.fire_side_resistance,
                  "add the fire-side resistance 1/h, h = 25 + e sigma (...) (thesis 4.9-4.11)");
  steel->add_option("--dt", problem.dt, "time step, s (default 10; at most 30)")
      ->check(finite_positive());
  steel->add_option("--end", problem.end, "end time, s (default 7200)")->check(finite_positive());
  steel->add_option("--limit", limit,
                    "report the time to reach this steel temperature, C (default 550)");
  std::string steel_model = "en1993";
  CoatingFlags steel_flags;
  steel->add_option(
      "--model", steel_model,
      "en1993: the given lambda (constant or table); one-layer / multi-layer: the coating's "
      "conductivity from its expansion (4.12-4.18; coating flags apply)");
  steel_flags.add_to(steel);
  steel->add_option("-o,--output", output, "CSV file (default: standard output)");

  // ---- conductivity
  auto* conductivity = app.add_subcommand(
      "conductivity",
      "expansion and char conductivity under uniform heating rates (4.1-4.7, Fig. 4.1-4.3)");
  CoatingFlags conductivity_flags;
  conductivity_flags.add_to(conductivity);
  std::string rates_text = "2,5,10,20,50,100";
  double conductivity_T_end = 900.0;
  conductivity->add_option("--rates", rates_text,
                           "heating rates, C/min (default 2,5,10,20,50,100)");
  conductivity
      ->add_option("--T-end", conductivity_T_end, "heat to this temperature, C (default 900)")
      ->check(finite_positive());
  conductivity->add_option("-o,--output", output, "CSV file (default: standard output)");

  // ---- cell
  auto* cell = app.add_subcommand(
      "cell", "one Amon & Denson cell at fixed temperature (2.9-2.11): a bubble in a melt shell");
  BubbleParameters cell_bubble;
  double cell_S0 = 0.02, cell_pg0 = 1.35, cell_end = 0.05, cell_every = 0.001;
  std::string cell_shell = "printed";
  cell->add_option("--R0", cell_bubble.R0, "initial bubble radius, m (default 0.01)");
  cell->add_option("--S0", cell_S0, "initial shell radius, m (default 0.02; N = 3/(4 pi S0^3))");
  cell->add_option("--Pg0", cell_pg0, "initial gas pressure, atm (default 1.35; closed bubble)");
  cell->add_option("--eta", cell_bubble.eta, "melt viscosity, Pa s (default 4000)")
      ->check(finite_positive());
  cell->add_option("--sigma", cell_bubble.sigma, "surface tension, N/m (default 0.028)")
      ->check(finite_non_negative());
  cell->add_option("--shell-factor", cell_shell, "printed (2.11 as printed) | reciprocal");
  cell->add_option("--end", cell_end, "end time, s (default 0.05)")->check(finite_positive());
  cell->add_option("--every", cell_every, "output interval, s (default 0.001)")
      ->check(finite_positive());
  cell->add_option("-o,--output", output, "CSV file (default: standard output)");

  // ---- expansion
  auto* expansion = app.add_subcommand(
      "expansion",
      "coating expansion history (Chapter 3): a specimen, a fire, the cone, or a heating rate");
  CoatingFlags expansion_flags;
  expansion_flags.add_to(expansion);
  std::string specimen_id, expansion_fire, specimens_file, expansion_model = "multi-layer";
  double heating_rate = 0, cone_flux = 0, steel_mm = 10, dft_mm = 1.0, expansion_end = 0,
         expansion_T_end = 900;
  expansion->add_option("--specimen", specimen_id,
                        "a specimen of Tables 3.1-3.5 (e.g. B08ISO, C12L1)");
  expansion->add_option("--fire", expansion_fire,
                        "furnace: slow | iso834 | fast | hydrocarbon | smouldering | FILE.csv");
  expansion->add_option("--cone", cone_flux, "cone calorimeter heat flux, kW/m^2 (3.6)")
      ->check(finite_non_negative());
  expansion
      ->add_option("--heating-rate", heating_rate, "uniform heating at this rate, C/min (Fig. 4.1)")
      ->check(finite_non_negative());
  expansion->add_option("--steel", steel_mm, "steel plate thickness, mm (default 10)")
      ->check(finite_positive());
  expansion->add_option("--dft", dft_mm, "dry film thickness, mm (default 1.0)")
      ->check(finite_positive());
  expansion->add_option("--model", expansion_model,
                        "coating heat transfer: one-layer | multi-layer (default)");
  expansion->add_option("--end", expansion_end, "end time, s (default 7200 furnace, 3600 cone)")
      ->check(finite_positive());
  expansion
      ->add_option("--T-end", expansion_T_end,
                   "--heating-rate: heat to this temperature, C (default 900)")
      ->check(finite_positive());
  expansion->add_option("--specimens", specimens_file,
                        "specimen table CSV (default analytic/data/specimens.csv)");
  expansion->add_option("-o,--output", output, "CSV file (default: standard output)");

  // ---- tables
  auto* tables = app.add_subcommand(
      "tables", "Tables 3.1-3.5: measured, Zhang et al., the thesis and ours, with MAPE per table");
  CoatingFlags tables_flags;
  tables_flags.add_to(tables);
  std::string tables_specimens;
  tables->add_option("--specimens", tables_specimens,
                     "specimen table CSV (default analytic/data/specimens.csv)");
  tables->add_option("-o,--output", output, "CSV file (default: standard output)");

  // ---- insensitivity
  auto* insensitivity = app.add_subcommand(
      "insensitivity", "expansion against the number of nucleation sites (Figures 3.8-3.9)");
  CoatingFlags insensitivity_flags;
  insensitivity_flags.add_to(insensitivity);
  std::string insensitivity_specimen = "C12L1", bubbles_text = "36,360,3600,18000,36000,144000";
  insensitivity->add_option("--specimen", insensitivity_specimen,
                            "specimen (default C12L1, as Fig. 3.3)");
  insensitivity->add_option("--bubbles", bubbles_text,
                            "total bubble counts (default 36,360,3600,18000,36000,144000)");
  insensitivity->add_option("-o,--output", output, "CSV file (default: standard output)");

  // ---- inverse
  auto* inverse = app.add_subcommand(
      "inverse", "EN 13381-4 effective conductivity from a steel history (4.19)");
  std::string inverse_file;
  double inverse_sf = 200, inverse_dft = 1e-3;
  inverse->add_option("history", inverse_file, "CSV time_s,gas_C,steel_C (e.g. from steel)")
      ->required();
  inverse->add_option("--section-factor", inverse_sf, "Ap/V, 1/m (default 200)")
      ->check(finite_positive());
  inverse->add_option("--dft", inverse_dft, "coating thickness, m (default 0.001)")
      ->check(finite_positive());
  double inverse_rho = 0, inverse_cp = 0;
  inverse
      ->add_option("--coating-density", inverse_rho,
                   "kg/m^3, for phi (default 0: heat capacity neglected)")
      ->check(finite_non_negative());
  inverse->add_option("--coating-specific-heat", inverse_cp, "J/(kg K), for phi (default 0)")
      ->check(finite_non_negative());
  inverse->add_option("-o,--output", output, "CSV file (default: standard output)");

  // ---- parametric
  auto* parametric = app.add_subcommand(
      "parametric",
      "Chapter 4 study: section factors x DFT x fires; ISO-extracted conductivity elsewhere");
  CoatingFlags parametric_flags;
  parametric_flags.add_to(parametric);
  std::string sf_text = "333,200,100,50", dft_text = "0.4,0.8,1.2,1.6,2.0",
              fires_text = "fast,iso834,slow,smouldering";
  double parametric_limit = 550;
  parametric->add_option("--section-factors", sf_text,
                         "Ap/V values, 1/m (default 333,200,100,50: A-D)");
  parametric->add_option("--dfts", dft_text,
                         "coating thicknesses, mm (default 0.4,0.8,1.2,1.6,2.0)");
  parametric->add_option("--fires", fires_text, "fires (default fast,iso834,slow,smouldering)");
  parametric->add_option("--limit", parametric_limit,
                         "steel temperature for the time column, C (default 550)");
  parametric->add_option("-o,--output", output, "CSV file (default: standard output)");

  // ---- screen
  auto* screen = app.add_subcommand(
      "screen", "rank formulations (coating YAML files) by time for the steel to reach 550 C");
  std::vector<std::string> formulations;
  std::string screen_fire = "iso834";
  double screen_sf = 200, screen_dft = 1.0, screen_limit = 550, screen_end = 14400;
  screen
      ->add_option("formulations", formulations,
                   "coating YAML files (each may name its own curves)")
      ->required();
  screen->add_option("--fire", screen_fire, "fire (default iso834)");
  screen->add_option("--section-factor", screen_sf, "Ap/V, 1/m (default 200)")
      ->check(finite_positive());
  screen->add_option("--dft", screen_dft, "dry film thickness, mm (default 1.0)")
      ->check(finite_positive());
  screen->add_option("--limit", screen_limit, "steel temperature, C (default 550)");
  screen->add_option("--end", screen_end, "longest time simulated, s (default 14400)")
      ->check(finite_positive());
  screen->add_option("-o,--output", output, "CSV file (default: standard output)");

  // ---- calibrate
  auto* calibrate = app.add_subcommand(
      "calibrate",
      "fit one named parameter on named training specimens; report the error on the rest");
  CoatingFlags calibrate_flags;
  calibrate_flags.add_to(calibrate);
  std::string calibrate_parameter = "viscosity_scale", train_text, calibrate_specimens;
  double calibrate_lo = 1e-2, calibrate_hi = 1e6;
  calibrate->add_option("--parameter", calibrate_parameter,
                        "viscosity_scale | gas_retained (default viscosity_scale)");
  calibrate->add_option("--train", train_text, "training specimen ids, comma-separated")
      ->required();
  calibrate
      ->add_option("--lo", calibrate_lo,
                   "smallest value searched (default 1e-2; gas_retained: 1e-3)")
      ->check(finite_positive());
  calibrate
      ->add_option("--hi", calibrate_hi, "largest value searched (default 1e6; gas_retained: 1)")
      ->check(finite_positive());
  calibrate->add_option("--specimens", calibrate_specimens,
                        "specimen table CSV (default analytic/data/specimens.csv)");
  calibrate->add_option("-o,--output", output, "CSV file (default: standard output)");

  // ---- reconstruct
  auto* reconstruct = app.add_subcommand(
      "reconstruct",
      "recover the viscosity curve (Fig. 3.5) from the thesis's own predictions: an explicit "
      "Levenberg-Marquardt fit on training tables, reported on the others");
  CoatingFlags reconstruct_flags;
  reconstruct_flags.add_to(reconstruct);
  ReconstructionOptions reconstruction;
  std::string train_tables = "slow,iso834,cone50", validate_tables = "fast,cone65",
              reconstruct_specimens, reconstruct_dir, window_text = "150,600";
  reconstruct->add_option("--train", train_tables,
                          "training tables (default slow,iso834,cone50; of slow, iso834, fast, "
                          "cone50, cone65)");
  reconstruct->add_option("--validate", validate_tables,
                          "validation tables (default fast,cone65; 'none' for none)");
  reconstruct->add_option("--order", reconstruction.order,
                          "order of the log10 viscosity polynomial, 1-7 (default 3)");
  reconstruct->add_option("--window", window_text,
                          "temperatures lo,hi (C) the polynomial spans; held outside (default "
                          "150,600)");
  reconstruct->add_flag("--fit-gas-retained", reconstruction.fit_gas_retained,
                        "also fit the retained fraction of the converted gas (written as a "
                        "scaled TGA curve)");
  reconstruct
      ->add_option("--max-evaluations", reconstruction.max_evaluations,
                   "evaluations of the training set before the fit gives up (default 600)")
      ->check(at_least(2));
  reconstruct->add_option("--specimens", reconstruct_specimens,
                          "specimen table CSV (default analytic/data/specimens.csv)");
  reconstruct->add_option("-o,--output", reconstruct_dir,
                          "existing folder to write viscosity.csv (and tga_conversion.csv) into "
                          "(default: print the scores only)");

  if (const auto stop = parse_command_line(app, argc, argv, "intusph-analytic")) return *stop;
  try {
    // A time series is written whole before it is renamed into place: refuse one of more
    // than 10 million rows (a mistyped --end or --every) before spending memory on it.
    const auto limit_rows = [](double span, double step, const char* options) {
      if (span / step > 1e7) {
        char text[160];
        std::snprintf(text, sizeof text,
                      "%s: %.3g rows asked for, more than the 10 million an output may hold",
                      options, span / step);
        throw InputError(text);
      }
    };
    check_output(output);
    if (*patel) limit_rows(end, every, "--end / --every");
    if (*fire) limit_rows(fire_end, fire_every, "--end / --every");
    if (*steel) limit_rows(problem.end, problem.dt, "--end / --dt");
    if (*cell) limit_rows(cell_end, cell_every, "--end / --every");
    std::ostringstream csv;
    csv.precision(10);
    if (*patel) {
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
    } else if (*conductivity) {
      const CoatingData coating = conductivity_flags.load();
      const ConductivityTable table =
          ConductivityTable::build(coating, parse_list(rates_text, "--rates"), conductivity_T_end);
      csv << "# intusph-analytic conductivity: uniform heating, E_max = " << table.max_expansion()
          << ", profile-free (uniform temperature)\n";
      csv << "rate_C_per_min,temperature_C,expansion_ratio,apparent_W_per_mK,effective_W_per_mK\n";
      for (const auto& r : table.rows())
        csv << r.rate << "," << r.T << "," << r.E << "," << r.apparent << "," << r.effective
            << "\n";
      for (double rate : table.rates()) {
        double E_end = 1;
        for (const auto& r : table.rows())
          if (r.rate == rate) E_end = std::max(E_end, r.E);
        std::fprintf(stderr, "%g C/min: largest expansion ratio %.1f\n", rate, E_end);
      }
    } else if (*fire) {
      const FireCurve curve = heating_curve(fire_name);
      csv << "time_s,temperature_C\n";
      for (double t = 0; t <= fire_end + 1e-9; t += fire_every)
        csv << t << "," << curve.temperature(t) << "\n";
    } else if (*cell) {
      if (!(cell_S0 > cell_bubble.R0))
        throw InputError("--S0: expected a shell radius larger than --R0");
      cell_bubble.cell_density = 3.0 / (4.0 * std::numbers::pi * cell_S0 * cell_S0 * cell_S0);
      cell_bubble.Pg0 = cell_pg0 * 101325.0;
      cell_bubble.shell_factor = parse_shell_factor(cell_shell);
      const BubbleRun run =
          integrate_bubble(cell_bubble, cell_end, cell_every, Integrator::Adaptive);
      csv << "# intusph-analytic cell: closed bubble, S0 = " << cell_S0 << " m, shell factor "
          << cell_shell << "\n";
      csv << "time_s,radius_m,gas_pressure_Pa,growth_rate_m_per_s,shell_radius_m,expansion_ratio\n";
      for (const auto& r : run.samples)
        csv << r.t << "," << r.R << "," << r.Pg << "," << r.dRdt << "," << r.S << "," << r.expansion
            << "\n";
      std::fprintf(stderr, "R(%g s) = %.6g mm, cell expansion %.4g\n", run.samples.back().t,
                   run.samples.back().R * 1e3, run.samples.back().expansion);
    } else if (*expansion) {
      const CoatingData coating = expansion_flags.load();
      const int modes =
          (!specimen_id.empty()) + (!expansion_fire.empty()) + (cone_flux > 0) + (heating_rate > 0);
      if (modes != 1)
        throw InputError(
            "expansion: give exactly one of --specimen, --fire, --cone, --heating-rate");
      if (heating_rate > 0) {
        const auto rows = uniform_heating(coating, heating_rate, expansion_T_end, 10.0);
        csv << "# intusph-analytic expansion: uniform heating " << heating_rate << " C/min\n";
        csv << "temperature_C,time_s,expansion_ratio\n";
        for (const auto& r : rows)
          csv << r.T << "," << (r.T - 20.0) / heating_rate * 60.0 << "," << r.E << "\n";
        std::fprintf(stderr, "expansion ratio %.2f at %g C\n", rows.back().E, rows.back().T);
      } else {
        Scenario sc;
        std::string label;
        if (!specimen_id.empty()) {
          const Specimen sp = find_specimen(read_specimens(specimens_file), specimen_id);
          sc = specimen_scenario(sp);
          label = "specimen " + sp.id + " (" + sp.heating + ", measured E " +
                  std::to_string(sp.measured_E) + ")";
        } else {
          if (!(dft_mm > 0)) throw InputError("--dft: expected a positive dry film thickness (mm)");
          sc.dft = dft_mm * 1e-3;
          sc.steel_thickness = steel_mm * 1e-3;
          if (cone_flux > 0) {
            sc.cone_flux = cone_flux * 1e3;
            sc.end = 3600;
            label = "cone " + std::to_string(cone_flux) + " kW/m^2";
          } else {
            sc.fire = heating_curve(expansion_fire);
            label = "fire " + expansion_fire;
          }
        }
        if (expansion_model != "one-layer" && expansion_model != "multi-layer")
          throw InputError("--model: expected one-layer or multi-layer, got '" + expansion_model +
                           "'");
        sc.model =
            expansion_model == "one-layer" ? CoatingModel::OneLayer : CoatingModel::MultiLayer;
        if (expansion_end > 0) sc.end = expansion_end;
        const ConductivityTable table = ConductivityTable::build(coating, default_rates());
        const auto history = run_scenario(coating, table, sc);
        csv << "# intusph-analytic expansion: " << label << ", profile "
            << to_string(coating.profile) << ", " << expansion_model << "\n";
        csv << "time_s,fire_C,surface_C,steel_C,expansion_ratio,thickness_mm,lambda_eff_W_per_mK\n";
        double E_max = 1;
        for (const auto& r : history) {
          csv << r.t << "," << r.T_fire << "," << r.T_surface << "," << r.T_steel << "," << r.E
              << "," << r.E * sc.dft * 1e3 << "," << r.lambda_coating << "\n";
          E_max = std::max(E_max, r.E);
        }
        std::fprintf(stderr, "largest expansion ratio %.2f (%.1f mm); steel %.0f C at %.0f min\n",
                     E_max, E_max * sc.dft * 1e3, history.back().T_steel, history.back().t / 60);
      }
    } else if (*tables) {
      const CoatingData coating = tables_flags.load();
      const auto rows = expansion_table(coating, read_specimens(tables_specimens));
      csv << "# intusph-analytic tables: final expansion ratios, Tables 3.1-3.5 (ours: largest E "
             "of the run,"
             " multi-layer, profile "
          << to_string(coating.profile) << ")\n";
      csv << "id,heating,steel_mm,dft_mm,measured_E,zhang_E,thesis_E,ours_E\n";
      for (const auto& r : rows)
        csv << r.specimen.id << "," << r.specimen.heating << "," << r.specimen.steel_mm << ","
            << r.specimen.dft_mm << "," << r.specimen.measured_E << "," << r.specimen.zhang_E << ","
            << r.specimen.thesis_E << "," << r.ours << "\n";
      std::fprintf(stderr, "%-8s %9s %9s %9s   (mean absolute percentage error against measured)\n",
                   "table", "Zhang", "thesis", "ours");
      for (const char* h : {"slow", "iso834", "fast", "cone50", "cone65"}) {
        std::vector<TableRow> part;
        for (const auto& r : rows)
          if (r.specimen.heating == h) part.push_back(r);
        if (part.empty()) continue;
        std::fprintf(stderr, "%-8s %8.1f%% %8.1f%% %8.1f%%\n", h,
                     mape(part, [](const TableRow& r) { return r.specimen.zhang_E; }),
                     mape(part, [](const TableRow& r) { return r.specimen.thesis_E; }),
                     mape(part, [](const TableRow& r) { return r.ours; }));
      }
    } else if (*insensitivity) {
      CoatingData coating = insensitivity_flags.load();
      const Specimen sp = find_specimen(read_specimens(), insensitivity_specimen);
      const ConductivityTable table = ConductivityTable::build(coating, default_rates());
      csv << "# intusph-analytic insensitivity: specimen " << sp.id
          << "; layers = round((N/36)^(1/3)) through the thickness, the rest in plane (36,000 = 10 "
             "x 3,600)\n";
      csv << "bubbles,layers,sites_in_plane,final_expansion_ratio,final_thickness_mm,E_at_quarter,"
             "E_at_half\n";
      for (double N : parse_list(bubbles_text, "--bubbles")) {
        CoatingData c = coating;
        c.layers = std::max(1, static_cast<int>(std::lround(std::cbrt(N / 36.0))));
        c.sites_in_plane = N / c.layers;
        const auto history = run_scenario(c, table, specimen_scenario(sp));
        double E = 1;
        for (const auto& r : history)
          E = std::max(E, r.E);
        csv << N << "," << c.layers << "," << c.sites_in_plane << "," << E << "," << E * sp.dft_mm
            << "," << history[history.size() / 4].E << "," << history[history.size() / 2].E << "\n";
      }
    } else if (*inverse) {
      const auto rows = read_history(inverse_file);
      const auto lambda = en13381_inverse(rows[0], rows[1], rows[2], inverse_sf, inverse_dft,
                                          inverse_rho, inverse_cp);
      csv << "# intusph-analytic inverse: EN 13381-4 (4.19), Ap/V " << inverse_sf << " 1/m, dft "
          << inverse_dft << " m\n";
      csv << "time_s,mean_C,steel_C,lambda_W_per_mK\n";
      for (const auto& r : lambda)
        csv << r.t << "," << r.T_mean << "," << r.T_steel << "," << r.lambda << "\n";
    } else if (*parametric) {
      const CoatingData coating = parametric_flags.load();
      // Steel sections span Ap/V of about 10-1000 1/m and coatings a few mm at most.
      const auto within = [](std::vector<double> values, double hi, const char* flag) {
        for (double v : values)
          if (v > hi) {
            char text[160];
            std::snprintf(text, sizeof text, "%s: expected values up to %g, got %g", flag, hi, v);
            throw InputError(text);
          }
        return values;
      };
      run_parametric(coating,
                     within(parse_list(sf_text, "--section-factors"), 5000, "--section-factors"),
                     within(parse_list(dft_text, "--dfts"), 100, "--dfts"), split_names(fires_text),
                     parametric_limit, csv);
    } else if (*screen) {
      run_screen(formulations, screen_fire, screen_sf, screen_dft * 1e-3, screen_limit, screen_end,
                 csv);
    } else if (*reconstruct) {
      if (train_tables.empty()) throw InputError("--train: expected at least one table");
      if (validate_tables.empty())
        throw InputError("--validate: expected tables, or 'none' for no validation");
      reconstruction.train = split_names(train_tables);
      reconstruction.validate =
          validate_tables == "none" ? std::vector<std::string>{} : split_names(validate_tables);
      const std::vector<double> window = parse_list(window_text, "--window");
      if (window.size() != 2) throw InputError("--window: expected two temperatures lo,hi");
      reconstruction.T_lo = window[0], reconstruction.T_hi = window[1];
      if (!reconstruct_dir.empty() && !std::filesystem::is_directory(reconstruct_dir))
        throw InputError(reconstruct_dir + ": expected an existing folder for the fitted files");
      const CoatingData base = reconstruct_flags.load();
      const Reconstruction r =
          reconstruct_viscosity(base, read_specimens(reconstruct_specimens), reconstruction);
      csv << "# intusph-analytic reconstruct: " << r.evaluations << " evaluations, "
          << r.stop_reason << "; rms ln(E_ours/E_thesis) on training " << r.rms_log_residual
          << "\n";
      print_scores(r.scores, csv);
      if (!r.converged) {
        std::fprintf(stderr, "%s", csv.str().c_str());
        throw std::runtime_error("reconstruct: the fit did not converge (" + r.stop_reason +
                                 "; last rms of ln(E_ours/E_thesis) " +
                                 std::to_string(r.rms_log_residual) + "); nothing was written");
      }
      if (!reconstruct_dir.empty()) {
        std::string command = "intusph-analytic";
        for (int k = 1; k < argc; ++k)
          command += std::string(" ") + argv[k];
        write_reconstruction(r, base, reconstruction, command, reconstruct_dir);
        csv << "# wrote " << reconstruct_dir << "/viscosity.csv"
            << (reconstruction.fit_gas_retained ? " and tga_conversion.csv" : "") << "\n";
      }
    } else if (*calibrate) {
      const CoatingData coating = calibrate_flags.load();
      run_calibration(coating, calibrate_parameter, split_names(train_text), calibrate_lo,
                      calibrate_hi, read_specimens(calibrate_specimens), csv);
    } else if (*steel) {
      std::vector<SteelSample> history;
      if (steel_model == "one-layer" || steel_model == "multi-layer") {
        const CoatingData coating = steel_flags.load();
        Scenario sc;
        sc.fire = heating_curve(steel_fire);
        sc.section_factor = problem.section_factor;
        sc.dft = problem.thickness;
        sc.dt = problem.dt;
        sc.end = problem.end;
        sc.model = steel_model == "one-layer" ? CoatingModel::OneLayer : CoatingModel::MultiLayer;
        sc.expansion = false;
        history = steel_history(
            run_scenario(coating, ConductivityTable::build(coating, default_rates()), sc));
      } else if (steel_model == "en1993") {
        if (!lambda_file.empty())
          problem.conductivity = Conductivity::from_csv(lambda_file);
        else if (!(lambda > 0))
          throw InputError("--lambda: expected a positive conductivity");
        else
          problem.conductivity.constant = lambda;
        history = protected_steel(problem, heating_curve(steel_fire));
      } else {
        throw InputError("--model: expected en1993, one-layer or multi-layer, got '" + steel_model +
                         "'");
      }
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
  } catch (const OutputError& e) {
    std::fprintf(stderr, "intusph-analytic: error: %s\n", e.what());
    return 4;
  } catch (const InputError& e) {
    std::fprintf(stderr, "intusph-analytic: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "intusph-analytic: failed: %s\n", e.what());
    return 3;
  }
}
