// intusph-sph physics and behaviour: side by side with the original SPHysics 2-D, the
// hydrostatic tank (2-D and coarse 3-D), the dam-break front against Koshizuka & Oka,
// conservation in a periodic box, bit-for-bit restart, and failures that name their cause.
#include "gen/case_spec.hpp"
#include "gen/geometry.hpp"
#include "sph/io/params.hpp"
#include "sph/io/sphysics_format.hpp"
#include "sph/io/vtu_io.hpp"
#include "sph/physics/kernels.hpp"
#include "sph/solver/breakdown_checks.hpp"
#include "sph/solver/run_input.hpp"
#include "sph/solver/solver.hpp"
#include "sph/solver/thread_tuner.hpp"
#include "test_support.hpp"

#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/generators/catch_generators.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using namespace intusph;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::WithinRel;

namespace {

const std::string kSph = std::string(INTUSPH_SPH_EXE);
const std::string kGen = std::string(INTUSPH_GEN_EXE);

fs::path source(const std::string& relative) {
  return fs::path(INTUSPH_SOURCE_DIR) / relative;
}

std::string read_text(const fs::path& file) {
  return test_support::read_file(file);
}

// A case file with some of its text replaced (coarser spacing for the test suite).
fs::path variant(const std::string& case_name,
                 const std::vector<std::pair<std::string, std::string>>& edits,
                 const fs::path& dir) {
  std::string text = read_text(source("cases/" + case_name + "/case.yaml"));
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  }
  const fs::path file = dir / (case_name + ".yaml");
  test_support::write_file(file, text);
  return file;
}

void generate(const fs::path& case_file, const fs::path& run, const std::string& extra = "") {
  const auto r =
      test_support::run(kGen + " '" + case_file.string() + "' -o '" + run.string() + "' " + extra);
  INFO(r.output);
  REQUIRE(r.status == 0);
}

test_support::CommandResult solve(const fs::path& run, const std::string& options) {
  return test_support::run(kSph + " '" + run.string() + "' --quiet " + options);
}

// PVD entries (time, file) of a run.
std::vector<std::pair<double, fs::path>> snapshots(const fs::path& run) {
  std::vector<std::pair<double, fs::path>> out;
  const std::string text = read_text(run / "output" / "particles.pvd");
  const std::regex entry("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), entry);
       it != std::sregex_iterator(); ++it)
    out.emplace_back(std::stod((*it)[1]), run / "output" / (*it)[2].str());
  return out;
}

std::vector<std::vector<double>> read_columns(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::vector<double> row;
    double v;
    while (f >> v)
      row.push_back(v);
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

// Largest fluid position difference (2-D rows x z ...) between two SPHysics PART files.
double max_position_difference(const fs::path& a, const fs::path& b, std::size_t first_fluid) {
  const auto ra = read_columns(a), rb = read_columns(b);
  REQUIRE(ra.size() == rb.size());
  double worst = 0;
  for (std::size_t i = first_fluid; i < ra.size(); ++i)
    worst = std::max(worst, std::hypot(ra[i][0] - rb[i][0], ra[i][1] - rb[i][1]));
  return worst;
}

// A field of RUNDIR/summary.json as text (a JSON string without its quotes, or a number).
std::string summary_field(const fs::path& run, const std::string& key) {
  const std::string text = read_text(run / "summary.json");
  std::smatch m;
  if (std::regex_search(text, m, std::regex("\"" + key + "\": (\"([^\"]*)\"|[-0-9.e+]+)")))
    return m[2].matched ? m[2].str() : m[1].str();
  return "<missing>";
}

// Time-averaged pressure error against rho0 g (H - z), in layers of the water column, as a
// fraction of rho0 g H. The kernel support 2h next to the floor (dynamic boundary layer) and
// below the free surface (truncated kernel) is left out: SPH does not claim the hydrostatic
// pressure there.
double hydrostatic_error(const fs::path& run, int dimension, double H, double h, double t_from) {
  const int layers = 8;
  const double lo = 2 * h, hi = H - 2 * h;
  std::vector<double> sum(layers, 0.0), count(layers, 0.0);
  const double g = 9.81, rho0 = 1000.0;
  for (const auto& [t, file] : snapshots(run)) {
    if (t < t_from) continue;
    const ParticleSet p = read_particles_vtu(file.string(), dimension);
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != 0 || p.z[i] < lo || p.z[i] > hi) continue;
      const int k = std::min(layers - 1, static_cast<int>((p.z[i] - lo) / (hi - lo) * layers));
      sum[k] += p.p[i] - rho0 * g * (H - p.z[i]);
      count[k] += 1;
    }
  }
  double worst = 0;
  for (int k = 0; k < layers; ++k) {
    REQUIRE(count[k] > 0);
    worst = std::max(worst, std::fabs(sum[k] / count[k]) / (rho0 * g * H));
  }
  return worst;
}

} // namespace

TEST_CASE("Side by side with the original SPHysics 2-D (Case 1 variants)", "[sph][reference]") {
  const fs::path root = fs::path(INTUSPH_REFERENCE_DIR) / "sphysics2d";
  const auto dir = test_support::temp_dir("sph-ref");
  // The same tolerances in both precisions (the original is REAL*4).
  const std::string precision = GENERATE("double", "float");
  for (const char* dataset :
       {"case1_dambreak", "case1_cubic_shepard", "case1_symplectic_laminar"}) {
    SECTION(dataset) {
      INFO("precision " << precision);
      const fs::path run = dir / (std::string(dataset) + "_" + precision);
      const auto g =
          test_support::run(kGen + " --from-sphysics '" + (root / dataset / "Case1.txt").string() +
                            "' -o '" + run.string() + "' --format sphysics");
      REQUIRE(g.status == 0);
      const auto r = solve(run, "--sphysics-output --no-vtu --precision " + precision);
      INFO(r.output);
      REQUIRE(r.status == 0);
      // The original is single precision; the first output agrees to round-off growth
      // (measured 1.1e-6..2.6e-6 m) and t = 0.1 s to 1e-4 of the 4 m box (measured
      // 4.8e-6..6.8e-6 m).
      const fs::path first = test_support::plain_copy(root / dataset / "PART_0001", run),
                     last = test_support::plain_copy(root / dataset / "EPART", run);
      CHECK(max_position_difference(run / "sphysics" / "PART_0001", first, 801) < 1.0e-5);
      CHECK(max_position_difference(run / "sphysics" / "EPART", last, 801) < 1.0e-4 * 4.0);
      // Same clock: PART times and the final time as the original's DT file.
      const auto ours = read_columns(run / "sphysics" / "DT"),
                 theirs = read_columns(root / dataset / "DT");
      REQUIRE(ours.size() >= 2);
      CHECK(std::fabs(ours[0][0] - theirs[0][0]) < 1e-6);
      CHECK(std::fabs(ours.back()[0] - theirs.back()[0]) < 2e-4);
    }
  }
}

TEST_CASE("Hydrostatic tank 2-D: p = rho0 g (H - z) within 2 % after settling", "[sph][physics]") {
  const std::string precision = GENERATE("double", "float");
  INFO("precision " << precision);
  const auto dir = test_support::temp_dir("hydro2d-" + precision);
  const fs::path file = variant("hydrostatic_tank_2d", {{"spacing: 0.01", "spacing: 0.02"}}, dir);
  generate(file, dir / "run");
  const auto r = solve(dir / "run", "--precision " + precision);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const double error = hydrostatic_error(dir / "run", 2, 0.5, 1.3 * 0.02, 1.5);
  UNSCOPED_INFO("worst layer error " << error);
  CHECK(error < 0.02);
}

TEST_CASE("Hydrostatic tank 3-D (coarse): p = rho0 g (H - z) within 2 % after settling",
          "[sph][physics]") {
  const auto dir = test_support::temp_dir("hydro3d");
  const fs::path file = variant("hydrostatic_tank_3d", {{"spacing: 0.01", "spacing: 0.0125"}}, dir);
  generate(file, dir / "run");
  const auto r = solve(dir / "run", "");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const double error = hydrostatic_error(dir / "run", 3, 0.2, 1.3 * 0.0125, 1.0);
  UNSCOPED_INFO("worst layer error " << error);
  CHECK(error < 0.02);
}

TEST_CASE("Dam-break front against Koshizuka & Oka (1996)", "[sph][physics]") {
  const fs::path data =
      fs::path(INTUSPH_REFERENCE_DIR) / "experimental" / "dambreak_front_koshizuka_oka_1996.csv";
  const auto dir = test_support::temp_dir("dambreak");
  const auto g = test_support::run(kGen + " --from-sphysics '" +
                                   source("cases/dambreak_2d/Case1.txt").string() + "' -o '" +
                                   (dir / "run").string() + "'");
  REQUIRE(g.status == 0);
  const auto r = solve(dir / "run", "--end 0.72");
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::vector<double> times, fronts;
  for (const auto& [t, file] : snapshots(dir / "run")) {
    const ParticleSet p = read_particles_vtu(file.string(), 2);
    std::vector<double> x;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == 0) x.push_back(p.x[i]);
    std::sort(x.begin(), x.end());
    times.push_back(t);
    fronts.push_back((x[x.size() - 1] + x[x.size() - 2] + x[x.size() - 3]) / 3.0); // leading three
  }
  double worst = 0;
  std::ifstream in(data);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    const double front = std::stod(line.substr(line.find(',') + 1));
    if (t > 0.7) continue;
    std::size_t k = 1;
    while (k + 1 < times.size() && times[k] < t)
      ++k;
    const double ours = fronts[k - 1] + (fronts[k] - fronts[k - 1]) * (t - times[k - 1]) /
                                            (times[k] - times[k - 1]);
    worst = std::max(worst, std::fabs(ours - front));
  }
  UNSCOPED_INFO("worst front difference " << worst << " m");
  // Published SPH runs stay within about 0.1-0.2 m of these read-off-a-plot data.
  CHECK(worst < 0.15);
}

TEST_CASE("Periodic box conserves mass exactly and momentum to round-off",
          "[sph][conservation][quick]") {
  const auto dir = test_support::temp_dir("periodic");
  // Without shifting: its first-order velocity correction does not conserve momentum.
  generate(variant("taylor_green_2d", {{"shifting:", "#shifting:"}}, dir), dir / "run");
  const auto r = solve(dir / "run", "--steps 60 --no-vtu");
  REQUIRE(r.status == 0);
  std::ifstream in(dir / "run" / "diagnostics.csv");
  std::string header, first, line, last;
  std::getline(in, header);
  std::getline(in, first);
  while (std::getline(in, line))
    last = line;
  auto field = [](const std::string& row, int k) {
    std::stringstream s(row);
    std::string cell;
    for (int i = 0; i <= k; ++i)
      std::getline(s, cell, ',');
    return cell;
  };
  CHECK(field(first, 6) == field(last, 6)); // total_mass, printed to 12 digits
  RunInput input = load_run((dir / "run").string());
  double px = 0, pz = 0, scale = 0;
  for (std::size_t i = 0; i < input.particles.size(); ++i) {
    px += input.particles.mass[i] * input.particles.u[i];
    pz += input.particles.mass[i] * input.particles.w[i];
    scale += input.particles.mass[i] * std::hypot(input.particles.u[i], input.particles.w[i]);
  }
  CHECK(std::fabs(px) < 1e-12 * scale); // initial state: symmetric field
  const auto r2 = solve(dir / "run", "--steps 60");
  REQUIRE(r2.status == 0);
  const auto snaps = snapshots(dir / "run");
  REQUIRE_FALSE(snaps.empty());
  const ParticleSet q = read_particles_vtu(snaps.back().second.string(), 2);
  double qx = 0, qz = 0, qscale = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    qx += q.mass[i] * q.u[i];
    qz += q.mass[i] * q.w[i];
    qscale += q.mass[i] * std::hypot(q.u[i], q.w[i]);
  }
  CHECK(std::fabs(qx) < 1e-12 * qscale);
  CHECK(std::fabs(qz) < 1e-12 * qscale);
}

// Fit of ln |u| = ln sqrt(KE) against t over the whole run (1 s, the velocity falls to 45 %).
TEST_CASE("Taylor-Green vortex, Re = 100: velocity decays at 8 pi^2 / Re within 5 %",
          "[sph][physics]") {
  const std::string precision = GENERATE("double", "float");
  INFO("precision " << precision);
  const auto dir = test_support::temp_dir("taylor_green-" + precision);
  generate(source("cases/taylor_green_2d/case.yaml"), dir / "run");
  const auto r = solve(dir / "run", "--no-vtu --precision " + precision);
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::ifstream in(dir / "run" / "diagnostics.csv");
  std::string line;
  std::getline(in, line); // the header: every column with its unit
  CHECK(line == "step,time_s,dt_s,dt_limit,dt_force_s,dt_sound_viscous_s,total_mass_kg,kinetic_"
                "energy_J,potential_energy_J,max_speed_m_s,rho_min_kg_m3,rho_max_kg_m3,p_min_Pa,p_"
                "max_Pa,fluid,boundary,inactive,inserted_particles,inserted_mass_kg");
  double n = 0, st = 0, sy = 0, stt = 0, sty = 0, t_end = 0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<std::string> cells;
    for (std::string cell; std::getline(row, cell, ',');)
      cells.push_back(cell);
    REQUIRE(cells.size() > 7);
    const double t = std::stod(cells[1]), y = 0.5 * std::log(std::stod(cells[7]));
    n += 1, st += t, sy += y, stt += t * t, sty += t * y, t_end = t;
  }
  REQUIRE(t_end > 0.99);
  const double rate = -(n * sty - st * sy) / (n * stt - st * st);
  const double theory = 8.0 * M_PI * M_PI / 100.0;
  UNSCOPED_INFO("velocity decay rate " << rate << " 1/s, theory " << theory);
  CHECK(std::fabs(rate / theory - 1.0) < 0.05);
}

TEST_CASE("A restarted run is bit-for-bit the uninterrupted run", "[sph][restart][quick]") {
  const std::string precision = GENERATE("double", "float");
  INFO("precision " << precision);
  const std::string with = " --precision " + precision;
  const auto dir = test_support::temp_dir("restart-" + precision);
  generate(source("cases/taylor_green_2d/case.yaml"), dir / "a");
  generate(source("cases/taylor_green_2d/case.yaml"), dir / "b");
  REQUIRE(solve(dir / "a", "--end 0.03 --checkpoint-every 1" + with).status == 0);
  REQUIRE(solve(dir / "b", "--end 0.03 --steps 25 --checkpoint-every 1" + with).status == 0);
  CHECK(summary_field(dir / "b", "exit_reason") == "step limit");
  CHECK(summary_field(dir / "b", "steps") == "25");
  // A checkpoint continues in its own precision only.
  const std::string other = precision == "float" ? "double" : "float";
  const auto mixed = solve(dir / "b", "--end 0.03 --restart --precision " + other);
  CHECK(mixed.status == 2);
  CHECK_THAT(mixed.output, ContainsSubstring("was written in " + precision +
                                             " precision; restart with the same precision"));
  const auto r = solve(dir / "b", "--end 0.03 --restart --checkpoint-every 1" + with);
  INFO(r.output);
  REQUIRE(r.status == 0);
  // summary.json: what ran and how it ended, for scripts.
  CHECK(summary_field(dir / "b", "exit_reason") == "finished");
  CHECK(summary_field(dir / "b", "case") == "taylor_green_2d");
  CHECK(summary_field(dir / "b", "steps") == summary_field(dir / "a", "steps"));
  CHECK(std::stod(summary_field(dir / "b", "physical_time_s")) >= 0.03);
  CHECK(std::stod(summary_field(dir / "b", "particle_steps_per_s")) > 0);
  // The loop's time apart from the final output, and the first step apart from the loop.
  const double wall = std::stod(summary_field(dir / "b", "wall_time_s"));
  const double loop = std::stod(summary_field(dir / "b", "loop_wall_time_s"));
  const double first = std::stod(summary_field(dir / "b", "first_step_wall_time_s"));
  const double output = std::stod(summary_field(dir / "b", "final_output_wall_time_s"));
  CHECK(loop <= wall);
  CHECK(first > 0);
  CHECK(first <= loop);
  CHECK_THAT(loop + output, WithinRel(wall, 1e-3));
  const double pairs = std::stod(summary_field(dir / "b", "pair_interactions"));
  CHECK(pairs > 0);
  CHECK_THAT(std::stod(summary_field(dir / "b", "pair_interactions_per_s")),
             WithinRel(pairs / loop, 1e-4));
  CHECK(std::stod(summary_field(dir / "b", "steady_pair_interactions_per_s")) > 0);
  CHECK(std::stod(summary_field(dir / "b", "steady_particle_steps_per_s")) > 0);
  CHECK(summary_field(dir / "b", "version") != "<missing>");
  CHECK(summary_field(dir / "b", "commit") != "<missing>");
  CHECK(read_text(dir / "a" / "checkpoint" / "state.bin") ==
        read_text(dir / "b" / "checkpoint" / "state.bin"));
  CHECK(read_text(dir / "a" / "diagnostics.csv") == read_text(dir / "b" / "diagnostics.csv"));
  CHECK(read_text(dir / "a" / "output" / "particles.pvd") ==
        read_text(dir / "b" / "output" / "particles.pvd"));
}

TEST_CASE("The precision of the case reaches the solver, and --precision overrides it",
          "[sph][precision][quick]") {
  const auto dir = test_support::temp_dir("precision");
  REQUIRE(test_support::run(kGen + " '" + source("cases/taylor_green_2d/case.yaml").string() +
                            "' --set precision=float -o '" + (dir / "run").string() + "'")
              .status == 0);
  CHECK_THAT(read_text(dir / "run" / "params.yaml"), ContainsSubstring("precision: float"));
  REQUIRE(solve(dir / "run", "--steps 2 --no-vtu").status == 0);
  CHECK(summary_field(dir / "run", "precision") == "float");
  REQUIRE(solve(dir / "run", "--steps 2 --no-vtu --precision double").status == 0);
  CHECK(summary_field(dir / "run", "precision") == "double");
  const auto bad = solve(dir / "run", "--steps 2 --precision half");
  CHECK(bad.status == 2);
  CHECK_THAT(bad.output, ContainsSubstring("--precision"));
}

TEST_CASE("Run-time ISA dispatch: the AVX2 build where the CPU runs it; INTUSPH_ISA chooses",
          "[sph][isa][quick]") {
  const auto dir = test_support::temp_dir("isa");
  for (const char* name : {"baseline", "chosen"})
    REQUIRE(test_support::run(kGen + " '" + source("cases/taylor_green_2d/case.yaml").string() +
                              "' -o '" + (dir / name).string() + "'")
                .status == 0);
  const auto baseline =
      test_support::run("INTUSPH_ISA=baseline " + kSph + " '" + (dir / "baseline").string() +
                        "' --quiet --no-vtu --steps 30");
  REQUIRE(baseline.status == 0);
  CHECK(summary_field(dir / "baseline", "isa") == "x86-64");
  REQUIRE(solve(dir / "chosen", "--no-vtu --steps 30").status == 0);
  const std::string chosen = summary_field(dir / "chosen", "isa");
  UNSCOPED_INFO("this CPU runs the " << chosen << " build");
  CHECK((chosen == "x86-64" || chosen == "x86-64-v3"));
  // The same physics: the builds differ only in how the sums are grouped (and FMA rounding).
  CHECK(summary_field(dir / "chosen", "steps") == summary_field(dir / "baseline", "steps"));
  CHECK(std::stod(summary_field(dir / "chosen", "physical_time_s")) ==
        Catch::Approx(std::stod(summary_field(dir / "baseline", "physical_time_s"))).epsilon(1e-9));
  const auto bad = test_support::run("INTUSPH_ISA=avx9000 " + kSph + " '" +
                                     (dir / "baseline").string() + "' --quiet --steps 1");
  CHECK(bad.status == 2);
  CHECK_THAT(bad.output, ContainsSubstring("INTUSPH_ISA: expected baseline or x86-64-v3"));
}

TEST_CASE("One and two threads give the same run, bit for bit, in both precisions",
          "[sph][threads]") {
  // Bubble growth with gas insertion, shifting and surface tension: every pass of the solver.
  const std::string precision = GENERATE("double", "float");
  INFO("precision " << precision);
  const auto dir = test_support::temp_dir("threads-" + precision);
  for (const char* threads : {"1", "2"}) {
    generate(source("cases/bubble_growth_2d_dxR020/case.yaml"), dir / threads);
    // (held: the thread tuner could otherwise run some of the steps on one thread)
    const auto r = solve(dir / threads, std::string("--end 0.004 --fixed-threads --threads ") +
                                            threads + " --precision " + precision);
    INFO(r.output);
    REQUIRE(r.status == 0);
  }
  for (const char* file : {"diagnostics.csv", "bubble.csv", "checkpoint/state.bin"})
    CHECK(read_text(dir / "1" / file) == read_text(dir / "2" / file));
}

TEST_CASE("A corrupt or truncated checkpoint is refused with one line, never a crash",
          "[sph][restart][bad-input][quick]") {
  const auto dir = test_support::temp_dir("corrupt-checkpoint");
  generate(source("cases/taylor_green_2d/case.yaml"), dir / "run");
  REQUIRE(solve(dir / "run", "--end 0.03 --steps 5 --no-vtu").status == 0);
  const fs::path state = dir / "run" / "checkpoint" / "state.bin";
  const std::string good = read_text(state),
                    diagnostics = read_text(dir / "run" / "diagnostics.csv");
  REQUIRE(good.size() > 1000);
  const auto restart_with = [&](const std::string& bytes) {
    std::ofstream(state, std::ios::binary) << bytes;
    return solve(dir / "run", "--end 0.03 --restart --no-vtu");
  };
  // One flipped byte anywhere: the header, the counters, the sizes, the id array (whose
  // corruption once gave a SIGSEGV), the positions, the CRC itself.
  int k = 0;
  for (const std::size_t at :
       {std::size_t{0}, std::size_t{9}, std::size_t{20}, std::size_t{60}, std::size_t{100},
        good.size() / 2, good.size() - 200, good.size() - 1}) {
    std::string bad = good;
    bad[at] = static_cast<char>(bad[at] ^ 0x5a);
    const auto r = restart_with(bad);
    INFO("byte " << at << ": " << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, ContainsSubstring("intusph-sph: error: ") &&
                             ContainsSubstring("state.bin: checkpoint"));
    ++k;
  }
  // Truncated, and with a huge particle count in its size field.
  auto r = restart_with(good.substr(0, good.size() / 3));
  CHECK(r.status == 2);
  CHECK_THAT(r.output, ContainsSubstring("state.bin: checkpoint"));
  std::string huge = good;
  for (std::size_t b = 12; b < 20; ++b)
    huge[b] = static_cast<char>(0x7f);
  r = restart_with(huge);
  CHECK(r.status == 2);
  // The run's outputs were not touched by any of the refusals.
  CHECK(read_text(dir / "run" / "diagnostics.csv") == diagnostics);
  // And the good checkpoint still restarts.
  r = restart_with(good);
  INFO(r.output);
  CHECK(r.status == 0);
}

TEST_CASE("Bad run input gives one line and exit status 2", "[sph][bad-input][quick]") {
  const auto dir = test_support::temp_dir("sph-bad");
  auto r = solve(dir / "missing", "");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, ContainsSubstring("run directory not found"));
  generate(source("cases/hydrostatic_tank_2d/case.yaml"), dir / "run");
  const std::string vtu = read_text(dir / "run" / "particles.vtu");
  test_support::write_file(dir / "run" / "particles.vtu", vtu.substr(0, vtu.size() / 2));
  r = solve(dir / "run", "--steps 1");
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, ContainsSubstring("particles.vtu"));
  // A phase id the parameters do not define.
  generate(source("cases/static_bubble_water_air_2d_dxR025/case.yaml"), dir / "two");
  std::string params = read_text(dir / "two" / "params.yaml");
  const auto air = params.find("  - name: air");
  REQUIRE(air != std::string::npos);
  const auto next = params.find("surface_tension:");
  params.erase(air, next - air);
  params = std::regex_replace(params, std::regex("surface_tension:\n(  - [^\n]*\n)+"),
                              "surface_tension: []\n");
  params = std::regex_replace(params, std::regex("track_bubble: \\{phase: air\\}\n"), "");
  test_support::write_file(dir / "two" / "params.yaml", params);
  r = solve(dir / "two", "--steps 1");
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, ContainsSubstring("has phase id 1"));
}

TEST_CASE("A run that blows up names particle, step and field and keeps the last good state",
          "[sph][bad-input][quick]") {
  const auto dir = test_support::temp_dir("sph-blowup");
  const fs::path file = variant(
      "hydrostatic_tank_2d",
      {{"spacing: 0.01", "spacing: 0.02"},
       {"dt_initial: 1.0e-5, cfl: 0.2", "dt_initial: 2.0e-2, variable_dt: false, cfl: 0.2"}},
      dir);
  generate(file, dir / "run");
  const auto r = solve(dir / "run", "");
  INFO(r.output);
  CHECK(r.status == 3);
  CHECK_THAT(r.output, ContainsSubstring("intusph-sph: run stopped: step "));
  CHECK_THAT(r.output, ContainsSubstring("particle "));
  CHECK(fs::exists(dir / "run" / "output" / "last_good.vtu"));
  CHECK(summary_field(dir / "run", "exit_reason") == "broke down");
  CHECK_THAT(summary_field(dir / "run", "message"), ContainsSubstring("particle "));
  CHECK(summary_field(dir / "run", "last_good_time_s") ==
        summary_field(dir / "run", "physical_time_s")); // the state restored and written
}

TEST_CASE("A particle that left the domain and a time step below its floor are breakdowns",
          "[sph][bad-input][quick]") {
  // The last two of the breakdown checks that end a run through the same path as the
  // blow-ups above (last_good.vtu and summary.json, tested there end to end): here the
  // checks alone, on the tank's own parameters. A particle leaves only a run that has
  // already blown up, which the speed and density checks catch first, and no stable case
  // reaches the floor, so neither is reachable end to end from a sane start.
  const auto dir = test_support::temp_dir("sph-breakdown-checks");
  generate(source("cases/hydrostatic_tank_2d/case.yaml"), dir / "run");
  const Params prm = read_params((dir / "run" / "params.yaml").string());
  const PhaseTable phases(prm.phases);
  ParticleState<2> s;
  s.resize(3);
  const std::array<int, 2> axes = {0, 2};
  for (std::size_t i = 0; i < 3; ++i) {
    for (int d = 0; d < 2; ++d) {
      const auto a = static_cast<std::size_t>(axes[static_cast<std::size_t>(d)]);
      const double fraction = i == 0 ? 0.5 : i == 1 ? 0.0 : 1.0; // fluid in the middle, walls
      s.x[d][i] = prm.domain_min[a] + fraction * (prm.domain_max[a] - prm.domain_min[a]);
      s.v[d][i] = 0.0;
    }
    s.rho[i] = prm.phases[0].rho0, s.p[i] = 0.0, s.mass[i] = prm.phases[0].particle_mass;
    s.kind[i] = i == 0 ? kFluid : kFixedBoundary;
    s.phase[i] = 0, s.id[i] = static_cast<std::int64_t>(i);
  }
  const BreakdownChecks<2> checks(prm, phases, s, axes, false);
  const double floor = dt_floor(prm);
  CHECK(checks.find_breakdown(s, 7, 2.0 * floor, DtLimit::Force).empty());
  CHECK_THAT(checks.find_breakdown(s, 7, 0.5 * floor, DtLimit::Force),
             ContainsSubstring("step 7: time step") && ContainsSubstring("fell below the floor") &&
                 ContainsSubstring("limited by"));
  s.x[1][0] = prm.domain_max[2] + 10.0 * (prm.domain_max[2] - prm.domain_min[2]);
  CHECK_THAT(checks.find_breakdown(s, 7, 2.0 * floor, DtLimit::Force),
             ContainsSubstring("step 7: particle 0 left the domain (position z = "));
}

TEST_CASE("A finite blow-up is caught by the density and speed checks, naming phase and field",
          "[sph][bad-input][quick]") {
  // A periodic Taylor-Green box stepped far beyond its stability limit: once it reached a
  // density of -7e18 and 5e15 m/s and exited 0, with every value still finite.
  const auto dir = test_support::temp_dir("sph-finite-blowup");
  const fs::path file = variant(
      "taylor_green_2d",
      {{"dt_initial: 1.0e-5, cfl: 0.2", "dt_initial: 5.0e-3, variable_dt: false, cfl: 0.2"},
       {"amplitude: 1.0", "amplitude: 4.0"},
       {"shifting: {coefficient: 2, low_velocity_floor: 0.2, concentration_gradient: sum}", ""}},
      dir);
  generate(file, dir / "run");
  const auto r = solve(dir / "run", "--end 0.5 --no-vtu");
  INFO(r.output);
  CHECK(r.status == 3);
  CHECK_THAT(r.output, ContainsSubstring("(phase water) has density") ||
                           ContainsSubstring("(phase water) moves at"));
  CHECK_THAT(r.output, ContainsSubstring("breakdown_checks"));
  CHECK(summary_field(dir / "run", "exit_reason") == "broke down");
  CHECK(fs::exists(dir / "run" / "output" / "last_good.vtu")); // even with --no-vtu
  // The bounds are the case's to set, within their meaning.
  const fs::path bad =
      variant("taylor_green_2d",
              {{"gravity: [0, 0]", "gravity: [0, 0]\nbreakdown_checks: {density_min: 1.5}"}}, dir);
  const auto g =
      test_support::run(kGen + " '" + bad.string() + "' -o '" + (dir / "bad").string() + "'");
  CHECK(g.status == 2);
  CHECK_THAT(g.output,
             ContainsSubstring("breakdown_checks.density_min") &&
                 ContainsSubstring("expected a value in (0, 1) (smallest liquid density"));
}

TEST_CASE("Density summation (thesis 5.30) recovers rho0 on a periodic lattice",
          "[sph][physics][quick]") {
  const auto dir = test_support::temp_dir("summation");
  const fs::path file = variant("taylor_green_2d",
                                {{"initial_velocity: {type: taylor_green, amplitude: 1.0}\n", ""},
                                 {"shifting:", "#shifting:"},
                                 {"time:", "continuity: summation\ntime:"}},
                                dir);
  generate(file, dir / "run");
  REQUIRE(solve(dir / "run", "--steps 2 --no-vtu").status == 0);
  std::ifstream in(dir / "run" / "diagnostics.csv");
  std::string line, last;
  while (std::getline(in, line))
    last = line;
  std::stringstream row(last);
  std::vector<std::string> cells;
  for (std::string cell; std::getline(row, cell, ',');)
    cells.push_back(cell);
  REQUIRE(cells.size() > 11);
  // Expected: rho0 times the lattice sum of the 2-D Wendland kernel, W dx^2 summed over the
  // square lattice, h = 2 dx (the kernel's discrete sum is not exactly 1).
  const double h = 2.0, pi = 3.14159265358979323846;
  double lattice_sum = 0;
  for (int i = -4; i <= 4; ++i)
    for (int j = -4; j <= 4; ++j) {
      const double q = std::hypot(i, j) / h;
      if (q < 2) lattice_sum += 7.0 / (4.0 * pi * h * h) * std::pow(1 - q / 2, 4) * (2 * q + 1);
    }
  UNSCOPED_INFO("lattice sum " << lattice_sum);
  CHECK(std::fabs(std::stod(cells[10]) - 1000.0 * lattice_sum) < 1e-4);
  CHECK(std::fabs(std::stod(cells[11]) - 1000.0 * lattice_sum) < 1e-4);
}

TEST_CASE("The SPHysics 3-D Case 5 input runs from its INDAT and IPART",
          "[sph][reference][quick]") {
  const fs::path ref = fs::path(INTUSPH_REFERENCE_DIR) / "sphysics3d" / "case5_input";
  const auto dir = test_support::temp_dir("case5-run");
  for (const char* name : {"INDAT", "IPART"})
    REQUIRE(test_support::run("gzip -dc '" + (ref / (std::string(name) + ".gz")).string() +
                              "' > '" + (dir / name).string() + "'")
                .status == 0);
  const auto r = solve(dir, "--steps 5 --no-vtu");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, ContainsSubstring("3-D, 29814 particles"));
  CHECK_THAT(r.output, ContainsSubstring("finished: 5 steps"));
}

TEST_CASE("A native case written with --format sphysics runs as an SPHysics directory",
          "[sph][sphysics][quick]") {
  const auto dir = test_support::temp_dir("native-sphysics");
  const fs::path file = variant("hydrostatic_tank_2d", {{"spacing: 0.01", "spacing: 0.02"}}, dir);
  generate(file, dir / "run", "--format sphysics");
  fs::create_directories(dir / "original");
  fs::copy_file(dir / "run" / "INDAT", dir / "original" / "INDAT");
  fs::copy_file(dir / "run" / "IPART", dir / "original" / "IPART");
  const auto r = solve(dir / "original", "--steps 3 --no-vtu");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, ContainsSubstring("2-D, 802 particles"));
  const sphysics::Indat d = sphysics::read_indat((dir / "run" / "INDAT").string());
  CHECK(d.integer(sphysics::indat::np) == 802);
  CHECK(d.integer(sphysics::indat::nbf) == 177);
}

TEST_CASE("Ctrl-C finishes the step, writes a checkpoint, and --restart completes the run",
          "[sph][restart]") {
  const auto dir = test_support::temp_dir("sigint");
  generate(source("cases/taylor_green_2d/case.yaml"), dir / "run");
  const std::string command = kSph + " '" + (dir / "run").string() + "' --quiet --no-vtu --end 0.5";
  // Start the run, interrupt it after a moment, as a user pressing Ctrl-C would.
  const auto r = test_support::run("sh -c \"" + command +
                                   " & pid=\\$!; sleep 1; kill -INT \\$pid; wait \\$pid\"");
  INFO(r.output);
  CHECK(r.status == 130);
  CHECK_THAT(r.output, ContainsSubstring("checkpoint written; continue with:"));
  CHECK(fs::exists(dir / "run" / "checkpoint" / "state.bin"));
  CHECK(summary_field(dir / "run", "exit_reason") == "interrupted");
  const auto resumed = test_support::run(command + " --restart");
  INFO(resumed.output);
  CHECK(resumed.status == 0);
  CHECK_THAT(resumed.output, ContainsSubstring("restarting at step"));
}

TEST_CASE("Phases whose pressure difference implies Mach > 0.3 are refused before the first step",
          "[sph][bad-input][quick]") {
  const auto dir = test_support::temp_dir("mach");
  // The orifice case with the thesis's water sound speed: 1.5 atm drives the water at
  // sqrt(2 dp / rho0) = 17.4 m/s, Mach 0.35 at 50 m/s.
  const fs::path soft =
      variant("orifice_bubble_3d_2mm",
              {{"rho0: 1000, sound_speed: 80", "rho0: 1000, sound_speed: 50"}}, dir);
  generate(soft, dir / "soft");
  auto r = solve(dir / "soft", "--steps 1 --no-vtu");
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, ContainsSubstring(
                           "phase 'water': the pressure difference of 151988 Pa to phase 'air'"));
  CHECK_THAT(r.output, ContainsSubstring("Mach 0.349 at sound_speed 50 m/s"));
  CHECK_FALSE(fs::exists(dir / "soft" / "output" / "PART_0001.vtu"));
  // Without the reservoir the air's own EoS carries the 2.5 atm: Mach 6.23 at 80 m/s.
  fs::create_directories(dir / "free-case");
  const fs::path free_air =
      variant("orifice_bubble_3d_2mm", {{" reservoir_pressure: 253312.5,", ""}}, dir / "free-case");
  generate(free_air, dir / "free");
  r = solve(dir / "free", "--steps 1 --no-vtu");
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, ContainsSubstring("phase 'air'"));
  CHECK_THAT(r.output, ContainsSubstring("Mach 6.23 at sound_speed 80 m/s"));
}

TEST_CASE("Divergence of position (5.71) marks the free surface in the VTU output",
          "[sph][free-surface][quick]") {
  const auto dir = test_support::temp_dir("free-surface");
  const fs::path file = variant("hydrostatic_tank_2d", {{"spacing: 0.01", "spacing: 0.02"}}, dir);
  generate(file, dir / "run");
  REQUIRE(solve(dir / "run", "--steps 1").status == 0);
  // Read the arrays the solver added to the first snapshot.
  const std::string path = (dir / "run" / "output" / "PART_0000.vtu").string();
  const auto r = test_support::run(
      std::string(INTUSPH_PYTHON) +
      " -c \"import vtk,sys; from vtk.util.numpy_support "
      "import vtk_to_numpy as v; rd=vtk.vtkXMLUnstructuredGridReader(); rd.SetFileName('" +
      path +
      "'); rd.Update(); g=rd.GetOutput(); d=g.GetPointData(); "
      "x=v(g.GetPoints().GetData()); k=v(d.GetArray('kind')); s=v(d.GetArray('free_surface')); "
      "q=v(d.GetArray('divergence_of_position')); f=k==0; top=f&(x[:,2]>0.48); "
      "mid=f&(abs(x[:,2]-0.25)<0.05)&(abs(x[:,0]-0.25)<0.15); "
      "print(int(s[top].min()), int(s[mid].max()), '%.4f' % q[mid].mean())\"");
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::istringstream in(r.output);
  int top_min = -1, mid_max = -1;
  double mid_div = 0;
  in >> top_min >> mid_max >> mid_div;
  CHECK(top_min == 1); // every particle of the top row is a surface particle
  CHECK(mid_max == 0); // none in the interior
  // Inside the fluid div r is d = 2 up to the kernel's discrete second moment on the lattice
  // (h = 1.3 dx: -sum_j dx^2 F(r) r^2 over the square lattice = 1.948).
  const double dx = 0.02, h = 1.3 * dx;
  const kernels::Wendland<2> kernel(h);
  double lattice = 0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) {
      const double r = std::hypot(i, j) * dx;
      if (r > 0 && r < 2 * h) lattice -= dx * dx * kernel.grad_factor(r) * r * r;
    }
  CHECK(std::fabs(mid_div - lattice) < 1e-3);
  CHECK(std::fabs(mid_div - 2.0) < 0.1);
}

// The run's threshold is the one the shifting's interface form 5.70 uses (it once reached only
// the VTU field, and shifting kept its own default): the default written out is the same run,
// bit for bit, and a threshold that makes every melt particle a surface one changes it.
TEST_CASE("free_surface_threshold reaches the shifting's interface treatment (5.70)",
          "[sph][free-surface][shifting][quick]") {
  const auto dir = test_support::temp_dir("surface-threshold");
  const auto state_after_steps = [&](const std::string& name, const std::string& threshold) {
    const std::string extra = threshold.empty() ? "" : "\nfree_surface_threshold: " + threshold;
    const fs::path file =
        variant("bubble_growth_2d_dxR020", {{"seed: 2015", "seed: 2015" + extra}}, dir / name);
    generate(file, dir / name / "run");
    const auto r = solve(dir / name / "run", "--steps 20 --no-vtu");
    INFO(r.output);
    REQUIRE(r.status == 0);
    return read_text(dir / name / "run" / "checkpoint" / "state.bin");
  };
  fs::create_directories(dir / "default"), fs::create_directories(dir / "explicit"),
      fs::create_directories(dir / "all");
  const std::string by_default = state_after_steps("default", "");
  CHECK(state_after_steps("explicit", "1.5") == by_default);
  CHECK(state_after_steps("all", "3.0") != by_default);
}

// The writers take a const view of the state (sph/io/run_outputs.hpp): whatever a run writes,
// it computes the same trajectory.
TEST_CASE("A run computes the same trajectory with or without its VTU and SPHysics outputs",
          "[sph][output][quick]") {
  const auto dir = test_support::temp_dir("outputs-const");
  const fs::path file = source("cases/bubble_growth_2d_dxR020/case.yaml");
  generate(file, dir / "all");
  generate(file, dir / "none");
  REQUIRE(solve(dir / "all", "--end 0.005 --sphysics-output").status == 0);
  REQUIRE(solve(dir / "none", "--end 0.005 --no-vtu").status == 0);
  REQUIRE(fs::exists(dir / "all" / "output" / "PART_0005.vtu"));
  REQUIRE(fs::exists(dir / "all" / "sphysics" / "PART_0005"));
  CHECK_FALSE(fs::exists(dir / "none" / "output"));
  CHECK(read_text(dir / "all" / "diagnostics.csv") == read_text(dir / "none" / "diagnostics.csv"));
  CHECK(read_text(dir / "all" / "bubble.csv") == read_text(dir / "none" / "bubble.csv"));
  const std::string rows = read_text(dir / "all" / "bubble.csv");
  CHECK(std::count(rows.begin(), rows.end(), '\n') == 7); // header, t = 0 and five outputs
}

TEST_CASE("A run from scratch removes the snapshots an earlier run left, so its folder holds only "
          "the files its PVD lists; --restart keeps them",
          "[solver][outputs][quick]") {
  const auto dir = test_support::temp_dir("rerun");
  const fs::path run = dir / "run";
  const std::string sph = std::string(INTUSPH_SPH_EXE) + " '" + run.string() + "' ";
  auto r = test_support::generate_and_run(source("cases/taylor_green_2d/case.yaml"), run,
                                          "--set spacing=0.05 --set time.output_interval=0.002",
                                          "--end 0.02 --sphysics-output");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const auto count = [&](const fs::path& folder, const std::string& prefix) {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(folder))
      n += e.path().filename().string().rfind(prefix, 0) == 0;
    return n;
  };
  const std::size_t first = count(run / "output", "PART_");
  REQUIRE(first > 2);
  // Again from scratch, shorter: fewer snapshots, and nothing of the first run beside them.
  r = test_support::run(sph + "--quiet --end 0.005 --sphysics-output");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, ContainsSubstring("a run from scratch: removed"));
  const std::string pvd = test_support::read_file(run / "output" / "particles.pvd");
  std::size_t in_pvd = 0;
  for (std::size_t at = pvd.find("file=\""); at != std::string::npos;
       at = pvd.find("file=\"", at + 1))
    ++in_pvd;
  CHECK(count(run / "output", "PART_") == in_pvd);
  CHECK(in_pvd < first);
  CHECK(count(run / "sphysics", "PART_") < first);
  // A continuation keeps what the run wrote.
  const std::size_t before = count(run / "output", "PART_");
  r = test_support::run(sph + "--quiet --restart --end 0.01");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.output, !ContainsSubstring("removed"));
  CHECK(count(run / "output", "PART_") >= before);
}

TEST_CASE("The thread tuner keeps every thread on an idle machine and drops to fewer on a busy one",
          "[sph][threads][quick]") {
  // Synthetic step times: seconds per step on n threads.
  const auto run = [](ThreadTuner& tuner, auto seconds_on, long steps) {
    long on_max = 0;
    for (long k = 0; k < steps; ++k) {
      const int n = tuner.threads();
      on_max += n == tuner.max_threads();
      tuner.after_step(seconds_on(n));
    }
    return on_max;
  };
  SECTION("idle: 2 threads 1.6x faster than 1; the tries grow rarer") {
    ThreadTuner tuner(2, true);
    const long on_max = run(
        tuner, [](int n) { return n == 2 ? 1.0 : 1.6; }, 2000);
    CHECK(tuner.steps_below_max() == 2000 - on_max);
    // Tries of 4 steps after 25, 50, 100, 200, 400, 800, 800 steps: 6 tries in 2,000 steps.
    CHECK(tuner.steps_below_max() <= 6 * 4);
    CHECK(tuner.steps_below_max() >= 4);
  }
  SECTION("busy: 2 threads slower than 1; the tuner stays on 1 thread but for its tries") {
    ThreadTuner tuner(2, true);
    const long on_max = run(
        tuner, [](int n) { return n == 2 ? 1.3 : 1.0; }, 2000);
    CHECK(on_max <= 25 + 6 * 4);
  }
  SECTION("a ladder of halvings: 8 threads beside a busy core settle on 4") {
    ThreadTuner tuner(8, true);
    const auto seconds = [](int n) { return n == 8 ? 2.0 : n == 4 ? 1.0 : n == 2 ? 1.5 : 2.5; };
    run(tuner, seconds, 3000);
    CHECK(tuner.threads() == 4);
  }
  SECTION("off: always the most") {
    ThreadTuner tuner(4, false);
    CHECK(run(
              tuner, [](int n) { return n == 4 ? 2.0 : 1.0; }, 500) == 500);
    CHECK(tuner.steps_below_max() == 0);
  }
}
