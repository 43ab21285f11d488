// The Chapter 3-4 model of intusph-analytic: the layer expansion against the Amon & Denson
// cell of bubble_growth (an independent integrator), 3.1-3.5 at fixed volume, the char
// conductivity limits of 4.1, the thesis's qualitative findings (heating rate, nucleation
// sites, one- against multi-layer, the ISO-extracted conductivity in other fires), the
// transcription of Tables 3.1-3.5, calibration, the screener, and bad input.
#include "analytic/bubble_growth.hpp"
#include "analytic/coated_steel.hpp"
#include "analytic/coating.hpp"
#include "analytic/expansion.hpp"
#include "analytic/reconstruct.hpp"
#include "analytic/specimens.hpp"
#include "analytic/studies.hpp"
#include "sph/io/error.hpp"
#include "test_support.hpp"

#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <sstream>
#include <vector>

using namespace intusph;
using namespace intusph::analytic;
using namespace intusph::materials;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::StartsWith;

namespace {
XyTable constant(double value) {
  XyTable t;
  t.x = {0.0, 2000.0};
  t.y = {value, value};
  return t;
}

CoatingData defaults() {
  return CoatingData::load("", "", "", "");
}

// The physical reconstruction the fitted defaults replaced (analytic/data/*_physical.csv):
// a poor starting point, for tests of the fitting machinery.
CoatingData physical() {
  return CoatingData::load("", default_data_dir() + "/tga_conversion_physical.csv",
                           default_data_dir() + "/viscosity_physical.csv", "");
}

double largest(const std::vector<ScenarioSample>& h) {
  double E = 1;
  for (const auto& r : h)
    E = std::max(E, r.E);
  return E;
}
} // namespace

TEST_CASE("The time to 550 C as a band: it brackets the point value and widens with the "
          "expansion model's error",
          "[analytic][steel][band]") {
  const CoatingData coating = CoatingData::load("", "", "", "");
  Scenario s;
  s.fire = materials::FireCurve::named("iso834");
  s.section_factor = 200;
  s.dft = 1e-3;
  s.expansion = false;
  const LimitBand none = time_to_limit_band(coating, default_rates(), s, 550, 0.0);
  const LimitBand narrow = time_to_limit_band(coating, default_rates(), s, 550, 0.2);
  const LimitBand wide = time_to_limit_band(coating, default_rates(), s, 550, 0.4);
  UNSCOPED_INFO("point " << narrow.point / 60 << " min; 20 %: " << narrow.low / 60 << "-"
                         << narrow.high / 60 << "; 40 %: " << wide.low / 60 << "-"
                         << wide.high / 60);
  REQUIRE(narrow.point > 0);
  CHECK(none.low == none.point);
  CHECK(none.high == none.point);
  CHECK(narrow.low < narrow.point);
  CHECK(narrow.point < narrow.high);
  CHECK(wide.low < narrow.low);
  CHECK(wide.high > narrow.high);
  CHECK(wide.point == narrow.point);
  CHECK_THROWS_AS(time_to_limit_band(coating, default_rates(), s, 550, 1.0), InputError);
}

TEST_CASE("The multi-layer steel with the mean layer heating rate does not depend on the time "
          "step; the thesis's step rate (4.14) does",
          "[analytic][steel][layer-rate]") {
  const CoatingData coating = CoatingData::load("", "", "", "");
  const ConductivityTable table = ConductivityTable::build(coating, default_rates());
  const auto time_to_550 = [&](LayerRate rate, double dt) {
    Scenario s;
    s.fire = materials::FireCurve::named("iso834");
    s.section_factor = 200;
    s.dft = 1e-3;
    s.expansion = false;
    s.layer_rate = rate;
    s.dt = dt;
    s.end = 3600;
    return materials::time_to_reach(steel_history(run_scenario(coating, table, s)), 550) / 60;
  };
  const double mean_10 = time_to_550(LayerRate::Mean, 10), mean_1 = time_to_550(LayerRate::Mean, 1);
  const double step_10 = time_to_550(LayerRate::Step, 10), step_1 = time_to_550(LayerRate::Step, 1);
  UNSCOPED_INFO("time to 550 C: mean " << mean_10 << " / " << mean_1 << " min at 10 / 1 s; step "
                                       << step_10 << " / " << step_1 << " min");
  // Converged in the step to 0.1 min (0.3 %); the step rate moved by 8 min (40.7 / 48.6).
  CHECK(mean_10 == Catch::Approx(mean_1).margin(0.1));
  CHECK(std::abs(step_10 - step_1) > 5.0);
  // And smooth: the coating's conductivity changes by at most 5 % between 10 s steps once
  // the char has formed (the step rate flickered by 2x).
  Scenario s;
  s.fire = materials::FireCurve::named("iso834");
  s.section_factor = 200;
  s.dft = 1e-3;
  s.expansion = false;
  s.layer_rate = LayerRate::Mean;
  s.end = 3600;
  const auto history = run_scenario(coating, table, s);
  double worst = 0;
  for (std::size_t k = 1; k < history.size(); ++k)
    if (history[k].t > 900)
      worst =
          std::max(worst, std::abs(history[k].lambda_coating / history[k - 1].lambda_coating - 1));
  UNSCOPED_INFO("largest step-to-step change of the conductivity after 15 min: " << worst);
  CHECK(worst < 0.05);
  CHECK(parse_layer_rate("mean") == LayerRate::Mean);
  CHECK_THROWS_AS(parse_layer_rate("instant"), InputError);
}

TEST_CASE("Layer expansion at fixed temperature is the closed Amon & Denson cell",
          "[analytic][expansion][quick]") {
  CoatingData c = defaults();
  c.conversion = constant(2e-4); // converted at t = 0, so the nucleus starts pressurised
  c.viscosity = constant(2e6);
  c.surface_tension = constant(0.02);
  c.layers = 1;
  c.initial_radius_fraction = 0.5; // a bubble filling 1/8 of its cell: E of order 1.3
  const double dft = 1e-3, T = 300.0, end = 60.0;
  auto run = [&](double substep) {
    Expansion e(c, dft, T);
    const double Pg0 = e.gas_pressure(0);
    for (int k = 0; k < 40; ++k)
      e.advance(end / 40, {T}, substep);
    return std::make_pair(e.layer_ratio(0), Pg0);
  };
  const auto [E_fine, Pg0] = run(0.05);
  const double E_coarse = run(0.1).first;
  Expansion probe(c, dft, T);
  BubbleParameters b;
  b.R0 = c.initial_radius_fraction * probe.initial_shell_radius();
  b.Pg0 = Pg0;
  b.Pa = c.ambient_pressure;
  b.eta = 2e6;
  b.sigma = 0.02;
  b.closure = GasClosure::Closed; // isothermal, fixed gas mass: Pg R^3 constant
  b.cell_density = 3.0 / (4.0 * M_PI * std::pow(probe.initial_shell_radius(), 3));
  const double E_ref =
      integrate_bubble(b, end, end, Integrator::Adaptive, 1e-6, 1e-12).samples.back().expansion;
  UNSCOPED_INFO("E " << E_fine << " (substep 0.05 s), " << E_coarse << " (0.1 s), Dormand-Prince "
                     << E_ref << "; Pg0 " << Pg0 << " Pa");
  REQUIRE(E_ref > 1.05); // the bubble really grows
  CHECK(std::abs(E_fine / E_ref - 1) < 2e-3);
  // Backward Euler is first order: halving the sub-step halves the error.
  const double ratio = (E_coarse - E_ref) / (E_fine - E_ref);
  CHECK(ratio > 1.7);
  CHECK(ratio < 2.3);
}

TEST_CASE("3.1-3.5: converted mass raises the pressure of a bubble held at its volume",
          "[analytic][expansion][quick]") {
  CoatingData c = defaults();
  c.conversion = constant(0.01);
  c.viscosity = constant(1e30); // no growth
  c.surface_tension = constant(0.0);
  c.layers = 1;
  const double T = 300.0, dft = 1e-3;
  Expansion e(c, dft, T);
  // 3.5: Pg = Pa (V + dV) / V, dV = dm / rho_g, rho_g = Pa M / (Rg T), dm = f rho V_melt.
  const double S0 = e.initial_shell_radius(), R0 = c.initial_radius_fraction * S0;
  const double V = 4.0 / 3.0 * M_PI * R0 * R0 * R0,
               V_melt = 4.0 / 3.0 * M_PI * (S0 * S0 * S0 - R0 * R0 * R0);
  const double rho_g = c.ambient_pressure * c.gas_molar_mass / (8.314462618 * (T + 273.15));
  const double dV = 0.01 * c.density * V_melt / rho_g;
  CHECK(e.gas_pressure(0) == Catch::Approx(c.ambient_pressure * (V + dV) / V).epsilon(1e-12));
  e.advance(60.0, {T});
  CHECK(e.layer_ratio(0) == Catch::Approx(1.0).margin(1e-9));
}

TEST_CASE("Char conductivity 4.1-4.7: solid at E = 1, gas in the fully porous limit",
          "[analytic][conductivity][quick]") {
  CharModel m;
  const auto solid = char_conductivity(m, 1.0, 40.0, 300.0);
  CHECK(solid.apparent == Catch::Approx(m.solid_conductivity).epsilon(1e-12));
  CHECK(solid.effective == Catch::Approx(m.solid_conductivity).epsilon(1e-12));
  const double T = 600.0 + 273.15, E = 1e9;
  const double gas = 4.815e-4 * std::pow(T, 0.717) +
                     2.0 / 3.0 * 4.0 * m.bubble_diameter * 1.0 * 5.670374419e-8 * T * T * T;
  const auto porous = char_conductivity(m, E, E, 600.0);
  CHECK(porous.apparent == Catch::Approx(gas).epsilon(1e-6));
  CHECK(porous.effective == Catch::Approx(gas / E).epsilon(1e-6));
}

TEST_CASE("Thesis finding: the expansion ratio falls as the heating rate rises (Fig. 4.1)",
          "[analytic][expansion][quick]") {
  const CoatingData c = defaults();
  double previous = 1e300;
  for (double rate : {2.0, 10.0, 50.0, 100.0}) {
    double E = 1;
    for (const auto& row : uniform_heating(c, rate))
      E = std::max(E, row.E);
    UNSCOPED_INFO(rate << " C/min: E " << E);
    CHECK(E < previous);
    previous = E;
  }
}

// Why Fig. 4.1 cannot be met by the tables' model (docs/fire-engineer.md): with 2.11 as printed the
// growth is slowed by (S^3 - R^3)/S^3 = 1/E, so while the gas pressure is well above ambient
// dV_b/dt = 3 V_melt Pg / (4 eta) with Pg = n Rg T / V_b, i.e. d(V_b^2)/dt = (3/2) V_melt n Rg T
// / eta, and at a heating rate r the time at each temperature is 1/r: E ~ r^(-1/2).
TEST_CASE("The printed cell below gas saturation expands as heating rate^(-1/2)",
          "[analytic][expansion][quick]") {
  CoatingData c = defaults();
  c.viscosity = constant(1e9); // high enough that no rate reaches the gas-limited size
  auto final_E = [&](double rate) { return uniform_heating(c, rate).back().E; };
  const double E2 = final_E(2), E20 = final_E(20), E100 = final_E(100);
  UNSCOPED_INFO("E " << E2 << " / " << E20 << " / " << E100 << " at 2 / 20 / 100 C/min");
  CHECK(E2 / E20 == Catch::Approx(std::sqrt(10.0)).epsilon(0.03));
  CHECK(E20 / E100 == Catch::Approx(std::sqrt(5.0)).epsilon(0.03));
  // The shipped default is in this regime between 20 and 100 C/min (docs/fire-engineer.md:
  // Fig. 4.1).
  const HeatingCheck shipped = heating_check(defaults());
  CHECK(shipped.E20 / shipped.E100 == Catch::Approx(std::sqrt(5.0)).epsilon(0.05));
  CHECK_THAT(heating_line(shipped), ContainsSubstring("at 2 / 20 / 100 C/min; 100 C/min below 8"));
}

TEST_CASE("Thesis finding: expansion does not depend on the number of nucleation sites beyond "
          "a few thousand (Figs. 3.8-3.9)",
          "[analytic][expansion]") {
  const CoatingData base = defaults();
  const ConductivityTable table = ConductivityTable::build(base, default_rates());
  const Specimen sp = find_specimen(read_specimens(), "C12L1");
  auto history = [&](double bubbles) {
    CoatingData c = base;
    c.layers = std::max(1, static_cast<int>(std::lround(std::cbrt(bubbles / 36.0))));
    c.sites_in_plane = bubbles / c.layers;
    return run_scenario(c, table, specimen_scenario(sp));
  };
  const auto reference = history(36000);
  for (double n : {18000.0, 144000.0}) {
    const auto h = history(n);
    for (std::size_t k : {h.size() / 4, h.size() / 2, h.size() - 1}) {
      UNSCOPED_INFO(n << " bubbles, t = " << h[k].t << " s: E " << h[k].E << " against "
                      << reference[k].E);
      // 5 %: 8, 10 and 16 layers sample the temperature through the coating differently.
      CHECK(std::abs(h[k].E / reference[k].E - 1) < 0.05);
    }
  }
  // A few dozen bubbles (one layer) do not resolve the temperature through the coating.
  CHECK(std::abs(largest(history(36)) / largest(reference) - 1) > 0.1);
}

TEST_CASE("Thesis findings of Chapter 4: one- and multi-layer part in the fast fire, and the ISO "
          "conductivity is unsafe in the fast fire and safe in slow and smouldering fires",
          "[analytic][steel]") {
  // The one- against multi-layer finding holds with the physical reconstruction of the
  // curves; with the fitted default it does not (docs/fire-engineer.md, Chapter 4: a miss, 0.4 C
  // fast against 9.9 C slow). The ISO-conductivity finding holds with both (checked below).
  const CoatingData c = physical();
  const ConductivityTable table = ConductivityTable::build(c, default_rates());
  auto steel_end = [&](const std::string& fire, CoatingModel model) {
    Scenario s;
    s.fire = heating_curve(fire);
    s.section_factor = 200;
    s.dft = 0.8e-3;
    s.model = model;
    s.expansion = false;
    return run_scenario(c, table, s).back().T_steel;
  };
  const double fast = std::abs(steel_end("fast", CoatingModel::MultiLayer) -
                               steel_end("fast", CoatingModel::OneLayer));
  const double slow = std::abs(steel_end("slow", CoatingModel::MultiLayer) -
                               steel_end("slow", CoatingModel::OneLayer));
  UNSCOPED_INFO("multi- against one-layer steel at 120 min: fast " << fast << " C, slow " << slow
                                                                   << " C");
  CHECK(fast > slow);

  for (const CoatingData& coating : {c, defaults()}) {
    const auto rows = parametric_study(coating, {333, 50}, {0.4, 2.0},
                                       {"fast", "iso834", "slow", "smouldering"}, 550);
    REQUIRE(rows.size() == 16);
    for (const auto& r : rows) {
      INFO(r.section_factor << " 1/m, " << r.dft_mm << " mm, " << r.fire << ": multi-layer "
                            << r.T60_multilayer << " C, ISO conductivity " << r.T60_iso_lambda
                            << " C");
      if (r.fire == "iso834")
        CHECK(r.T60_iso_lambda == Catch::Approx(r.T60_multilayer).margin(1e-6));
      else if (r.fire == "fast")
        CHECK(r.T60_iso_lambda < r.T60_multilayer);
      else
        CHECK(r.T60_iso_lambda > r.T60_multilayer);
    }
  }
}

TEST_CASE("Tables 3.1-3.5 as transcribed give the thesis's and Zhang's MAPE",
          "[analytic][tables][quick]") {
  const auto specimens = read_specimens();
  REQUIRE(specimens.size() == 45);
  const std::vector<std::tuple<std::string, double, double>> expected = {{"slow", 9.7, 25.2},
                                                                         {"iso834", 16.6, 11.7},
                                                                         {"fast", 13.2, 14.7},
                                                                         {"cone50", 5.6, 18.1},
                                                                         {"cone65", 29.3, 7.6}};
  for (const auto& [heating, thesis, zhang] : expected) {
    std::vector<TableRow> part;
    for (const auto& s : specimens)
      if (s.heating == heating) part.push_back({s, s.thesis_E});
    REQUIRE(part.size() == 9);
    CHECK(std::round(10 * mape(part, [](const TableRow& r) { return r.specimen.thesis_E; })) ==
          std::round(10 * thesis));
    CHECK(std::round(10 * mape(part, [](const TableRow& r) { return r.specimen.zhang_E; })) ==
          std::round(10 * zhang));
  }
  CHECK_THROWS_WITH(find_specimen(specimens, "Z99ISO"),
                    ContainsSubstring("unknown specimen id 'Z99ISO'"));
}

TEST_CASE("Calibration fits on the training specimens and reports the others",
          "[analytic][calibrate]") {
  const CoatingData c = physical();
  const auto all = read_specimens();
  const std::vector<Specimen> train = {find_specimen(all, "B08ISO"), find_specimen(all, "B08L1")};
  const std::vector<Specimen> validate = {find_specimen(all, "C12ISO")};
  const Calibration cal = calibrate_parameter(c, "viscosity_scale", train, validate, 1e-2, 1e6);
  const double before = mape(expansion_table(c, train), [](const TableRow& r) { return r.ours; });
  UNSCOPED_INFO("viscosity scale " << cal.value << ": training MAPE " << before << " -> "
                                   << cal.train_mape << " %, validation " << cal.validate_mape
                                   << " %");
  CHECK(cal.value >= 1e-2);
  CHECK(cal.value <= 1e6);
  CHECK(cal.train_mape < 0.5 * before);
  CHECK(cal.validate_mape > 0);
  CHECK_THROWS_WITH(calibrate_parameter(c, "density", train, validate, 1e-2, 1e6),
                    ContainsSubstring("--parameter"));
}

TEST_CASE("The screener ranks formulations by time to 550 C", "[analytic][screen][quick]") {
  const auto dir = test_support::temp_dir("screen");
  const std::string data = default_data_dir();
  test_support::write_file(dir / "thin.yaml",
                           "name: thin_melt\nviscosity: " + data + "/viscosity.csv\n");
  test_support::write_file(dir / "stiff.yaml", "name: stiff_melt\nviscosity_scale: 1.0e5\n");
  std::ostringstream csv;
  run_screen({(dir / "stiff.yaml").string(), (dir / "thin.yaml").string()}, "iso834", 333, 0.4e-3,
             550, 14400, false, csv);
  const std::string text = csv.str();
  INFO(text);
  // The thin melt expands far more, insulates better and ranks first.
  CHECK_THAT(text, ContainsSubstring("\n1,thin_melt,"));
  CHECK_THAT(text, ContainsSubstring("\n2,stiff_melt,"));
  // Each time with its band, and whether the next one's band overlaps it.
  CHECK_THAT(text, ContainsSubstring("rank,name,file,time_to_limit_min,band_low_min,band_high_min,"
                                     "overlaps_next,largest_expansion_ratio\n"));
  CHECK_THAT(text, ContainsSubstring("MAPE against measured on table iso834"));
  std::istringstream rows(text);
  int checked = 0;
  for (std::string line; std::getline(rows, line);) {
    if (line.empty() || line[0] == '#' || line.rfind("rank", 0) == 0) continue;
    std::vector<std::string> cells;
    std::istringstream split(line);
    for (std::string cell; std::getline(split, cell, ',');)
      cells.push_back(cell);
    REQUIRE(cells.size() == 8);
    const double t = std::stod(cells[3]), lo = std::stod(cells[4]), hi = std::stod(cells[5]);
    CHECK(lo <= t);
    CHECK(t <= hi);
    ++checked;
  }
  CHECK(checked == 2);
  // Two coatings a viscosity factor of 1.3 apart: their bands overlap, and the screen says so.
  test_support::write_file(dir / "shipped.yaml", "name: shipped\n");
  test_support::write_file(dir / "bit_stiffer.yaml", "name: bit_stiffer\nviscosity_scale: 1.3\n");
  std::ostringstream close;
  run_screen({(dir / "shipped.yaml").string(), (dir / "bit_stiffer.yaml").string()}, "iso834", 200,
             1e-3, 550, 14400, false, close);
  INFO(close.str());
  CHECK_THAT(close.str(), ContainsSubstring("\n1,shipped,"));
  CHECK_THAT(close.str(), ContainsSubstring(",yes,"));
}

TEST_CASE("Analytic data bad input names file, row and column", "[analytic][bad-input][quick]") {
  const auto dir = test_support::temp_dir("analytic-data-bad");
  test_support::write_file(dir / "tga.csv", "temperature_C,fraction_converted\n20,0\n300,1.2\n");
  CHECK_THROWS_WITH(CoatingData::load("", (dir / "tga.csv").string(), "", ""),
                    ContainsSubstring("tga.csv:3: column 2 (fraction_converted)"));
  test_support::write_file(dir / "eta.csv", "temperature_C,viscosity_Pa_s\n20,1e5\n300,-5\n");
  CHECK_THROWS_WITH(CoatingData::load("", "", (dir / "eta.csv").string(), ""),
                    ContainsSubstring("eta.csv:3: column 2 (viscosity_Pa_s"));
  test_support::write_file(dir / "tga2.csv",
                           "temperature_C,fraction_converted\n20,0\n300,0.2\n250,0.3\n");
  CHECK_THROWS_WITH(
      CoatingData::load("", (dir / "tga2.csv").string(), "", ""),
      ContainsSubstring("tga2.csv:4: column 1 (temperature_C): values must increase"));
  test_support::write_file(dir / "coat.yaml", "density: -3\n");
  CHECK_THROWS_WITH(CoatingData::load((dir / "coat.yaml").string(), "", "", ""),
                    ContainsSubstring("density"));
  const std::string exe = INTUSPH_ANALYTIC_EXE;
  const auto zero = test_support::run(exe + " expansion --fire iso834 --dft 0");
  CHECK(zero.status == 2);
  CHECK_THAT(zero.output, ContainsSubstring("--dft"));
  const auto unknown = test_support::run(exe + " expansion --specimen X01ISO");
  CHECK(unknown.status == 2);
  CHECK_THAT(unknown.output,
             ContainsSubstring("intusph-analytic: error: unknown specimen id 'X01ISO'"));
}

TEST_CASE("reconstruct: a short Levenberg-Marquardt fit lowers the misfit to the thesis column",
          "[analytic][reconstruct]") {
  const CoatingData c = physical(); // from scratch, as the shipped curve was made
  const auto all = read_specimens();
  ReconstructionOptions o;
  o.train = {"cone50"};
  o.validate = {"cone65"};
  o.order = 1;
  o.max_evaluations = 200;
  // The misfit of the best constant curve of the scan, as the fit starts from it.
  const auto misfit = [&](const CoatingData& coating) {
    double sum = 0;
    std::size_t n = 0;
    for (const auto& row : expansion_table(coating, all))
      if (row.specimen.heating == "cone50")
        sum += std::pow(std::log(row.ours / row.specimen.thesis_E), 2), ++n;
    return std::sqrt(sum / double(n));
  };
  const Reconstruction r = reconstruct_viscosity(c, all, o);
  UNSCOPED_INFO(r.evaluations << " evaluations, " << r.stop_reason << ", rms "
                              << r.rms_log_residual);
  CHECK(r.converged);
  CHECK(r.evaluations <= 200);
  CHECK(misfit(c) > 1.0); // the physical reconstruction is far off (E of hundreds)
  CoatingData fitted = c;
  fitted.viscosity = r.viscosity;
  CHECK(misfit(fitted) == Catch::Approx(r.rms_log_residual).epsilon(1e-9));
  CHECK(r.rms_log_residual < 0.5);
  // The curve is positive and finite over 20-1000 C, held at the window's ends.
  for (double T = 20; T <= 1000; T += 10) {
    CHECK(std::isfinite(r.viscosity.at_log(T)));
    CHECK(r.viscosity.at_log(T) > 0);
  }
  CHECK(r.viscosity.at_log(100) == Catch::Approx(r.viscosity.at_log(150)));
  REQUIRE(r.scores.size() == 2);
  CHECK(r.scores[0].table == "cone50");
  CHECK(r.scores[0].train);
  CHECK_FALSE(r.scores[1].train);
  CHECK(r.scores[1].specimens == 9);
  // The files it writes say how they were made.
  const auto dir = test_support::temp_dir("reconstruct");
  write_reconstruction(r, c, o, "intusph-analytic reconstruct --train cone50", dir.string());
  const std::string text = test_support::read_file(dir / "viscosity.csv");
  CHECK_THAT(text, StartsWith("# provenance: intusph "));
  CHECK_THAT(text, ContainsSubstring("; command: intusph-analytic reconstruct --train cone50; "));
  CHECK_THAT(text, ContainsSubstring("training tables cone50; validated on cone65"));
  const XyTable back =
      XyTable::read_csv((dir / "viscosity.csv").string(), "temperature_C", "viscosity_Pa_s");
  CHECK(back.at_log(300) == Catch::Approx(r.viscosity.at_log(300)).epsilon(1e-5));
}

TEST_CASE("reconstruct: bad splits and orders are one line and exit 2; a fit cut short is exit 3 "
          "and writes nothing",
          "[analytic][reconstruct][bad-input]") {
  const std::string tool = std::string(INTUSPH_ANALYTIC_EXE) + " reconstruct";
  const std::vector<std::pair<std::string, std::string>> refused = {
      {" --train slow,nowhere", "unknown table 'nowhere'"},
      {" --train ''", "--train: expected at least one table"},
      {" --train slow --validate slow", "table 'slow' is named twice"},
      {" --order 0", "--order: expected a polynomial order of 1 to 7, got 0"},
      {" --order 8", "--order: expected a polynomial order of 1 to 7, got 8"},
      {" --window 600,150", "--window: expected 20 <= lo < hi <= 1000 C"},
      {" -o /nonexistent/folder", "expected an existing folder"},
  };
  for (const auto& [args, message] : refused) {
    const auto r = test_support::run(tool + args);
    INFO(args << "\n" << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, ContainsSubstring(message));
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  }
  const auto dir = test_support::temp_dir("reconstruct-short");
  test_support::write_file(dir / "viscosity.csv", "the user's file\n");
  const auto r = test_support::run(tool +
                                   " --train cone50 --validate none --order 2 "
                                   "--max-evaluations 3 -o " +
                                   dir.string());
  INFO(r.output);
  CHECK(r.status == 3);
  CHECK_THAT(r.output, ContainsSubstring("the fit did not converge (stopped at the evaluation "
                                         "limit"));
  CHECK_THAT(r.output, ContainsSubstring("nothing was written"));
  CHECK(test_support::read_file(dir / "viscosity.csv") == "the user's file\n");
}

TEST_CASE("A measured steel record replaces the steel model (thesis Section 4.1)",
          "[analytic][steel_record]") {
  const CoatingData c = defaults();
  const ConductivityTable table = ConductivityTable::build(c, default_rates());
  const auto dir = test_support::temp_dir("steel_record");
  // The coupled model's own steel, written as a record and read back.
  auto record_of = [&](const std::vector<ScenarioSample>& history, const std::string& name) {
    std::ostringstream csv;
    csv << "time_s,steel_C\n";
    for (const auto& r : history)
      csv << r.t << "," << std::setprecision(17) << r.T_steel << "\n";
    test_support::write_file(dir / name, csv.str());
    return read_steel_record((dir / name).string());
  };
  // A 10 mm plate with 0.8 mm of coating for an hour, under the cone or in a furnace.
  auto plate = [](std::optional<FireCurve> fire) {
    Scenario s;
    s.fire = std::move(fire);
    s.cone_flux = 50e3;
    s.end = 3600;
    s.steel_thickness = 0.01;
    s.dft = 0.8e-3;
    return s;
  };

  SECTION("cone: 3.6 with the measured steel's heat gives back the coupled surface") {
    Scenario s = plate(std::nullopt);
    const auto coupled = run_scenario(c, table, s);
    s.steel_record = record_of(coupled, "cone.csv");
    const auto measured = run_scenario(c, table, s);
    REQUIRE(measured.size() == coupled.size());
    double worst_surface = 0;
    for (std::size_t k = 1; k < coupled.size(); ++k) {
      CHECK(measured[k].T_steel == Catch::Approx(coupled[k].T_steel).margin(1e-9));
      worst_surface =
          std::max(worst_surface, std::abs(measured[k].T_surface - coupled[k].T_surface));
    }
    UNSCOPED_INFO("largest surface difference " << worst_surface << " C");
    CHECK(worst_surface < 0.5);
    CHECK(measured.back().E == Catch::Approx(coupled.back().E).epsilon(0.01));
  }

  SECTION("furnace: the steel follows the record and the surface is the fire (3.4.1)") {
    Scenario s = plate(FireCurve::named("iso834"));
    const auto coupled = run_scenario(c, table, s);
    s.steel_record = record_of(coupled, "iso.csv");
    const auto measured = run_scenario(c, table, s);
    for (std::size_t k = 1; k < measured.size(); k += 37) {
      CHECK(measured[k].T_steel == Catch::Approx(coupled[k].T_steel).margin(1e-9));
      CHECK(measured[k].T_surface == Catch::Approx(s.fire->temperature(measured[k].t)));
    }
    // A cooler steel (half the rise) keeps the layers near it cooler: a different expansion.
    std::ostringstream cooler;
    cooler << "time_s,steel_C\n";
    for (const auto& r : coupled)
      cooler << r.t << "," << 20.0 + 0.5 * (r.T_steel - 20.0) << "\n";
    test_support::write_file(dir / "cooler.csv", cooler.str());
    s.steel_record = read_steel_record((dir / "cooler.csv").string());
    const auto cool = run_scenario(c, table, s);
    CHECK(cool.back().T_steel < measured.back().T_steel - 100);
    CHECK(std::abs(cool.back().E / measured.back().E - 1.0) > 0.01);
  }

  SECTION("a specimen table may name records; the run lasts as long as the record") {
    test_support::write_file(dir / "short.csv", "time_s,steel_C\n0,20\n1800,300\n");
    test_support::write_file(
        dir / "specimens.csv",
        "id,heating,steel_mm,dft_mm,measured_E,zhang_E,thesis_E,steel_history\n"
        "B08ISO,iso834,10,0.867,23.0,25.7,28.47,short.csv\n"
        "B08L1,cone50,10,0.8085,47,35.3,48.7\n");
    const auto all = read_specimens((dir / "specimens.csv").string());
    REQUIRE(all.size() == 2);
    REQUIRE(all[0].steel_record);
    CHECK_FALSE(all[1].steel_record);
    const Scenario s = specimen_scenario(all[0]);
    CHECK(s.end == 1800);
    const auto history = run_scenario(c, table, s);
    CHECK(history.back().T_steel == Catch::Approx(300));
    CHECK(history[90].T_steel == Catch::Approx(160)); // 900 s: halfway from 20 to 300 C
  }

  SECTION("bad records: one line naming the file") {
    test_support::write_file(dir / "late.csv", "time_s,steel_C\n120,20\n600,100\n");
    Scenario s;
    s.fire = FireCurve::named("iso834");
    s.end = 600;
    s.steel_record = read_steel_record((dir / "late.csv").string());
    CHECK_THROWS_WITH(run_scenario(c, table, s),
                      ContainsSubstring("late.csv: the steel record must start within the first "
                                        "minute"));
    test_support::write_file(dir / "ok.csv", "time_s,steel_C\n0,20\n600,100\n");
    s.steel_record = read_steel_record((dir / "ok.csv").string());
    s.end = 1200;
    CHECK_THROWS_WITH(run_scenario(c, table, s),
                      ContainsSubstring("ok.csv: the steel record ends at 600 s, before the run's "
                                        "end at 1200 s"));
    test_support::write_file(dir / "hot.csv", "time_s,steel_C\n0,20\n600,1e6\n");
    CHECK_THROWS_WITH(read_steel_record((dir / "hot.csv").string()),
                      ContainsSubstring("hot.csv:3: column 2 (steel_C)"));
    test_support::write_file(dir / "bad_specimens.csv",
                             "id,heating,steel_mm,dft_mm,measured_E,zhang_E,thesis_E,steel\n");
    CHECK_THROWS_WITH(read_specimens((dir / "bad_specimens.csv").string()),
                      ContainsSubstring("bad_specimens.csv:1: expected the header"));
    const std::string exe = INTUSPH_ANALYTIC_EXE;
    const auto cli = test_support::run(exe + " expansion --fire iso834 --steel-history " +
                                       (dir / "ok.csv").string() + " --end 1200");
    CHECK(cli.status == 2);
    CHECK_THAT(cli.output, ContainsSubstring("before the run's end at 1200 s"));
    const auto rate = test_support::run(exe + " expansion --heating-rate 10 --steel-history " +
                                        (dir / "ok.csv").string());
    CHECK(rate.status == 2);
    CHECK_THAT(rate.output, ContainsSubstring("--steel-history: not with --heating-rate"));
    // A run's length is bounded (1e308 s once ran no step at all and reported E = 1).
    const auto forever = test_support::run(exe + " expansion --fire iso834 --end 1e308");
    CHECK(forever.status == 2);
    CHECK_THAT(forever.output, ContainsSubstring("--end: expected a run of at most 1e+06 s"));
  }
}
