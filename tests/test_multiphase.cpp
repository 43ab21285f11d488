// Surface tension (Hu & Adams 2006, thesis 5.60-5.65) on the static drop of Table 6.1: the
// pressure jump between the drop and the water around it against Young-Laplace, sigma / R
// in 2-D and 2 sigma / R in 3-D. Coarse resolutions (dx/R = 0.25) run here; the target of
// 5 % at dx/R = 0.1 is scaled linearly with dx/R to 12.5 %.
#include "sph/io/params.hpp"
#include "sph/io/vtu_io.hpp"
#include "test_support.hpp"

#include <catch2/catch_test_macros.hpp>
#include <catch2/generators/catch_generators.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using namespace intusph;

namespace {

// Mean pressure inside minus outside, leaving out particles within 2h of the interface
// (and of the walls), time-averaged over the snapshots from t_from on.
double pressure_jump(const fs::path& run, int dimension, double h, double t_from) {
  const std::string pvd = test_support::read_file(run / "output" / "particles.pvd");
  const std::regex entry("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  double jump_sum = 0;
  int snapshots = 0;
  for (auto it = std::sregex_iterator(pvd.begin(), pvd.end(), entry); it != std::sregex_iterator();
       ++it) {
    if (std::stod((*it)[1]) < t_from) continue;
    const ParticleSet p = read_particles_vtu((run / "output" / (*it)[2].str()).string(), dimension);
    double in = 0, out = 0, n_in = 0, n_out = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (p.kind[i] != 0) continue;
      const double dy = dimension == 3 ? p.y[i] - 0.05 : 0.0;
      const double d = std::sqrt((p.x[i] - 0.05) * (p.x[i] - 0.05) + dy * dy +
                                 (p.z[i] - 0.05) * (p.z[i] - 0.05));
      const bool away_from_walls = std::fabs(p.x[i] - 0.05) < 0.05 - 2 * h &&
                                   std::fabs(p.z[i] - 0.05) < 0.05 - 2 * h &&
                                   std::fabs(dy) < 0.05 - 2 * h;
      if (d < 0.02 - 2 * h)
        in += p.p[i], ++n_in;
      else if (d > 0.02 + 2 * h && away_from_walls)
        out += p.p[i], ++n_out;
    }
    REQUIRE(n_in > 0);
    REQUIRE(n_out > 0);
    jump_sum += in / n_in - out / n_out;
    ++snapshots;
  }
  REQUIRE(snapshots > 0);
  return jump_sum / snapshots;
}

// Generates and runs cases/NAME in a temporary directory; returns the run directory.
fs::path run_case(const std::string& name, const std::string& solver_args = "") {
  const auto dir = test_support::temp_dir(name);
  const auto r = test_support::generate_and_solve(
      fs::path(INTUSPH_SOURCE_DIR) / "cases" / name / "case.yaml", dir / "run", solver_args);
  INFO(r.output);
  REQUIRE(r.status == 0);
  return dir / "run";
}

double run_static_drop(const std::string& name, int dimension, double t_from,
                       const std::string& solver_args = "") {
  const fs::path run = run_case(name, solver_args);
  const Params prm = read_params((run / "params.yaml").string());
  return pressure_jump(run, dimension, prm.h, t_from);
}

} // namespace

TEST_CASE("Static drop 2-D (dx/R = 0.25): pressure jump sigma / R within 12.5 %",
          "[multiphase][laplace]") {
  // Averaged over the second half of the 0.1 s run: the acoustic ringing of the start
  // (period 2 L / c0 = 4 ms) has decayed by then.
  const std::string precision = GENERATE("double", "float");
  INFO("precision " << precision);
  const double jump =
      run_static_drop("static_drop_water_water_2d_dxR025", 2, 0.05, "--precision " + precision);
  const double laplace = 0.5 / 0.02; // 25 Pa
  UNSCOPED_INFO("jump " << jump << " Pa, Young-Laplace " << laplace << " Pa");
  CHECK(std::fabs(jump - laplace) < 0.125 * laplace);
}

TEST_CASE("Static drop 3-D (dx/R = 0.25): pressure jump 2 sigma / R within 12.5 %",
          "[multiphase][laplace]") {
  // The thesis's 0.02 s (the case runs 0.05 s), averaged over its last 5 ms.
  const double jump = run_static_drop("static_drop_water_water_3d_dxR025", 3, 0.015, "--end 0.02");
  const double laplace = 2 * 0.5 / 0.02; // 50 Pa; the thesis's 2-D law would say 25 Pa
  UNSCOPED_INFO("jump " << jump << " Pa, Young-Laplace " << laplace << " Pa");
  CHECK(std::fabs(jump - laplace) < 0.125 * laplace);
}

TEST_CASE("Bubble tracking (thesis 6.8) finds the static bubble's centre and radius",
          "[multiphase][bubble]") {
  const auto dir = test_support::temp_dir("bubble-track");
  const fs::path case_file =
      fs::path(INTUSPH_SOURCE_DIR) / "cases" / "static_bubble_water_air_2d_dxR020" / "case.yaml";
  auto r = test_support::run(std::string(INTUSPH_GEN_EXE) + " '" + case_file.string() + "' -o '" +
                             (dir / "run").string() + "'");
  REQUIRE(r.status == 0);
  r = test_support::run(std::string(INTUSPH_SPH_EXE) + " '" + (dir / "run").string() +
                        "' --quiet --no-vtu --end 0.01");
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::ifstream in(dir / "run" / "bubble.csv");
  std::string header, line, last;
  std::getline(in, header);
  CHECK(header == "time_s,centre_x_m,centre_y_m,centre_z_m,radius_interface_m,radius_volume_m,gas_"
                  "mass_kg,gas_particles,interface_particles");
  int rows = 0;
  while (std::getline(in, line))
    last = line, ++rows;
  CHECK(rows == 3); // t = 0, 0.005, 0.01
  std::stringstream s(last);
  std::vector<double> v;
  for (std::string cell; std::getline(s, cell, ',');)
    v.push_back(std::stod(cell));
  REQUIRE(v.size() == 9);
  const double dx = 0.004, R = 0.02;
  CHECK(std::hypot(v[1] - 0.05, v[3] - 0.05) < 0.1 * dx);
  CHECK(std::fabs(v[4] - R) < 0.02 * R); // interface particles: 1.2e-3 relative here
  CHECK(std::fabs(v[5] - R) < 0.02 * R); // 81 particles of dx^2: sqrt(81 dx^2 / pi) = 1.0155 R
  CHECK(v[7] == 81);
}

namespace {

// Rayleigh-Plesset growth of a gas hemisphere on a wall (a mirror plane: half a free sphere)
// from radius r0 at rest with overpressure dp, R R'' + 1.5 R'^2 = (dp - 2 sigma / R) / rho,
// integrated once: the growth speed at radius R.
double rayleigh_plesset_speed(double r0, double dp, double rho, double sigma, double R) {
  const double a = r0 / R;
  return std::sqrt(2 * dp / (3 * rho) * (1 - a * a * a) - 2 * sigma / (rho * R) * (1 - a * a));
}

} // namespace

TEST_CASE("Orifice bubble (coarse, 3-D): the reservoir's gas grows a hemisphere at the "
          "Rayleigh-Plesset rate",
          "[multiphase][orifice]") {
  const fs::path run = run_case("orifice_bubble_3d_2mm_coarse");
  // Hemisphere-equivalent radius of the gas above the plate's top particle layer (z = 32 mm),
  // as intusph-post orifice counts it, at 0.5 and 0.75 ms.
  const auto radius_at = [&](const char* file) {
    const ParticleSet p = read_particles_vtu((run / "output" / file).string(), 3);
    double volume = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind[i] == 0 && p.phase[i] == 1 && p.z[i] > 0.032 + 0.5e-3)
        volume += p.mass[i] / p.rho[i];
    return std::cbrt(3 * volume / (2 * std::numbers::pi));
  };
  const double r1 = radius_at("PART_0002.vtu"), r2 = radius_at("PART_0003.vtu");
  const double speed = (r2 - r1) / 0.00025;
  // Liquid at the plate: 1 atm plus 30 mm of water; reservoir 2.5 atm. The SPH bubble starts
  // flat, so the comparison is at equal radius, not equal time.
  const double dp = 253312.5 - (101325 + 1000 * 9.81 * 0.030);
  const double theory = rayleigh_plesset_speed(0.003, dp, 1000, 0.0728, 0.5 * (r1 + r2));
  UNSCOPED_INFO("hemisphere-equivalent radius " << r1 * 1e3 << " -> " << r2 * 1e3 << " mm, speed "
                                                << speed << " m/s, Rayleigh-Plesset " << theory
                                                << " m/s");
  // dx = 2 mm resolves the 3 mm orifice with 1.5 spacings and the 30 mm chambers confine the
  // bubble: 20 %.
  REQUIRE(r1 > 0.003);
  CHECK(std::fabs(speed - theory) < 0.2 * theory);
}
