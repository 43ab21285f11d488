// intusph-analytic fire, steel, conductivity, inverse. Chapter 4: fire curves, protected steel (EN
// 1993-1-2, 4.8-4.11), the char conductivity under uniform heating (4.1-4.7, Figs 4.1-4.3) and the
// EN 13381-4 inverse (4.19).
#include "analytic/cli/command.hpp"
#include "analytic/coated_steel.hpp"
#include "analytic/expansion.hpp"
#include "analytic/specimens.hpp"
#include "analytic/studies.hpp"
#include "materials/fire_curves.hpp"
#include "materials/steel.hpp"
#include "sph/io/command_line.hpp"
#include "sph/io/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <sstream>

namespace intusph::analytic::cli {

namespace {

class FireCommand final : public Command {
public:
  FireCommand(CLI::App& app, std::string& output) {
    CLI::App* fire = app.add_subcommand("fire", "fire curve: gas temperature against time");
    fire->add_option(
        "curve", fire_name,
        "iso834 | hydrocarbon | smouldering | slow | fast | FILE.csv (header time_s or time_min, "
        "temperature_C or temperature_K)");
    add_time_option(fire, "--end", fire_end, "end time (default 7200 s)");
    add_time_option(fire, "--every", fire_every, "interval (default 60 s)");
    fire->add_flag(
        "--hold-last", fire_hold_last,
        "a tabulated fire that ends before --end holds its last temperature (refused otherwise)");
    fire->add_option("-o,--output", output, "CSV file (default: standard output)");
    app_ = fire;
  }

  void run(std::ostringstream& csv) override {
    limit_rows(fire_end, fire_every, "--end / --every");
    const materials::FireCurve curve = heating_curve(fire_name);
    curve.require_until(fire_end, fire_hold_last, "--end");
    csv << "time_s,temperature_C\n";
    for (double t = 0; t <= fire_end + 1e-9; t += fire_every)
      csv << t << "," << curve.temperature(t) << "\n";
  }

private:
  std::string fire_name = "iso834";
  double fire_end = 7200, fire_every = 60;
  bool fire_hold_last = false;
};

// A number as %g writes it (0.1, not std::to_string's 0.100000).
std::string number_text(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

class SteelCommand final : public Command {
public:
  SteelCommand(CLI::App& app, std::string& output) {
    CLI::App* steel =
        app.add_subcommand("steel", "protected steel temperature, EN 1993-1-2 (thesis 4.8-4.11)");
    steel->add_option(
        "--fire", steel_fire,
        "iso834 | hydrocarbon | smouldering | slow | fast | FILE.csv (default iso834)");
    quantities.add_to(steel, true, true, true);
    steel->add_option("--lambda", lambda, "coating conductivity, W/(m K), constant (default 0.1)")
        ->check(finite_positive());
    steel->add_option("--lambda-table", lambda_file,
                      "CSV T_C|T_K,lambda: conductivity against coating temperature");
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
    steel->add_flag(
        "--hold-last", problem.hold_last,
        "a tabulated fire that ends before --end holds its last temperature (refused otherwise)");
    steel->add_option("--limit", limit,
                      "report the time to reach this steel temperature, C (default 550)");
    steel->add_option(
        "--model", steel_model,
        "multi-layer (default) / one-layer: the coating's conductivity from its expansion "
        "(4.12-4.18; coating flags apply); en1993: the given --lambda (constant or table)");
    steel_flags.add_to(steel);
    add_layer_rate_option(steel, layer_rate);
    steel->add_option("-o,--output", output, "CSV file (default: standard output)");
    app_ = steel;
  }

  void run(std::ostringstream& csv) override {
    quantities.check();
    problem.section_factor = quantities.section_factor_per_m;
    problem.thickness = quantities.dft_m();
    problem.end = quantities.end_s;
    limit_rows(problem.end, problem.dt, "--end / --dt");
    std::vector<materials::SteelSample> history;
    if (steel_model == "one-layer" || steel_model == "multi-layer") {
      const CoatingData coating = steel_flags.load();
      Scenario sc;
      sc.fire = heating_curve(steel_fire);
      sc.section_factor = problem.section_factor;
      sc.dft = problem.thickness;
      sc.dt = problem.dt;
      sc.end = problem.end;
      sc.hold_last = problem.hold_last;
      sc.model = steel_model == "one-layer" ? CoatingModel::OneLayer : CoatingModel::MultiLayer;
      sc.layer_rate = parse_layer_rate(layer_rate);
      sc.expansion = false;
      scenario_ = run_scenario(coating, ConductivityTable::build(coating, default_rates()), sc);
      history = steel_history(scenario_);
      // The validation basis: the expansion model against the measured expansion of the
      // table closest to this fire, and that error carried into the steel (the band). It is
      // the shipped coating's; a coating file of the user's has no measured table.
      const ValidationBasis basis = expansion_validation(steel_fire);
      validation_table_ = basis.table, expansion_mape_ = basis.mape;
      band_ = time_to_limit_band(coating, default_rates(), sc, limit, expansion_mape_);
    } else if (steel_model == "en1993") {
      if (!lambda_file.empty())
        problem.conductivity = materials::Conductivity::from_csv(lambda_file);
      else if (!(lambda > 0))
        throw InputError("--lambda: expected a positive conductivity");
      else
        problem.conductivity.constant = lambda;
      history = materials::protected_steel(problem, heating_curve(steel_fire));
    } else {
      throw InputError("--model: expected en1993, one-layer or multi-layer, got '" + steel_model +
                       "'");
    }
    const double t_limit = materials::time_to_reach(history, limit);
    const auto minutes = [](double t) {
      if (!(t >= 0)) return std::string("not reached");
      char text[32];
      std::snprintf(text, sizeof text, "%.1f", t / 60.0);
      return std::string(text);
    };
    char result[640];
    if (t_limit >= 0)
      std::snprintf(result, sizeof result, "steel reaches %g C at %s min", limit,
                    minutes(t_limit).c_str());
    else
      std::snprintf(result, sizeof result, "steel stays below %g C (%.1f C at %.1f min)", limit,
                    history.back().Ts, history.back().t / 60.0);
    std::string basis;
    if (steel_model == "en1993") {
      basis = "EN 1993-1-2 with the given conductivity: no expansion model, no band";
    } else {
      char text[256];
      std::snprintf(text, sizeof text,
                    "band %s to %s min with the expansion model's %.1f %% error (MAPE against "
                    "measured, table %s)",
                    minutes(band_.low).c_str(), minutes(band_.high).c_str(), 100 * expansion_mape_,
                    validation_table_.c_str());
      basis = text;
    }
    basis += "; the steel temperatures have not been compared with measured records here";
    const std::size_t used = std::strlen(result);
    std::snprintf(result + used, sizeof result - used, " (%s)", basis.c_str());
    const std::string model =
        steel_model == "en1993"
            ? "en1993, lambda " +
                  (lambda_file.empty() ? number_text(lambda) + " W/(m K)" : lambda_file)
            : steel_model + ", layer heating rate " + layer_rate;
    csv << "# intusph-analytic steel: model " << model << ", section factor "
        << problem.section_factor << " 1/m, DFT " << quantities.dft_mm << " mm, fire " << steel_fire
        << "; " << result << "\n";
    if (scenario_.empty()) {
      csv << "time_s,gas_C,steel_C\n";
      for (const auto& s : history)
        csv << s.t << "," << s.Tg << "," << s.Ts << "\n";
    } else { // the coating the steel saw: its expansion and conductivity
      csv << "time_s,gas_C,steel_C,expansion_ratio,coating_conductivity_W_per_mK\n";
      for (const auto& s : scenario_)
        csv << s.t << "," << s.T_fire << "," << s.T_steel << "," << s.E_conduction << ","
            << s.lambda_coating << "\n";
    }
    std::fprintf(stderr, "%s\n", result);
    const auto quoted = [](const std::string& text) {
      std::string out = "\"";
      for (const char ch : text)
        out += ch == '"' || ch == '\\' ? std::string("\\") + ch : std::string(1, ch);
      return out + "\"";
    };
    std::ostringstream json;
    json.precision(10);
    json << "{\n  \"tool\": \"intusph-analytic steel\",\n  \"model\": \"" << steel_model
         << "\",\n  \"layer_rate\": "
         << (steel_model == "en1993" ? std::string("null") : "\"" + layer_rate + "\"")
         << ",\n  \"fire\": " << quoted(steel_fire)
         << ",\n  \"section_factor_per_m\": " << problem.section_factor
         << ",\n  \"dft_mm\": " << quantities.dft_mm << ",\n  \"limit_C\": " << limit
         << ",\n  \"time_to_limit_s\": ";
    if (t_limit >= 0)
      json << t_limit;
    else
      json << "null";
    if (steel_model != "en1993") {
      const auto number = [](double t) { return t >= 0 ? std::to_string(t) : std::string("null"); };
      json << ",\n  \"time_to_limit_band_s\": [" << number(band_.low) << ", " << number(band_.high)
           << "],\n  \"expansion_mape\": " << expansion_mape_ << ",\n  \"validation_table\": \""
           << validation_table_ << "\"";
    }
    json << ",\n  \"steel_validated_against_measured\": false";
    json << ",\n  \"end_s\": " << problem.end << ",\n  \"steel_at_end_C\": " << history.back().Ts
         << "\n}\n";
    summary_ = json.str();
  }

  std::string summary_json() const override { return summary_; }

private:
  FireEngineerFlags quantities;
  materials::SteelProblem problem;
  std::string steel_fire = "iso834", lambda_file;
  double lambda = 0.1, limit = 550.0;
  std::string steel_model = "multi-layer", layer_rate = "mean";
  std::string summary_, validation_table_;
  std::vector<ScenarioSample> scenario_; // the multi- or one-layer run; empty under en1993
  double expansion_mape_ = 0;
  LimitBand band_;
  CoatingFlags steel_flags;
};

class ConductivityCommand final : public Command {
public:
  ConductivityCommand(CLI::App& app, std::string& output) {
    CLI::App* conductivity = app.add_subcommand(
        "conductivity",
        "expansion and char conductivity under uniform heating rates (4.1-4.7, Fig. 4.1-4.3)");
    conductivity_flags.add_to(conductivity);
    conductivity->add_option("--rates", rates_text,
                             "heating rates, C/min (default 2,5,10,20,50,100)");
    conductivity
        ->add_option("--T-end", conductivity_T_end, "heat to this temperature, C (default 900)")
        ->check(finite_positive());
    conductivity->add_option("-o,--output", output, "CSV file (default: standard output)");
    app_ = conductivity;
  }

  void run(std::ostringstream& csv) override {
    const CoatingData coating = conductivity_flags.load();
    const ConductivityTable table =
        ConductivityTable::build(coating, parse_list(rates_text, "--rates"), conductivity_T_end);
    csv << "# intusph-analytic conductivity: uniform heating, E_max = " << table.max_expansion()
        << ", profile-free (uniform temperature)\n";
    csv << "# validation: no measured expansion under uniform heating; the expansion model's MAPE "
           "against the measured expansions of the fire tests is printed per table by "
           "intusph-analytic tables, and the char conductivity has not been compared with "
           "measured conductivities here\n";
    csv << "rate_C_per_min,temperature_C,expansion_ratio,apparent_W_per_mK,effective_W_per_mK\n";
    for (const auto& r : table.rows())
      csv << r.rate << "," << r.T << "," << r.E << "," << r.apparent << "," << r.effective << "\n";
    for (double rate : table.rates()) {
      double E_end = 1;
      for (const auto& r : table.rows())
        if (r.rate == rate) E_end = std::max(E_end, r.E);
      std::fprintf(stderr, "%g C/min: largest expansion ratio %.1f\n", rate, E_end);
    }
  }

private:
  CoatingFlags conductivity_flags;
  std::string rates_text = "2,5,10,20,50,100";
  double conductivity_T_end = 900.0;
};

class InverseCommand final : public Command {
public:
  InverseCommand(CLI::App& app, std::string& output) {
    CLI::App* inverse = app.add_subcommand(
        "inverse", "EN 13381-4 effective conductivity from a steel history (4.19)");
    inverse->add_option("history", inverse_file, "CSV time_s,gas_C,steel_C (e.g. from steel)")
        ->required();
    quantities.add_to(inverse, true, true, false);
    inverse
        ->add_option("--coating-density", inverse_rho,
                     "kg/m^3, for phi (default 0: heat capacity neglected)")
        ->check(finite_non_negative());
    inverse->add_option("--coating-specific-heat", inverse_cp, "J/(kg K), for phi (default 0)")
        ->check(finite_non_negative());
    inverse->add_option("-o,--output", output, "CSV file (default: standard output)");
    app_ = inverse;
  }

  void run(std::ostringstream& csv) override {
    quantities.check();
    const double inverse_sf = quantities.section_factor_per_m, inverse_dft = quantities.dft_m();
    const auto rows = read_history(inverse_file);
    const auto lambda = en13381_inverse(rows[0], rows[1], rows[2], inverse_sf, inverse_dft,
                                        inverse_rho, inverse_cp);
    csv << "# intusph-analytic inverse: EN 13381-4 (4.19), Ap/V " << inverse_sf << " 1/m, DFT "
        << quantities.dft_mm << " mm\n";
    csv << "time_s,mean_C,steel_C,lambda_W_per_mK\n";
    for (const auto& r : lambda)
      csv << r.t << "," << r.T_mean << "," << r.T_steel << "," << r.lambda << "\n";
  }

private:
  std::string inverse_file;
  FireEngineerFlags quantities;
  double inverse_rho = 0, inverse_cp = 0;
};

} // namespace

void add_fire_steel_commands(CLI::App& app, std::string& output, const std::string&,
                             Commands& commands) {
  commands.push_back(std::make_unique<FireCommand>(app, output));
  commands.push_back(std::make_unique<SteelCommand>(app, output));
  commands.push_back(std::make_unique<ConductivityCommand>(app, output));
  commands.push_back(std::make_unique<InverseCommand>(app, output));
}

} // namespace intusph::analytic::cli
