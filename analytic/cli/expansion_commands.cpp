// intusph-analytic expansion, tables, insensitivity. Chapter 3: the expansion history of one
// scenario, Tables 3.1-3.5 and the insensitivity to nucleation sites (Figs 3.8-3.9).
#include "analytic/cli/command.hpp"
#include "analytic/expansion.hpp"
#include "analytic/specimens.hpp"
#include "analytic/studies.hpp"
#include "materials/fire_curves.hpp"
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

class ExpansionCommand final : public Command {
public:
  ExpansionCommand(CLI::App& app, std::string& output) {
    CLI::App* expansion = app.add_subcommand(
        "expansion",
        "coating expansion history (Chapter 3): a specimen, a fire, the cone, or a heating rate");
    expansion_flags.add_to(expansion);
    expansion->add_option("--specimen", specimen_id,
                          "a specimen of Tables 3.1-3.5 (e.g. B08ISO, C12L1)");
    expansion->add_option("--fire", expansion_fire,
                          "furnace: slow | iso834 | fast | hydrocarbon | smouldering | FILE.csv");
    expansion->add_option("--cone", cone_flux, "cone calorimeter heat flux, kW/m^2 (3.6)")
        ->check(finite_non_negative());
    expansion
        ->add_option("--heating-rate", heating_rate,
                     "uniform heating at this rate, C/min (Fig. 4.1)")
        ->check(finite_non_negative());
    expansion->add_option("--steel", steel_mm, "steel plate thickness, mm (default 10)")
        ->check(finite_positive());
    quantities.section_factor_per_m = 0; // 0: from the plate (--steel)
    quantities.add_to(expansion, true, true, false);
    expansion->add_option("--model", expansion_model,
                          "coating heat transfer: one-layer | multi-layer (default)");
    expansion
        ->add_option("--steel-history", steel_history,
                     "measured steel temperatures, CSV time_s|time_min,steel_C|steel_K, in place "
                     "of the steel "
                     "model (as the thesis's Chapter 3; the surface is then the fire's "
                     "temperature, or 3.6 with the steel's measured heat under the cone)")
        ->check(CLI::ExistingFile);
    add_layer_rate_option(expansion, expansion_layer_rate);
    add_time_option(expansion, "--end", expansion_end,
                    "end time (default 7200 s furnace, 3600 s cone, or the steel record's end)");
    expansion->add_flag(
        "--hold-last", expansion_hold_last,
        "a tabulated fire that ends before --end holds its last temperature (refused otherwise)");
    expansion
        ->add_option("--T-end", expansion_T_end,
                     "--heating-rate: heat to this temperature, C (default 900)")
        ->check(finite_positive());
    expansion->add_option("--specimens", specimens_file,
                          "specimen table CSV (default analytic/data/specimens.csv)");
    expansion
        ->add_option("--dimension", cell_dimension,
                     "--heating-rate: cells as spheres (3, default) or as cylinders per unit "
                     "depth (2: the 2-D SPH coating's analogue, docs/coating-expansion.md)")
        ->check(CLI::IsMember({2, 3}));
    expansion
        ->add_option("--nucleation-density", nucleation_density,
                     "--heating-rate: nucleation sites per m^3 (per m^2 with --dimension 2), in "
                     "place of coating.yaml's sites_in_plane per layer")
        ->check(finite_positive());
    expansion
        ->add_option("--R0", nucleus_radius,
                     "--heating-rate: nucleus radius, m, in place of initial_radius_fraction S0")
        ->check(finite_positive());
    expansion->add_option("-o,--output", output, "CSV file (default: standard output)");
    app_ = expansion;
  }

  void run(std::ostringstream& csv) override {
    CoatingData coating = expansion_flags.load();
    const bool cell_geometry = cell_dimension != 3 || nucleation_density > 0 || nucleus_radius > 0;
    if (cell_geometry && !(heating_rate > 0))
      throw InputError("--dimension, --nucleation-density and --R0 go with --heating-rate");
    coating.dimension = cell_dimension;
    coating.nucleation_density = nucleation_density;
    coating.initial_radius = nucleus_radius;
    const int modes =
        (!specimen_id.empty()) + (!expansion_fire.empty()) + (cone_flux > 0) + (heating_rate > 0);
    if (modes != 1)
      throw InputError("expansion: give exactly one of --specimen, --fire, --cone, --heating-rate");
    if (heating_rate > 0 && !steel_history.empty())
      throw InputError("--steel-history: not with --heating-rate (uniform heating has no steel)");
    if (heating_rate > 0) {
      const auto rows = uniform_heating(coating, heating_rate, expansion_T_end, 10.0);
      csv << "# intusph-analytic expansion: uniform heating " << heating_rate << " C/min";
      if (cell_geometry) {
        const Expansion cell = uniform_heating_cell(coating);
        csv << ", " << cell_dimension << "-D cells, S0 " << cell.initial_shell_radius() << " m, R0 "
            << cell.initial_radius() << " m, shell factor "
            << (coating.shell_factor == ShellFactor::Printed ? "printed" : "reciprocal");
      }
      csv << "\n";
      csv << "temperature_C,time_s,expansion_ratio\n";
      for (const auto& r : rows)
        csv << r.T << "," << (r.T - 20.0) / heating_rate * 60.0 << "," << r.E << "\n";
      std::fprintf(stderr, "expansion ratio %.2f at %g C\n", rows.back().E, rows.back().T);
    } else {
      Scenario sc;
      std::string label, heating; // heating: the table the validation basis comes from
      if (!specimen_id.empty()) {
        const Specimen sp = find_specimen(read_specimens(specimens_file), specimen_id);
        sc = specimen_scenario(sp);
        char text[200];
        std::snprintf(text, sizeof text, "specimen %s (%s, measured E %g)", sp.id.c_str(),
                      sp.heating.c_str(), sp.measured_E);
        label = text;
        heating = sp.heating;
      } else {
        quantities.check();
        sc.dft = quantities.dft_m();
        sc.steel_thickness = steel_mm * 1e-3;
        sc.section_factor = quantities.section_factor_per_m;
        if (cone_flux > 0) {
          sc.cone_flux = cone_flux * 1e3;
          heating = cone_flux < 57.5 ? "cone50" : "cone65";
          sc.end = 3600;
          char text[80];
          std::snprintf(text, sizeof text, "cone %g kW/m^2", cone_flux);
          label = text;
        } else {
          sc.fire = heating_curve(expansion_fire);
          heating = expansion_fire;
          label = "fire " + expansion_fire;
        }
      }
      if (expansion_model != "one-layer" && expansion_model != "multi-layer")
        throw InputError("--model: expected one-layer or multi-layer, got '" + expansion_model +
                         "'");
      sc.model = expansion_model == "one-layer" ? CoatingModel::OneLayer : CoatingModel::MultiLayer;
      sc.layer_rate = parse_layer_rate(expansion_layer_rate);
      if (!steel_history.empty()) {
        sc.steel_record = read_steel_record(steel_history);
        sc.end = sc.steel_record->x.back();
        label += ", measured steel " + steel_history;
      }
      if (expansion_end > 0) sc.end = expansion_end;
      sc.hold_last = expansion_hold_last;
      const ConductivityTable table = ConductivityTable::build(coating, default_rates());
      const auto history = run_scenario(coating, table, sc);
      // What the prediction can claim (the shipped coating's model against measured).
      const ValidationBasis basis = expansion_validation(heating);
      char validation[200];
      std::snprintf(validation, sizeof validation,
                    "validation: the expansion model's MAPE against the measured expansions of "
                    "table %s is %.1f %% (intusph-analytic tables)",
                    basis.table.c_str(), 100 * basis.mape);
      char geometry[96];
      std::snprintf(geometry, sizeof geometry, ", DFT %.4g mm, Ap/V %.4g 1/m", sc.dft * 1e3,
                    sc.section());
      csv << "# intusph-analytic expansion: " << label << geometry << ", profile "
          << to_string(coating.profile) << ", " << expansion_model << ", layer heating rate "
          << expansion_layer_rate << "\n# " << validation << "\n";
      csv << "time_s,fire_C,surface_C,steel_C,expansion_ratio,thickness_mm,lambda_eff_W_per_mK\n";
      double E_max = 1;
      for (const auto& r : history) {
        csv << r.t << "," << r.T_fire << "," << r.T_surface << "," << r.T_steel << "," << r.E << ","
            << r.E * sc.dft * 1e3 << "," << r.lambda_coating << "\n";
        E_max = std::max(E_max, r.E);
      }
      std::fprintf(stderr, "largest expansion ratio %.2f (%.1f mm); steel %.0f C at %.0f min\n",
                   E_max, E_max * sc.dft * 1e3, history.back().T_steel, history.back().t / 60);
      std::fprintf(stderr, "%s\n", validation);
    }
  }

private:
  CoatingFlags expansion_flags;
  std::string specimen_id, expansion_fire, specimens_file, steel_history,
      expansion_model = "multi-layer",
      expansion_layer_rate = "step"; // Chapter 3's tables, as the thesis ran them
  FireEngineerFlags quantities;
  double heating_rate = 0, cone_flux = 0, steel_mm = 10, expansion_end = 0, expansion_T_end = 900;
  bool expansion_hold_last = false;
  int cell_dimension = 3;
  double nucleation_density = 0, nucleus_radius = 0;
};

class TablesCommand final : public Command {
public:
  TablesCommand(CLI::App& app, std::string& output) {
    CLI::App* tables = app.add_subcommand(
        "tables",
        "Tables 3.1-3.5: measured, Zhang et al., the thesis and ours, with MAPE per table");
    tables_flags.add_to(tables);
    tables->add_option("--specimens", tables_specimens,
                       "specimen table CSV (default analytic/data/specimens.csv)");
    tables->add_option("-o,--output", output, "CSV file (default: standard output)");
    app_ = tables;
  }

  void run(std::ostringstream& csv) override {
    const CoatingData coating = tables_flags.load();
    const auto rows = expansion_table(coating, read_specimens(tables_specimens));
    csv << "# intusph-analytic tables: final expansion ratios, Tables 3.1-3.5 (ours: largest E "
           "of the run,"
           " multi-layer, profile "
        << to_string(coating.profile) << ")\n";
    csv << "id,heating,steel_mm,dft_mm,measured_E,zhang_E,thesis_E,ours_E,steel\n";
    int measured_steel = 0;
    for (const auto& r : rows) {
      csv << r.specimen.id << "," << r.specimen.heating << "," << r.specimen.steel_mm << ","
          << r.specimen.dft_mm << "," << r.specimen.measured_E << "," << r.specimen.zhang_E << ","
          << r.specimen.thesis_E << "," << r.ours << ","
          << (r.specimen.steel_record ? "measured" : "model") << "\n";
      measured_steel += r.specimen.steel_record ? 1 : 0;
    }
    std::fprintf(stderr, "mean absolute percentage errors: Zhang, thesis and ours against "
                         "measured; ours against the thesis's column\n");
    std::fprintf(stderr, "%-8s %9s %9s %9s %14s\n", "table", "Zhang", "thesis", "ours",
                 "ours v thesis");
    for (const char* h : {"slow", "iso834", "fast", "cone50", "cone65"}) {
      std::vector<TableRow> part;
      for (const auto& r : rows)
        if (r.specimen.heating == h) part.push_back(r);
      if (part.empty()) continue;
      std::fprintf(stderr, "%-8s %8.1f%% %8.1f%% %8.1f%% %13.1f%%\n", h,
                   mape(part, [](const TableRow& r) { return r.specimen.zhang_E; }),
                   mape(part, [](const TableRow& r) { return r.specimen.thesis_E; }),
                   mape(part, [](const TableRow& r) { return r.ours; }),
                   mape(
                       part, [](const TableRow& r) { return r.ours; },
                       [](const TableRow& r) { return r.specimen.thesis_E; }));
    }
    std::fprintf(stderr,
                 "steel: %d of %zu specimens on measured records (steel_history), the rest on "
                 "the steel model; the thesis used the measured steel of every test\n",
                 measured_steel, rows.size());
  }

private:
  CoatingFlags tables_flags;
  std::string tables_specimens;
};

class InsensitivityCommand final : public Command {
public:
  InsensitivityCommand(CLI::App& app, std::string& output) {
    CLI::App* insensitivity = app.add_subcommand(
        "insensitivity", "expansion against the number of nucleation sites (Figures 3.8-3.9)");
    insensitivity_flags.add_to(insensitivity);
    insensitivity->add_option("--specimen", insensitivity_specimen,
                              "specimen (default C12L1, as Fig. 3.3)");
    insensitivity->add_option("--bubbles", bubbles_text,
                              "total bubble counts (default 36,360,3600,18000,36000,144000)");
    insensitivity->add_option("-o,--output", output, "CSV file (default: standard output)");
    app_ = insensitivity;
  }

  void run(std::ostringstream& csv) override {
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
  }

private:
  CoatingFlags insensitivity_flags;
  std::string insensitivity_specimen = "C12L1", bubbles_text = "36,360,3600,18000,36000,144000";
};

} // namespace

void add_expansion_commands(CLI::App& app, std::string& output, const std::string&,
                            Commands& commands) {
  commands.push_back(std::make_unique<ExpansionCommand>(app, output));
  commands.push_back(std::make_unique<TablesCommand>(app, output));
  commands.push_back(std::make_unique<InsensitivityCommand>(app, output));
}

} // namespace intusph::analytic::cli
