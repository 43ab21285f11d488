// intusph-analytic against analytic and published values: Appendix B of the thesis, the fire
// curves, EN 1993-1-2's steel specific heat, and the protected-steel step against an
// independent quadrature; tables read by their headers; bad input names file, row and column.
#include "analytic/bubble_growth.hpp"
#include "analytic/coating.hpp"
#include "analytic/expansion.hpp"
#include "materials/fire_curves.hpp"
#include "materials/steel.hpp"
#include "materials/xy_table.hpp"
#include "sph/io/error.hpp"
#include "sph/io/input_record.hpp"
#include "test_support.hpp"

#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

using namespace intusph;
using namespace intusph::analytic;
using namespace intusph::materials;
using Catch::Matchers::ContainsSubstring;
namespace fs = std::filesystem;

TEST_CASE("Appendix B: closed bubble 10.67 mm, constant-pressure bubble 11.17 mm at 0.05 s",
          "[analytic][patel][quick]") {
  for (Integrator integrator : {Integrator::Adaptive, Integrator::FixedRk4}) {
    BubbleParameters p; // R0 10 mm, Pg0 1.35 atm, eta 4000 Pa s, sigma 0.028 N/m
    p.closure = GasClosure::Closed;
    const double closed = integrate_bubble(p, 0.05, 0.01, integrator).samples.back().R;
    p.closure = GasClosure::ConstantPressure;
    const double constant = integrate_bubble(p, 0.05, 0.01, integrator).samples.back().R;
    CHECK(closed == Catch::Approx(10.67e-3).epsilon(1e-3));
    CHECK(constant == Catch::Approx(11.17e-3).epsilon(1e-3));
  }
  // Constant pressure has the closed form R = R0 exp((Pg - Pa) t / 4 eta) when sigma = 0.
  BubbleParameters p;
  p.closure = GasClosure::ConstantPressure;
  p.sigma = 0;
  const double R = integrate_bubble(p, 0.05, 0.05, Integrator::Adaptive).samples.back().R;
  CHECK(R == Catch::Approx(0.01 * std::exp(0.35 * 101325.0 * 0.05 / 16000.0)).epsilon(1e-9));
}

TEST_CASE("Mass supply closure keeps the ideal-gas law: Pg V = (m0 + dm) Rg T / M",
          "[analytic][patel][quick]") {
  BubbleParameters p;
  p.closure = GasClosure::MassSupply;
  p.Pg0 = 101325.0 + 2 * p.sigma / p.R0;
  p.molar_mass = 0.044;
  p.gas_temperature = 293.15;
  p.supply_mass = 2.74e-6;
  p.supply_time = 0.05;
  const auto run = integrate_bubble(p, 0.05, 0.05, Integrator::Adaptive, 1e-6, 1e-12);
  const double Rg = 8.314462618, pi = 3.14159265358979323846;
  const double V0 = 4.0 / 3.0 * pi * std::pow(p.R0, 3);
  const double m0 = p.Pg0 * V0 * p.molar_mass / (Rg * p.gas_temperature);
  const auto& last = run.samples.back();
  const double V = 4.0 / 3.0 * pi * std::pow(last.R, 3);
  CHECK(last.Pg * V ==
        Catch::Approx((m0 + p.supply_mass) * Rg * p.gas_temperature / p.molar_mass).epsilon(1e-6));
  CHECK(last.R > p.R0);
  // With no supply it is the closed bubble.
  p.supply_mass = 0;
  BubbleParameters closed = p;
  closed.closure = GasClosure::Closed;
  CHECK(integrate_bubble(p, 0.05, 0.05, Integrator::Adaptive).samples.back().R ==
        Catch::Approx(integrate_bubble(closed, 0.05, 0.05, Integrator::Adaptive).samples.back().R)
            .epsilon(1e-8));
}

TEST_CASE("Fire curves: ISO 834, hydrocarbon, smouldering", "[analytic][fire][quick]") {
  const FireCurve iso = FireCurve::named("iso834");
  CHECK(iso.temperature(30 * 60) == Catch::Approx(841.8).margin(0.1)); // EN 1991-1-2 tables
  CHECK(iso.temperature(60 * 60) == Catch::Approx(945.3).margin(0.1));
  const FireCurve hc = FireCurve::named("hydrocarbon");
  CHECK(hc.temperature(60 * 60) == Catch::Approx(1100.0).margin(1.0));
  const FireCurve sm = FireCurve::named("smouldering");
  // The two branches meet at about 350 C near 21 minutes (thesis 4.20-4.21).
  CHECK(std::fabs(sm.temperature(21 * 60 - 1e-6) - sm.temperature(21 * 60 + 1e-6)) < 3.0);
  CHECK(sm.temperature(21 * 60) == Catch::Approx(350.0).margin(2.0));
}

TEST_CASE("EN 1993-1-2 steel specific heat", "[analytic][steel][quick]") {
  CHECK(steel_specific_heat(20) == Catch::Approx(439.8).margin(0.1));
  CHECK(steel_specific_heat(735 - 1e-9) == Catch::Approx(5000.0).margin(1.0));
  CHECK(steel_specific_heat(1000) == 650.0);
}

TEST_CASE(
    "Protected steel step against an independent quadrature (constant fire, no coating capacity)",
    "[analytic][steel][quick]") {
  const auto dir = test_support::temp_dir("steel");
  test_support::write_file(dir / "fire.csv", "time_s,temperature_C\n0,500\n1e6,500\n");
  const FireCurve fire = FireCurve::from_csv((dir / "fire.csv").string());
  auto time_to_400 = [&](double dt) {
    SteelProblem p;
    p.section_factor = 200;
    p.thickness = 0.002;
    p.conductivity.constant = 0.2;
    p.dt = dt;
    p.end = 4000;
    return time_to_reach(protected_steel(p, fire), 400.0);
  };
  // dTs/dt = k (Tg - Ts) / c_a(Ts), k = lambda (Ap/V) / (d rho_a): t = int c_a / (k (Tg - T)) dT.
  const double k = 0.2 * 200 / (0.002 * 7850.0);
  double t_exact = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double T = 20 + (400.0 - 20) * (i + 0.5) / n;
    t_exact += steel_specific_heat(T) / (k * (500 - T)) * (380.0 / n);
  }
  // EN 1993-1-2's update is explicit Euler: first order in dt.
  const double error_1s = std::fabs(time_to_400(1.0) - t_exact) / t_exact;
  const double error_01s = std::fabs(time_to_400(0.1) - t_exact) / t_exact;
  UNSCOPED_INFO("relative errors " << error_1s << " (dt 1 s), " << error_01s << " (dt 0.1 s)");
  CHECK(error_01s < 1e-3);
  CHECK(error_1s / error_01s > 8.0);
  CHECK(error_1s / error_01s < 12.0);
}

TEST_CASE("Tables are read by their header: columns by name, units converted, whole numbers only",
          "[analytic][materials][bad-input][quick]") {
  const auto dir = test_support::temp_dir("strict-csv");
  const auto curve = [&](const std::string& name, const std::string& text) {
    test_support::write_file(dir / name, text);
    return FireCurve::from_csv((dir / name).string());
  };
  // The same curve written four ways: in order, swapped, in minutes, in kelvin.
  const FireCurve plain = curve("plain.csv", "time_s,temperature_C\n0,20\n600,620\n");
  const FireCurve swapped = curve("swapped.csv", "temperature_C,time_s\n20,0\n620,600\n");
  const FireCurve minutes =
      curve("minutes.csv", "# a comment\ntime_min,temperature_C\n0,20\n10,620\n");
  const FireCurve kelvin =
      curve("kelvin.csv", "time_s,temperature_K, note\n0,293.15,a\n600,893.15,b\n");
  for (const FireCurve* c : {&swapped, &minutes, &kelvin}) {
    CHECK(c->temperature(300) == Catch::Approx(plain.temperature(300)).epsilon(1e-12));
    CHECK(c->temperature(600) == Catch::Approx(620.0).epsilon(1e-12));
  }
  CHECK(plain.temperature(300) == Catch::Approx(320.0));
  // What was read by position, or by a number's prefix, before: each refused with its line.
  const auto refused = [&](const std::string& name, const std::string& text) {
    test_support::write_file(dir / name, text);
    try {
      FireCurve::from_csv((dir / name).string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(refused("suffix.csv", "time_s,temperature_C\n0,20\n600abc,300\n"),
             ContainsSubstring("suffix.csv:3: column 1 (time_s): expected a number, got '600abc'"));
  CHECK_THAT(refused("no_header.csv", "0,20\n600,300\n"),
             ContainsSubstring("no_header.csv:1: expected a header naming the columns (time_s or "
                               "time_min; temperature_C or temperature_K)"));
  CHECK_THAT(refused("unitless.csv", "time,temperature\n0,20\n600,300\n"),
             ContainsSubstring("unitless.csv:1: the header has no column time_s or time_min"));
  CHECK_THAT(refused("twice.csv", "time_s,time_min,temperature_C\n0,0,20\n600,10,300\n"),
             ContainsSubstring("twice.csv:1: the header names time_s or time_min more than once"));
  CHECK_THAT(
      refused("empty_cell.csv", "time_s,temperature_C\n0,20\n600,\n"),
      ContainsSubstring("empty_cell.csv:3: column 2 (temperature_C): expected a number, got ''"));
  CHECK_THAT(
      refused("nan.csv", "time_s,temperature_C\n0,20\n600,nan\n"),
      ContainsSubstring("nan.csv:3: column 2 (temperature_C): expected a number, got 'nan'"));
  CHECK_THAT(refused("wide.csv", "time_s,temperature_C\n0,20,5\n600,300\n"),
             ContainsSubstring("wide.csv:2: expected at most 2 columns (as the header), got 3"));
  CHECK_THAT(refused("backwards.csv", "temperature_C,time_s\n20,600\n300,0\n"),
             ContainsSubstring("backwards.csv:3: column 2 (time_s): values must increase"));
  // A curve that ends before the run: one line naming the file and --hold-last, exit 2, and no
  // CSV; with --hold-last its last temperature is held.
  test_support::write_file(dir / "short.csv", "time_min,temperature_C\n0,20\n30,800\n");
  const std::string tool = std::string(INTUSPH_ANALYTIC_EXE);
  const std::string short_file = (dir / "short.csv").string();
  const std::string short_curve = std::string("'").append(short_file).append("'");
  const std::vector<std::string> commands = {
      "fire " + short_curve + " --end 3600", "steel --fire " + short_curve + " --end 3600",
      "steel --model multi-layer --fire " + short_curve + " --end 3600",
      "expansion --fire " + short_curve + " --end 3600"};
  for (const std::string& command : commands) {
    const fs::path out = dir / "out.csv";
    const auto r = test_support::run(tool + " " + command + " -o '" + out.string() + "'");
    INFO(command << ": " << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, ContainsSubstring("short.csv: the fire curve ends at 1800 s, before the "
                                           "run's end at 3600 s (--end); extend the table, or "
                                           "give --hold-last"));
    CHECK_FALSE(fs::exists(out));
    const auto held =
        test_support::run(tool + " " + command + " --hold-last -o '" + out.string() + "'");
    INFO(held.output);
    CHECK(held.status == 0);
    fs::remove(out);
  }
  const auto held = test_support::run(tool + " fire " + short_curve + " --end 3600 --hold-last");
  CHECK_THAT(held.output, ContainsSubstring("\n3600,800\n"));
  // Whole tokens: blanks and a leading '+' are fine, an exponent too.
  CHECK(materials::parse_number(" +1.5e3 ").value_or(0) == 1500.0);
  CHECK_FALSE(materials::parse_number("1.5e3x"));
  CHECK_FALSE(materials::parse_number("inf"));
}

TEST_CASE("One unit convention: --dft in mm or with its unit, --end in s or with its unit, the "
          "same --section-factor everywhere, and implausible values refused unless --force",
          "[analytic][units][bad-input]") {
  const std::string tool = std::string(INTUSPH_ANALYTIC_EXE);
  const auto output = [&](const std::string& args) {
    const auto r = test_support::run(tool + " " + args);
    INFO(args << ": " << r.output);
    REQUIRE(r.status == 0);
    return test_support::without_provenance(r.output);
  };
  // The same coating written four ways gives the same steel history.
  const std::string steel = "steel --model en1993 --section-factor 200 --end 3600 ";
  const std::string one_mm = output(steel + "--dft 1");
  for (const char* dft : {"1mm", "1000um", "0.1cm", "0.001m"})
    CHECK(output(steel + "--dft " + dft) == one_mm);
  CHECK(output("steel --model en1993 --section-factor 200 --dft 1 --end 60min") == one_mm);
  // Every time option takes its unit; every DFT list too.
  CHECK(output("fire iso834 --end 1h --every 1min") == output("fire iso834 --end 3600 --every 60"));
  CHECK(output("expansion --fire iso834 --end 30min") ==
        output("expansion --fire iso834 --end 1800"));
  CHECK(output("parametric --section-factors 200 --fires iso834 --dfts 0.8,1200um") ==
        output("parametric --section-factors 200 --fires iso834 --dfts 0.8,1.2"));
  // expansion: a 10 mm plate heated on both faces is Ap/V = 200 1/m.
  CHECK(output("expansion --fire iso834 --end 1800 --section-factor 200 --dft 1mm") ==
        output("expansion --fire iso834 --end 1800 --steel 10 --dft 1"));
  // What used to be read silently: a DFT in m where mm is meant, and the like.
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {steel + "--dft 0.001", "--dft: 0.001 mm is outside the 0.05-20 mm of an intumescent "
                                   "coating (a bare number is in mm: 1 mm is --dft 1, or --dft "
                                   "0.001m) (give --force to run it anyway)"},
           {"screen analytic/data/coating.yaml --dft 0.001", "--dft: 0.001 mm is outside"},
           {"expansion --fire iso834 --dft 30", "--dft: 30 mm is outside"},
           {"steel --section-factor 5000", "--section-factor: 5000 1/m is outside the 10-1000 1/m"},
           {"expansion --fire iso834 --section-factor 5", "--section-factor: 5 1/m is outside"},
           {"steel --end 7h", "--end: 25200 s (7 h) is longer than the 6 h a fire test lasts"},
           {"inverse missing.csv --dft 0.001", "--dft: 0.001 mm is outside"}}) {
    const auto r =
        test_support::run("cd '" + std::string(INTUSPH_SOURCE_DIR) + "' && " + tool + " " + args);
    INFO(args << ": " << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, ContainsSubstring(message));
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  }
  // --force runs it anyway.
  CHECK_FALSE(output(steel + "--dft 0.001 --force").empty());
}

TEST_CASE("steel defaults to the intumescent multi-layer model and records its result: the CSV "
          "header and a JSON summary beside it",
          "[analytic][steel]") {
  const auto dir = test_support::temp_dir("steel-default");
  const std::string tool = std::string(INTUSPH_ANALYTIC_EXE) + " steel --end 1h -o '";
  for (const char* name : {"default", "multi"}) {
    const auto r = test_support::run(tool + (dir / name).string() + ".csv'" +
                                     (std::string(name) == "multi" ? " --model multi-layer" : ""));
    INFO(r.output);
    REQUIRE(r.status == 0);
  }
  const std::string csv = test_support::read_file(dir / "default.csv");
  CHECK(test_support::without_provenance(csv) ==
        test_support::without_provenance(test_support::read_file(dir / "multi.csv")));
  CHECK_THAT(csv, ContainsSubstring("# intusph-analytic steel: model multi-layer, layer heating "
                                    "rate mean, section factor 200 1/m, DFT 1 mm, fire iso834; "
                                    "steel reaches 550 C at 37.6 min (band 26.9 to 47.9 min with "
                                    "the expansion model's 34.9 % "
                                    "error (MAPE against measured, table iso834); the steel "
                                    "temperatures have not been compared with measured records "
                                    "here)\n# provenance: intusph "));
  // The coating the steel saw: its expansion and conductivity beside the temperatures.
  CHECK_THAT(csv, ContainsSubstring(
                      "\ntime_s,gas_C,steel_C,expansion_ratio,coating_conductivity_W_per_mK\n"));
  CHECK_THAT(test_support::read_file(dir / "default.json"),
             ContainsSubstring("\"validation_table\": \"iso834\",\n  "
                               "\"steel_validated_against_measured\": false"));
  const std::string json = test_support::read_file(dir / "default.json");
  CHECK_THAT(json, ContainsSubstring("\"model\": \"multi-layer\""));
  const auto at = json.find("\"time_to_limit_s\": ");
  REQUIRE(at != std::string::npos);
  const double t = std::stod(json.substr(at + 19));
  CHECK(t / 60.0 == Catch::Approx(37.6).margin(0.05)); // the header's minutes
  CHECK_THAT(json, ContainsSubstring("\"layer_rate\": \"mean\""));
  // EN 1993 with a constant 0.1 W/(m K) is still there, by name.
  const auto en = test_support::run(tool + (dir / "en").string() + ".csv' --model en1993");
  CHECK_THAT(test_support::read_file(dir / "en.csv"),
             ContainsSubstring("model en1993, lambda 0.1 W/(m K)"));
}

TEST_CASE("Every CSV intusph-analytic writes carries its provenance: version, commit, the "
          "command line and each input file with its SHA-256",
          "[analytic][provenance]") {
  // The digest itself, on the FIPS 180-2 test vector "abc".
  const auto dir = test_support::temp_dir("provenance");
  test_support::write_file(dir / "abc.txt", "abc");
  CHECK(sha256_of_file((dir / "abc.txt").string()) ==
        "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(sha256_of_file((dir / "missing.txt").string()).empty());

  const std::string coating = std::string(INTUSPH_SOURCE_DIR) + "/analytic/data/coating.yaml";
  const std::string coating_hash = sha256_of_file(coating);
  REQUIRE(coating_hash.size() == 64);
  const std::string steel = (dir / "steel.csv").string();
  const std::string tool = std::string(INTUSPH_ANALYTIC_EXE);
  REQUIRE(test_support::run(tool + " steel --end 1h -o '" + steel + "'").status == 0);
  const std::string steel_hash = sha256_of_file(steel);
  for (const auto& [args, input] : std::vector<std::pair<std::string, std::string>>{
           {"patel", ""},
           {"cell", ""},
           {"fire iso834 --end 600", ""},
           {"steel --end 1h --coating " + coating, coating + " sha256 " + coating_hash},
           {"conductivity", "coating.yaml sha256 " + coating_hash},
           {"inverse " + steel, steel + " sha256 " + steel_hash},
           {"expansion --fire iso834 --end 1800", "tga_conversion.csv sha256 "},
           {"insensitivity", "specimens.csv sha256 "},
           {"screen " + coating + " --end 1h", coating + " sha256 " + coating_hash},
           {"parametric --section-factors 200 --dfts 1 --fires iso834", "viscosity.csv sha256 "},
           {"tables", "specimens.csv sha256 "}}) {
    const std::string out = (dir / "out.csv").string();
    const auto r = test_support::run(tool + " " + args + " -o '" + out + "'");
    INFO(args << ": " << r.output);
    REQUIRE(r.status == 0);
    const std::string csv = test_support::read_file(out);
    // One line, last in the leading comment block, just before the column header.
    const auto at = csv.find("# provenance: intusph ");
    REQUIRE(at != std::string::npos);
    std::istringstream before(csv.substr(0, at));
    for (std::string line; std::getline(before, line);)
      CHECK(line.rfind('#', 0) == 0);
    const std::string line = csv.substr(at, csv.find('\n', at) - at);
    CHECK_THAT(line, ContainsSubstring("; command: intusph-analytic " + args + " -o " + out +
                                       "; inputs: "));
    CHECK_THAT(line, ContainsSubstring(input.empty() ? "; inputs: none" : input));
    CHECK(csv[csv.find('\n', at) + 1] != '#');
  }
}

TEST_CASE("expansion states its validation basis: the MAPE that tables reports for the closest "
          "table",
          "[analytic][expansion]") {
  const std::string tool = std::string(INTUSPH_ANALYTIC_EXE);
  const auto tables = test_support::run(tool + " tables");
  REQUIRE(tables.status == 0);
  for (const auto& [args, table] : std::vector<std::pair<std::string, std::string>>{
           {"--cone 50", "cone50"}, {"--fire slow", "slow"}, {"--specimen A04H1", "cone65"}}) {
    // tables prints "<table>  Zhang%  thesis%  ours%  ours-v-thesis%": ours is the third.
    const auto row = tables.output.find("\n" + table + " ");
    REQUIRE(row != std::string::npos);
    std::istringstream cells(tables.output.substr(row + 1, 80));
    std::string name, zhang, thesis, ours;
    cells >> name >> zhang >> thesis >> ours;
    const auto r = test_support::run(tool + " expansion " + args);
    INFO(args << ": " << r.output);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.output,
               ContainsSubstring("# validation: the expansion model's MAPE against the "
                                 "measured expansions of table " +
                                 table + " is " + ours.substr(0, ours.size() - 1) + " %"));
  }
}

TEST_CASE("Analytic bad input: non-monotonic fire curve, zero DFT, negative viscosity",
          "[analytic][bad-input][quick]") {
  const auto dir = test_support::temp_dir("analytic-bad");
  test_support::write_file(dir / "fire.csv", "time_s,temperature_C\n0,20\n60,300\n30,400\n");
  CHECK_THROWS_WITH(FireCurve::from_csv((dir / "fire.csv").string()),
                    ContainsSubstring("fire.csv:4: column 1 (time_s): values must increase"));
  SteelProblem p;
  p.thickness = 0;
  CHECK_THROWS_WITH(protected_steel(p, FireCurve::named("iso834")), ContainsSubstring("--dft"));
  BubbleParameters b;
  b.eta = -1;
  CHECK_THROWS_WITH(integrate_bubble(b, 0.05, 0.01, Integrator::Adaptive),
                    ContainsSubstring("--eta"));
  const auto r = test_support::run(std::string(INTUSPH_ANALYTIC_EXE) + " steel --fire '" +
                                   (dir / "fire.csv").string() + "'");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, ContainsSubstring("intusph-analytic: error: "));
}

TEST_CASE(
    "Amon & Denson cell model: volume conserved, printed factor slows and reciprocal speeds growth",
    "[analytic][cell][quick]") {
  BubbleParameters p;
  p.closure = GasClosure::ConstantPressure;
  const double single = integrate_bubble(p, 0.05, 0.05, Integrator::Adaptive).samples.back().R;
  p.cell_density = 1e5; // S0 = 13.4 mm around a 10 mm bubble
  const auto printed = integrate_bubble(p, 0.05, 0.05, Integrator::Adaptive).samples.back();
  p.shell_factor = ShellFactor::Reciprocal;
  const auto reciprocal = integrate_bubble(p, 0.05, 0.05, Integrator::Adaptive).samples.back();
  CHECK(printed.R < single);
  CHECK(reciprocal.R > single);
  // 2.9: the melt volume of a cell is conserved, S^3 - R^3 = S0^3 - R0^3.
  const double S0 = p.initial_shell_radius();
  CHECK(std::pow(printed.S, 3) - std::pow(printed.R, 3) ==
        Catch::Approx(std::pow(S0, 3) - std::pow(p.R0, 3)).epsilon(1e-12));
  CHECK(printed.expansion == Catch::Approx(std::pow(printed.S / S0, 3)).epsilon(1e-12));
  // Sparse nucleation (a huge cell) is Patel's single bubble.
  p.cell_density = 1.0;
  p.shell_factor = ShellFactor::Printed;
  CHECK(integrate_bubble(p, 0.05, 0.05, Integrator::Adaptive).samples.back().R ==
        Catch::Approx(single).epsilon(1e-6));
  p.cell_density = 1e9; // S0 = 0.62 mm < R0
  CHECK_THROWS_AS(integrate_bubble(p, 0.05, 0.05, Integrator::Adaptive), InputError);
}

TEST_CASE("2-D cylindrical cell: the integrator follows the closed form of the derived law",
          "[analytic][cell][quick]") {
  // docs/analytic-model.md: in 2-D, dR/dt = R (Pg - Pa - sigma/R) / (2 eta) S^2 / (S^2 - R^2),
  // S^2 - R^2 = A = S0^2 - R0^2. At constant Pg and sigma = 0 it integrates to
  //   R^2 / (R^2 + A) = R0^2 / (R0^2 + A) exp((Pg - Pa) t / eta).
  BubbleParameters p;
  p.dimension = 2;
  p.closure = GasClosure::ConstantPressure;
  p.shell_factor = ShellFactor::Reciprocal;
  p.sigma = 0.0;
  p.R0 = 2e-4;
  const double S0 = 5e-4;
  p.cell_density = 1.0 / (M_PI * S0 * S0);
  p.Pg0 = 1.2 * 101325.0;
  p.eta = 1000.0;
  REQUIRE(p.initial_shell_radius() == Catch::Approx(S0).epsilon(1e-12));
  const double A = S0 * S0 - p.R0 * p.R0, end = 0.05;
  const auto run = integrate_bubble(p, end, 0.01, Integrator::Adaptive, 1e-6, 1e-12);
  for (const auto& s : run.samples) {
    const double f = p.R0 * p.R0 / (p.R0 * p.R0 + A) * std::exp((p.Pg0 - p.Pa) * s.t / p.eta);
    const double R = std::sqrt(A * f / (1.0 - f));
    CHECK(s.R == Catch::Approx(R).epsilon(1e-7));
    // 2.9 in 2-D: the melt's area is conserved; E = (S / S0)^2.
    CHECK(s.S * s.S - s.R * s.R == Catch::Approx(A).epsilon(1e-12));
    CHECK(s.expansion == Catch::Approx(s.S * s.S / (S0 * S0)).epsilon(1e-12));
  }
  REQUIRE(run.samples.back().R > 1.5 * p.R0); // the test covers real growth
}

TEST_CASE("2-D coating cells: slow heating reaches the ideal gas's quasi-static expansion",
          "[analytic][expansion][quick]") {
  // A melt of 1 Pa s at 10 C/min: the bubbles stay at Pa + sigma / R, so the cell's area is
  // the melt's plus the gas's V = m Rg T / (M Pa) (sigma = 0 here).
  const auto flat = [](double value) {
    materials::XyTable t;
    t.x = {20.0, 1000.0}, t.y = {value, value};
    return t;
  };
  CoatingData c = CoatingData::load("", "", "", "");
  c.viscosity = flat(1.0);
  c.surface_tension = flat(0.0);
  c.dimension = 2;
  c.nucleation_density = 1e7; // S0 = 0.178 mm
  c.initial_radius = 5e-5;
  c.shell_factor = ShellFactor::Reciprocal;
  const auto rows = uniform_heating(c, 10.0, 400.0, 10.0);
  const Expansion cell = uniform_heating_cell(c);
  const double S0 = cell.initial_shell_radius(), R0 = cell.initial_radius();
  REQUIRE(S0 == Catch::Approx(std::sqrt(1.0 / (M_PI * 1e7))).epsilon(1e-12));
  const double melt = M_PI * (S0 * S0 - R0 * R0), T = 400.0 + 273.15;
  const double m0 = c.ambient_pressure * M_PI * R0 * R0 * c.gas_molar_mass / (8.314462618 * 293.15);
  const double gas = m0 + c.gas_retained * c.conversion.at(400.0) * c.density * melt;
  const double V_gas = gas * 8.314462618 * T / (c.gas_molar_mass * c.ambient_pressure);
  const double E_quasi_static = (melt + V_gas) / (M_PI * S0 * S0);
  UNSCOPED_INFO("E " << rows.back().E << " against " << E_quasi_static);
  REQUIRE(E_quasi_static > 20);
  CHECK(rows.back().E == Catch::Approx(E_quasi_static).epsilon(0.01));
}

TEST_CASE("A failed write to standard output is exit 4 with one line, not exit 0",
          "[analytic][bad-input][quick]") {
  for (const std::string& command : {std::string(INTUSPH_ANALYTIC_EXE) + " fire iso834",
                                     std::string(INTUSPH_GEN_EXE) + " --list-keys"}) {
    const auto r = test_support::run("sh -c '" + command + " > /dev/full'");
    INFO(command << "\n" << r.output);
    CHECK(r.status == 4);
    CHECK_THAT(r.output, Catch::Matchers::ContainsSubstring("standard output: write failed"));
  }
}
