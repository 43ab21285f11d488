// The coating's expansion (sph/physics/bubble_gas.hpp, docs/coating-expansion.md): the
// bubble-pressure model against the 2-D Amon & Denson cell of intusph-analytic, the census's
// volume, the gas's accounts to round-off, and the generator's refusals.
#include "analytic/bubble_growth.hpp"
#include "test_support.hpp"

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using Catch::Matchers::ContainsSubstring;

namespace {

using test_support::case_file;
using test_support::generate_and_run;

const std::string kSph = std::string(INTUSPH_SPH_EXE);
const std::string kGen = std::string(INTUSPH_GEN_EXE);

// A CSV's rows (after its '#' lines and header) as columns by name.
std::map<std::string, std::vector<std::string>> read_columns(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::vector<std::string> names;
  std::map<std::string, std::vector<std::string>> out;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');)
      cells.push_back(cell);
    if (names.empty()) {
      names = cells;
      continue;
    }
    for (std::size_t k = 0; k < names.size() && k < cells.size(); ++k)
      out[names[k]].push_back(cells[k]);
  }
  return out;
}

double last_number(const std::vector<std::string>& column) {
  return std::stod(column.back());
}

// How many rows of a run's bubble_events.csv are of this kind.
std::size_t count_events(const fs::path& run, const std::string& kind) {
  const auto events = read_columns(run / "bubble_events.csv");
  std::size_t count = 0;
  for (const auto& e : events.at("event"))
    count += e == kind;
  return count;
}

// The coating cases started at 220 C (the TGA converting from the first step).
const std::string kFrom220C = " --set thermal.initial_temperature=220 --set thermal.walls.start=220"
                              " --set thermal.quasi_steady.top.start=220";

// The relative differences R_sph / R_cell - 1 at each output after t = 0, for a run of
// bubble_cell_2d or bubble_cell_3d: a closed 3-atm bubble (R0 0.2 mm) in a 1000 Pa s cell of
// S0 0.5 mm, against intusph-analytic's cell of the same dimension (the reciprocal factor).
std::vector<double> cell_differences(const fs::path& run, int dimension) {
  auto rows = read_columns(run / "bubbles.csv");
  intusph::analytic::BubbleParameters p;
  p.dimension = dimension;
  p.R0 = 2e-4;
  const double S0 = 5e-4;
  p.cell_density = dimension == 2 ? 1.0 / (M_PI * S0 * S0) : 3.0 / (4.0 * M_PI * std::pow(S0, 3));
  p.Pg0 = 3.0 * 101325.0;
  p.Pa = 101325.0;
  p.eta = 1000.0;
  p.sigma = 0.0;
  p.closure = intusph::analytic::GasClosure::Closed;
  p.shell_factor = intusph::analytic::ShellFactor::Reciprocal;
  std::vector<double> out;
  for (std::size_t k = 1; k < rows["time_s"].size(); ++k) {
    const double t = std::stod(rows["time_s"][k]), R = std::stod(rows["equivalent_radius_m"][k]);
    const double cell = intusph::analytic::integrate_bubble(
                            p, t, t, intusph::analytic::Integrator::Adaptive, 1e-6, 1e-12)
                            .samples.back()
                            .R;
    UNSCOPED_INFO("t " << t << " s: R " << R << " m, cell " << cell << " m");
    out.push_back(R / cell - 1);
  }
  return out;
}

double largest_magnitude(const std::vector<double>& values) {
  double worst = 0;
  for (double v : values)
    worst = std::max(worst, std::fabs(v));
  return worst;
}

} // namespace

TEST_CASE("Bubble gas: one 2-D cell grows as the Amon & Denson cylinder within 10 %",
          "[coating][physics]") {
  // cases/bubble_cell_2d at dx = R0 / 5 (CI), to 0.1 s: a closed bubble at 3 atm in a
  // 1000 Pa s disc. Measured: -1.3 % at 0.01 s, -0.1 % at 0.02 s, +0.9 % at the end.
  const auto dir = test_support::temp_dir("coating_cell");
  const fs::path run = dir / "cell";
  const auto r =
      generate_and_run(case_file("bubble_cell_2d"), run, "--set spacing=4e-5 --set time.end=0.1");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::vector<double> differences = cell_differences(run, 2);
  REQUIRE(differences.size() >= 10);
  CHECK(std::fabs(differences.back()) < 0.02);
  CHECK(largest_magnitude(differences) < 0.10);
  // One bubble throughout: no spurious void opened, nothing vented.
  const auto events = read_columns(run / "bubble_events.csv");
  CHECK(events.at("event").size() == 1);
  CHECK(events.at("event").front() == "nucleated");
}

TEST_CASE("Bubble gas: the census sees the nuclei, the melt's gas is conserved to round-off",
          "[coating][quick]") {
  // The coating case, coarse (dx 50 um, nuclei 80 um), from 200 C (the TGA starts
  // converting) for 30 s: 18 nuclei, gas released into them, the ledger balanced.
  const auto dir = test_support::temp_dir("coating_mass");
  const fs::path run = dir / "layer";
  const auto r =
      generate_and_run(case_file("coating_expansion_2d"), run,
                       "--set spacing=5e-5 --set coating.nucleation.radius=8e-5 --set time.end=30 "
                       "--set time.output_interval=10" +
                           kFrom220C);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(count_events(run, "nucleated") == 18);
  const auto d = read_columns(run / "diagnostics.csv");
  const double converted = last_number(d.at("gas_converted_kg"));
  const double in_bubbles = last_number(d.at("gas_in_bubbles_kg"));
  CHECK(converted > 0);
  CHECK(in_bubbles > 0);
  for (const auto& e : d.at("gas_balance_error"))
    CHECK(std::fabs(std::stod(e)) < 1e-12);
  CHECK(last_number(d.at("expansion_ratio")) >= 1.0);
  // bubbles.csv: one row per bubble per output (t = 0, 10, 20, 30 s).
  const auto b = read_columns(run / "bubbles.csv");
  CHECK(b.at("bubble").size() == 18 * 4);
  // summary.json carries the coating's numbers.
  const std::string summary = test_support::read_file(run / "summary.json");
  CHECK_THAT(summary, ContainsSubstring("\"coating\": {\"expansion_ratio\""));
  CHECK_THAT(summary, ContainsSubstring("\"ghost_scale\""));
  CHECK_THAT(summary, ContainsSubstring("\"background_pressure_Pa\""));
  CHECK_THAT(summary, ContainsSubstring("\"balance_error\""));
}

TEST_CASE("Bubble gas: the 3-D coating's census sees its 27 nuclei and balances its gas",
          "[coating][quick]") {
  // cases/coating_expansion_3d as shipped (dx = R0 / 2: its top nuclei's caps are 2.45 dx,
  // above its film_rupture of 2; at a coarser dx they would vent at once), short (from 220 C
  // for 5 s): the nuclei of a 3-D lattice found by the census, gas converted into them, the
  // ledger balanced to round-off.
  const auto dir = test_support::temp_dir("coating_3d");
  const fs::path run = dir / "layer";
  const auto r = generate_and_run(case_file("coating_expansion_3d"), run,
                                  "--set time.end=5 --set time.output_interval=2.5" + kFrom220C);
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(count_events(run, "nucleated") == 27);
  const auto d = read_columns(run / "diagnostics.csv");
  CHECK(last_number(d.at("gas_converted_kg")) > 0);
  CHECK(last_number(d.at("bubbles")) == 27);
  // Round-off of the ledger: each step sums one contribution per melt particle, so its bound
  // is N eps relative (14,580 melt particles: 3.2e-12; measured 1.2e-12; the 2-D layer of
  // 2,688 stays below 1e-12).
  const double round_off = 14580 * std::numeric_limits<double>::epsilon();
  for (const auto& e : d.at("gas_balance_error"))
    CHECK(std::fabs(std::stod(e)) < round_off);
  CHECK(last_number(d.at("expansion_ratio")) >= 1.0);
  const auto b = read_columns(run / "bubbles.csv");
  CHECK(b.at("bubble").size() == 27 * 3); // at t = 0, 2.5 and 5 s
}

TEST_CASE("Bubble gas: a coating run is bit-identical on 1 and 2 threads",
          "[coating][threads][quick]") {
  // The census's colour and touch gathers run on threads, each node's and each bubble's sums
  // in a fixed order: the coarse layer from 220 C for 20 s gives the same files either way.
  const auto dir = test_support::temp_dir("coating_threads");
  std::map<int, std::vector<std::string>> files;
  for (const int threads : {1, 2}) {
    const fs::path run = dir / std::to_string(threads);
    const auto r = generate_and_run(
        case_file("coating_expansion_2d"), run,
        "--set spacing=5e-5 --set coating.nucleation.radius=8e-5 --set time.end=20 "
        "--set time.output_interval=10" +
            kFrom220C,
        "--threads " + std::to_string(threads) + " --fixed-threads");
    INFO(r.output);
    REQUIRE(r.status == 0);
    for (const char* name : {"diagnostics.csv", "bubbles.csv", "bubble_events.csv"})
      files[threads].push_back(test_support::read_file(run / name));
  }
  REQUIRE(files[1].size() == 3);
  CHECK(files[1][0].size() > 1000);
  for (std::size_t k = 0; k < 3; ++k)
    CHECK(files[1][k] == files[2][k]);
}

TEST_CASE("Bubble gas: a coating run restarted from its checkpoint is the uninterrupted run",
          "[coating][restart][quick]") {
  // The census's state (grid fields, each node's bubble, the bubbles and the gas's accounts,
  // the background pressure) is in the checkpoint: 60 steps of the coarse layer from 220 C,
  // run whole and as 25 + 35 with --restart, end with the same checkpoint and text outputs.
  const auto dir = test_support::temp_dir("coating_restart");
  const std::string sets = "--set spacing=5e-5 --set coating.nucleation.radius=8e-5 "
                           "--set time.output_interval=2" +
                           kFrom220C;
  std::map<std::string, std::vector<std::string>> files;
  for (const char* name : {"whole", "split"}) {
    const auto g = test_support::run(kGen + " '" + case_file("coating_expansion_2d").string() +
                                     "' -o '" + (dir / name).string() + "' " + sets);
    REQUIRE(g.status == 0);
  }
  const auto solve = [&](const char* name, const std::string& args) {
    const auto r =
        test_support::run(kSph + " '" + (dir / name).string() + "' --quiet --threads 1 " + args);
    INFO(r.output);
    REQUIRE(r.status == 0);
    return r.output;
  };
  solve("whole", "--steps 60");
  solve("split", "--steps 25");
  // A checkpoint whose census grid is not the run's (bubble_gas.grid edited since) is refused
  // with one line, and nothing is cut; restored, the same checkpoint continues.
  const fs::path params = dir / "split" / "params.yaml";
  const std::string text = test_support::read_file(params);
  const auto at = text.find("grid: 0.5,");
  REQUIRE(at != std::string::npos);
  test_support::write_file(params, text.substr(0, at) + "grid: 0.25," + text.substr(at + 10));
  const std::string diagnostics = test_support::read_file(dir / "split" / "diagnostics.csv");
  const auto refused =
      test_support::run(kSph + " '" + (dir / "split").string() + "' --quiet --restart");
  CHECK(refused.status == 2);
  CHECK_THAT(refused.output,
             ContainsSubstring("state.bin: checkpoint has a bubble-gas grid of 80 columns"));
  CHECK(test_support::read_file(dir / "split" / "diagnostics.csv") == diagnostics);
  test_support::write_file(params, text);
  CHECK_THAT(solve("split", "--steps 35 --restart"), ContainsSubstring("restarting at step 25"));
  for (const char* name : {"whole", "split"})
    for (const char* file :
         {"checkpoint/state.bin", "diagnostics.csv", "bubbles.csv", "bubble_events.csv"})
      files[name].push_back(test_support::read_file(dir / name / file));
  REQUIRE(files["whole"].size() == 4);
  CHECK(files["whole"][0].size() > 100000);
  CHECK(read_columns(dir / "whole" / "bubbles.csv").at("bubble").size() > 18 * 2);
  for (std::size_t k = 0; k < 4; ++k)
    CHECK(files["whole"][k] == files["split"][k]);
  // The gas went on being made after the restart.
  const auto d = read_columns(dir / "split" / "diagnostics.csv");
  CHECK(last_number(d.at("gas_converted_kg")) > std::stod(d.at("gas_converted_kg").at(25)));
}

TEST_CASE("The implicit viscous step's aggregation preconditioner: Jacobi's solution in fewer "
          "iterations",
          "[coating][viscosity][quick]") {
  // The coarse layer from 220 C, 60 steps, with each preconditioner: the solves stop at the same
  // relative residual (1e-8), so the runs agree to far below it, while the two-level
  // preconditioner needs a fraction of Jacobi's iterations (measured: 2,895 against 12,818; in
  // the shipped layer near its tear 60 against 2,213 a solve).
  const auto dir = test_support::temp_dir("coating_preconditioner");
  std::map<std::string, std::map<std::string, std::vector<std::string>>> runs;
  for (const char* pc : {"jacobi", "aggregation"}) {
    const fs::path run = dir / pc;
    const auto r = generate_and_run(case_file("coating_expansion_2d"), run,
                                    "--set spacing=5e-5 --set coating.nucleation.radius=8e-5 "
                                    "--set implicit_viscosity.preconditioner=" +
                                        std::string(pc) + kFrom220C,
                                    "--steps 60 --threads 1");
    INFO(r.output);
    REQUIRE(r.status == 0);
    runs[pc] = read_columns(run / "diagnostics.csv");
  }
  const auto total = [&](const char* pc) {
    double sum = 0;
    for (const auto& v : runs[pc].at("cg_iterations_viscous"))
      sum += std::stod(v);
    return sum;
  };
  INFO("iterations: Jacobi " << total("jacobi") << ", aggregation " << total("aggregation"));
  CHECK(total("jacobi") > 1000);
  CHECK(total("aggregation") < 0.5 * total("jacobi"));
  for (const char* column : {"time_s", "max_speed_m_s", "p_min_Pa", "p_max_Pa", "expansion_ratio",
                             "gas_in_bubbles_kg"}) {
    const double a = last_number(runs["jacobi"].at(column)),
                 b = last_number(runs["aggregation"].at(column));
    INFO(column << ": Jacobi " << a << ", aggregation " << b);
    CHECK(std::fabs(a - b) <= 1e-6 * std::fabs(a));
  }
}

TEST_CASE("Bubble gas: the census's volume of a void at rest is its lattice area",
          "[coating][quick]") {
  const auto dir = test_support::temp_dir("coating_census");
  for (const char* dx : {"4e-5", "2e-5"}) {
    const fs::path run = dir / dx;
    const auto r = generate_and_run(case_file("bubble_cell_2d"), run,
                                    std::string("--set spacing=") + dx, "--steps 1");
    INFO(r.output);
    REQUIRE(r.status == 0);
    const auto b = read_columns(run / "bubbles.csv");
    const double area = std::stod(b.at("area_m2").front());
    UNSCOPED_INFO("dx " << dx << ": census area " << area << " m^2, pi R0^2 " << M_PI * 4e-8);
    // Measured: +1.8 % (dx = R0 / 5), +0.6 % (R0 / 10): the void's lattice area.
    CHECK(std::fabs(area / (M_PI * 4e-8) - 1) < 0.03);
  }
}

TEST_CASE("Bubble gas: a film thinner than bubble_gas.film_rupture joins the voids either side",
          "[coating][quick]") {
  // The coarse coating (dx 50 um, nuclei 80 um on a 333 um lattice, rows at z = 0.17, 0.50
  // and 0.83 mm): the melt above the top row is 2 particle rows thick (0.90 to 1 mm), the films
  // between neighbours 3 rows. The census measures a film to within about one node step
  // (dx / 2), so each threshold sits half a spacing from the films it must or must not break.
  const auto dir = test_support::temp_dir("coating_rupture");
  struct Expect {
    const char* rupture;
    std::size_t bubbles;
  };
  for (const Expect& e : {Expect{"0", 18}, Expect{"1.5", 18}, Expect{"2.5", 12}, Expect{"5", 0}}) {
    const fs::path run = dir / e.rupture;
    const auto r = generate_and_run(case_file("coating_expansion_2d"), run,
                                    "--set spacing=5e-5 --set coating.nucleation.radius=8e-5 "
                                    "--set bubble_gas.film_rupture=" +
                                        std::string(e.rupture),
                                    "--steps 1 --no-vtu");
    INFO("film_rupture " << e.rupture << "\n" << r.output);
    REQUIRE(r.status == 0);
    const auto b = read_columns(run / "bubbles.csv");
    std::size_t at_start = 0;
    double highest = 0;
    if (b.count("time_s"))
      for (std::size_t k = 0; k < b.at("time_s").size(); ++k)
        if (std::stod(b.at("time_s")[k]) == 0) {
          ++at_start;
          highest = std::max(highest, std::stod(b.at("centroid_z_m")[k]));
        }
    CHECK(at_start == e.bubbles);
    // At 2.5 dx the top row has opened to the atmosphere: the bubbles left are the lower two.
    if (e.bubbles == 12) CHECK(highest < 6e-4);
    const auto d = read_columns(run / "diagnostics.csv");
    for (const auto& error : d.at("gas_balance_error"))
      CHECK(std::fabs(std::stod(error)) < 1e-12);
  }
}

TEST_CASE("Bubble gas: a ruptured film does not heal", "[coating][physics]") {
  // The coarse coating held at 300 C for 100 s, with the shipped film_rupture (2 dx): the top
  // row bursts through its thinning cap (about 50 s), then neighbours coalesce (84 s on). A
  // film left near the threshold must not close again: no bubble splits, no void reopens, and
  // the gas vented and pooled balances to round-off.
  const auto dir = test_support::temp_dir("coating_heal");
  const fs::path run = dir / "hot";
  const auto r =
      generate_and_run(case_file("coating_expansion_2d"), run,
                       "--set spacing=5e-5 --set coating.nucleation.radius=8e-5 --set time.end=100 "
                       "--set time.output_interval=50 --set thermal.initial_temperature=300 "
                       "--set thermal.walls.start=300 --set thermal.quasi_steady.top.start=300",
                       "--no-vtu");
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::map<std::string, int> count;
  const auto events = read_columns(run / "bubble_events.csv");
  for (const auto& e : events.at("event"))
    ++count[e];
  CHECK(count["nucleated"] == 18);
  CHECK(count["burst"] >= 1);
  CHECK(count["coalescence"] >= 1);
  CHECK(count["split"] == 0);
  CHECK(count["opened"] == 0);
  const auto d = read_columns(run / "diagnostics.csv");
  CHECK(last_number(d.at("gas_vented_kg")) > 0);
  for (const auto& e : d.at("gas_balance_error"))
    CHECK(std::fabs(std::stod(e)) < 1e-12);
}

TEST_CASE("Coating bad input: one line, exit 2, nothing written", "[coating][bad-input][quick]") {
  const auto dir = test_support::temp_dir("coating_bad");
  const fs::path tga = dir / "falling.csv";
  test_support::write_file(tga, "temperature_C,fraction_converted\n20,0\n300,0.2\n400,0.1\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--set coating.nucleation.density=1e9", "smaller than 2 particle spacings"},
      {"--set coating.dft=5e-5", "below 4 particle spacings"},
      {"--set coating.nucleation.density=1", "leaves no site"},
      {"--set coating.nucleation.radius=2e-5", "below 1.5 particle spacings"},
      {"--set bubble_gas.tga_table=" + tga.string(), "never decreases"},
  };
  int k = 0;
  for (const auto& [sets, message] : cases) {
    const fs::path run = dir / ("run" + std::to_string(k++));
    const auto r = test_support::run(kGen + " '" + case_file("coating_expansion_2d").string() +
                                     "' -o '" + run.string() + "' " + sets);
    INFO(sets << "\n" << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, ContainsSubstring(message));
    CHECK(!fs::exists(run));
  }
}

TEST_CASE("A creeping melt's Mach check uses the viscous speed, dp L / (4 eta)",
          "[coating][quick]") {
  // bubble_cell_resolved_2d: 2 atm of gas at c0 3.18 m/s would be Mach 1.15 inertially; in the
  // 1000 Pa s melt it drives 0.08 m/s (Mach 0.025), and the run is accepted.
  const auto dir = test_support::temp_dir("coating_mach");
  const auto r = generate_and_run(case_file("bubble_cell_resolved_2d"), dir / "resolved",
                                  "--set spacing=4e-5", "--steps 2 --no-vtu");
  INFO(r.output);
  CHECK(r.status == 0);
}

TEST_CASE("Bubble gas in 3-D: one spherical cell grows as Amon & Denson's within 10 %",
          "[coating][physics]") {
  // cases/bubble_cell_3d (dx = R0 / 5) to 7.5 ms, the growth's first half. Measured:
  // +0.05 % at 2.5 ms, -0.7 % at 5 ms (docs/coating-expansion.md has the whole run).
  const auto dir = test_support::temp_dir("coating_cell_3d");
  const fs::path run = dir / "cell";
  const auto r = generate_and_run(case_file("bubble_cell_3d"), run, "--set time.end=0.0075");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::vector<double> differences = cell_differences(run, 3);
  REQUIRE(differences.size() >= 3);
  CHECK(largest_magnitude(differences) < 0.10);
  CHECK(read_columns(run / "bubbles.csv").count("volume_m3") == 1);
}
