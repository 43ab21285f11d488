// intusph-analytic parametric, screen, calibrate, reconstruct. Studies over many runs: the Chapter
// 4 parametric study, the formulation screen, the explicit one-parameter calibration and the
// viscosity reconstruction (issue 12).
#include "analytic/cli/command.hpp"
#include "analytic/reconstruct.hpp"
#include "analytic/specimens.hpp"
#include "analytic/studies.hpp"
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

class ParametricCommand final : public Command {
public:
  ParametricCommand(CLI::App& app, std::string& output) {
    CLI::App* parametric = app.add_subcommand(
        "parametric",
        "Chapter 4 study: section factors x DFT x fires; ISO-extracted conductivity elsewhere");
    parametric_flags.add_to(parametric);
    parametric->add_option("--section-factors", sf_text,
                           "Ap/V values, 1/m (default 333,200,100,50: A-D; 10-1000 unless "
                           "--force)");
    parametric->add_option("--dfts", dft_text,
                           "coating thicknesses, mm, or each with its unit: 0.4,800um,0.12cm "
                           "(default 0.4,0.8,1.2,1.6,2.0; 0.05-20 mm unless --force)");
    add_layer_rate_option(parametric, parametric_layer_rate);
    parametric->add_flag("--force", parametric_force,
                         "accept a DFT or section factor outside the plausible ranges");
    parametric->add_option("--fires", fires_text, "fires (default fast,iso834,slow,smouldering)");
    parametric->add_option("--limit", parametric_limit,
                           "steel temperature for the time column, C (default 550)");
    parametric->add_option("-o,--output", output, "CSV file (default: standard output)");
    app_ = parametric;
  }

  void run(std::ostringstream& csv) override {
    const CoatingData coating = parametric_flags.load();
    run_parametric(coating,
                   parse_section_factor_list(sf_text, "--section-factors", parametric_force),
                   parse_dft_list_mm(dft_text, "--dfts", parametric_force), split_names(fires_text),
                   parametric_limit, csv, parse_layer_rate(parametric_layer_rate));
  }

private:
  CoatingFlags parametric_flags;
  std::string sf_text = "333,200,100,50", dft_text = "0.4,0.8,1.2,1.6,2.0",
              fires_text = "fast,iso834,slow,smouldering";
  double parametric_limit = 550;
  bool parametric_force = false;
  std::string parametric_layer_rate = "step"; // the thesis's study, as it ran it
};

class ScreenCommand final : public Command {
public:
  ScreenCommand(CLI::App& app, std::string& output) {
    CLI::App* screen = app.add_subcommand(
        "screen", "rank formulations (coating YAML files) by time for the steel to reach 550 C");
    screen
        ->add_option("formulations", formulations,
                     "coating YAML files (each may name its own curves)")
        ->required();
    screen->add_option("--fire", screen_fire, "fire (default iso834)");
    quantities.end_s = 14400;
    quantities.add_to(screen, true, true, true);
    screen->add_option("--limit", screen_limit, "steel temperature, C (default 550)");
    screen->add_flag(
        "--hold-last", screen_hold_last,
        "a tabulated fire that ends before --end holds its last temperature (refused otherwise)");
    add_layer_rate_option(screen, screen_layer_rate);
    screen->add_option("-o,--output", output, "CSV file (default: standard output)");
    app_ = screen;
  }

  void run(std::ostringstream& csv) override {
    quantities.check();
    run_screen(formulations, screen_fire, quantities.section_factor_per_m, quantities.dft_m(),
               screen_limit, quantities.end_s, screen_hold_last, csv,
               parse_layer_rate(screen_layer_rate));
  }

private:
  std::vector<std::string> formulations;
  std::string screen_fire = "iso834";
  FireEngineerFlags quantities;
  double screen_limit = 550;
  bool screen_hold_last = false;
  std::string screen_layer_rate = "mean";
};

class CalibrateCommand final : public Command {
public:
  CalibrateCommand(CLI::App& app, std::string& output) {
    CLI::App* calibrate = app.add_subcommand(
        "calibrate",
        "fit one named parameter on named training specimens; report the error on the rest");
    calibrate_flags.add_to(calibrate);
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
    app_ = calibrate;
  }

  void run(std::ostringstream& csv) override {
    const CoatingData coating = calibrate_flags.load();
    run_calibration(coating, calibrate_parameter, split_names(train_text), calibrate_lo,
                    calibrate_hi, read_specimens(calibrate_specimens), csv);
  }

private:
  CoatingFlags calibrate_flags;
  std::string calibrate_parameter = "viscosity_scale", train_text, calibrate_specimens;
  double calibrate_lo = 1e-2, calibrate_hi = 1e6;
};

class ReconstructCommand final : public Command {
public:
  // Its -o names a folder for the fitted data files, not the CSV.
  ReconstructCommand(CLI::App& app, const std::string& command_line) : command_line_(command_line) {
    CLI::App* reconstruct = app.add_subcommand(
        "reconstruct",
        "recover the viscosity curve (Fig. 3.5) from the thesis's own predictions: an explicit "
        "Levenberg-Marquardt fit on training tables, reported on the others");
    reconstruct_flags.add_to(reconstruct);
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
    app_ = reconstruct;
  }

  void run(std::ostringstream& csv) override {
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
    csv << "# intusph-analytic reconstruct: " << r.evaluations << " evaluations, " << r.stop_reason
        << "; rms ln(E_ours/E_thesis) on training " << r.rms_log_residual << "\n";
    print_scores(r.scores, csv);
    csv << heating_line(r.heating) << "\n";
    if (!r.converged) {
      std::fprintf(stderr, "%s", csv.str().c_str());
      throw std::runtime_error("reconstruct: the fit did not converge (" + r.stop_reason +
                               "; last rms of ln(E_ours/E_thesis) " +
                               std::to_string(r.rms_log_residual) + "); nothing was written");
    }
    if (!reconstruct_dir.empty()) {
      write_reconstruction(r, base, reconstruction, command_line_, reconstruct_dir);
      csv << "# wrote " << reconstruct_dir << "/viscosity.csv"
          << (reconstruction.fit_gas_retained ? " and tga_conversion.csv" : "") << "\n";
    }
  }

private:
  CoatingFlags reconstruct_flags;
  ReconstructionOptions reconstruction;
  std::string train_tables = "slow,iso834,cone50", validate_tables = "fast,cone65",
              reconstruct_specimens, reconstruct_dir, window_text = "150,600";
  std::string command_line_;
};

} // namespace

void add_study_commands(CLI::App& app, std::string& output, const std::string& command_line,
                        Commands& commands) {
  commands.push_back(std::make_unique<ParametricCommand>(app, output));
  commands.push_back(std::make_unique<ScreenCommand>(app, output));
  commands.push_back(std::make_unique<CalibrateCommand>(app, output));
  commands.push_back(std::make_unique<ReconstructCommand>(app, command_line));
}

} // namespace intusph::analytic::cli
