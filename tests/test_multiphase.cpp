// Surface tension (Hu & Adams 2006, thesis 5.60-5.65) on the static drop of Table 6.1: the
// pressure jump between the drop and the water around it against Young-Laplace, sigma / R
// in 2-D and 2 sigma / R in 3-D. Coarse resolutions (dx/R = 0.25) run here; the target of
// 5 % at dx/R = 0.1 is scaled linearly with dx/R to 12.5 %.
#include "params.hpp"
#include "test_support.hpp"
#include "vtu_io.hpp"

#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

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

double run_static_drop(const std::string& name, int dimension) {
  const auto dir = test_support::temp_dir(name);
  const fs::path case_file = fs::path(INTUSPH_SOURCE_DIR) / "cases" / name / "case.yaml";
  auto r = test_support::run(std::string(INTUSPH_GEN_EXE) + " '" + case_file.string() + "' -o '" +
                             (dir / "run").string() + "'");
  REQUIRE(r.status == 0);
  r = test_support::run(std::string(INTUSPH_SPH_EXE) + " '" + (dir / "run").string() + "' --quiet");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const Params prm = read_params((dir / "run" / "params.yaml").string());
  return pressure_jump(dir / "run", dimension, prm.h, 0.015);
}

} // namespace

TEST_CASE("Static drop 2-D (dx/R = 0.25): pressure jump sigma / R within 12.5 %",
          "[multiphase][laplace]") {
  const double jump = run_static_drop("static_drop_water_water_2d_dxR025", 2);
  const double laplace = 0.5 / 0.02; // 25 Pa
  UNSCOPED_INFO("jump " << jump << " Pa, Young-Laplace " << laplace << " Pa");
  CHECK(std::fabs(jump - laplace) < 0.125 * laplace);
}

TEST_CASE("Static drop 3-D (dx/R = 0.25): pressure jump 2 sigma / R within 12.5 %",
          "[multiphase][laplace]") {
  const double jump = run_static_drop("static_drop_water_water_3d_dxR025", 3);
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
  CHECK(header == "time,centre_x,centre_y,centre_z,radius_interface,radius_volume,gas_mass,gas_"
                  "particles,interface_particles");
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
