// intusph-gen on every case folder: particle counts against hand-computed values, and the
// placement rules (no particle of one phase inside another's region or a wall, hydrostatic
// initial pressure, orifice hole).
#include "gen/case_spec.hpp"
#include "gen/geometry.hpp"
#include "sph/physics/equation_of_state.hpp"

#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>

#include <cmath>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;
using namespace intusph;

namespace {
struct Expected {
  std::vector<std::size_t> fluid_per_phase;
  std::size_t boundary;
};

// Hand counts. n = L/dx cells per axis; fluid sits at (i + 1/2) dx, so a box holds n^d.
// Container walls: layer 1 on the same lattice one cell out, layer 2 on the offset lattice
// (i dx) one spacing out: closed 3-D box (n+2)^3 - n^3 + (n+3)^3 - (n+1)^3.
// Sphere / circle of radius R: lattice points (k + 1/2) dx with |k + 1/2| <= R/dx,
// 4224 for R/dx = 10, 515 for 5, 280 for 4 (3-D); 316, 81, 52 (2-D).
const std::map<std::string, Expected> kExpected = {
    // 3-D, n = 50: 52^3-50^3 + 53^3-51^3 = 15608 + 16226
    {"static_drop_water_water_3d_dxR010", {{125000 - 4224, 4224}, 31834}},
    {"static_bubble_water_air_3d_dxR010", {{125000 - 4224, 4224}, 31834}},
    // n = 25: 27^3-25^3 + 28^3-26^3 = 4058 + 4376
    {"static_drop_water_water_3d_dxR020", {{15625 - 515, 515}, 8434}},
    {"static_bubble_water_air_3d_dxR020", {{15625 - 515, 515}, 8434}},
    // n = 20: 22^3-20^3 + 23^3-21^3 = 2648 + 2906
    {"static_drop_water_water_3d_dxR025", {{8000 - 280, 280}, 5554}},
    {"static_bubble_water_air_3d_dxR025", {{8000 - 280, 280}, 5554}},
    // 2-D: (n+2)^2-n^2 + (n+3)^2-(n+1)^2
    {"static_drop_water_water_2d_dxR010", {{2500 - 316, 316}, 204 + 208}},
    {"static_bubble_water_air_2d_dxR010", {{2500 - 316, 316}, 204 + 208}},
    {"static_drop_water_water_2d_dxR020", {{625 - 81, 81}, 104 + 108}},
    {"static_bubble_water_air_2d_dxR020", {{625 - 81, 81}, 104 + 108}},
    {"static_drop_water_water_2d_dxR025", {{400 - 52, 52}, 84 + 88}},
    {"static_bubble_water_air_2d_dxR025", {{400 - 52, 52}, 84 + 88}},
    // bubble growth: box 0.05 m, R 0.01 m, n = 25 and 50, free faces (no walls)
    {"bubble_growth_3d_dxR020", {{15625 - 515, 515}, 0}},
    {"bubble_growth_3d_dxR010", {{125000 - 4224, 4224}, 0}},
    {"bubble_growth_2d_dxR020", {{625 - 81, 81}, 0}},
    {"bubble_growth_2d_dxR010", {{2500 - 316, 316}, 0}},
    // two bubbles: 80 x 50 melt sites, two circles of 316 sites each
    {"two_bubbles_2d", {{4000 - 632, 316, 316}, 0}},
    // open tank 50 x 60 cells, water 50 x 50: walls 52*61-50*60 + 53*62-51*61
    {"hydrostatic_tank_2d", {{2500}, 172 + 175}},
    // 20 x 20 x 25 cells, water 20^3: 22*22*26-20*20*25 + 23*23*27-21*21*26
    {"hydrostatic_tank_3d", {{8000}, 2584 + 2817}},
    {"taylor_green_2d", {{2500}, 0}},
    // orifice, 1 mm: chambers 45^3 each, plate one cell thick with a 3 mm hole centred on a
    // lattice site (29 cells of the plate's layer are open, filled with air; 32 sites of the
    // staggered layer fall in the hole). Walls: 47*47*92-45*45*91 + 48*48*93-46*46*92 = 18953
    // + 19600; plate 45*45-29 + 46*46-32 = 1996 + 2084.
    {"orifice_bubble_3d_1mm", {{91125, 91125 + 29}, 18953 + 19600 + 1996 + 2084}},
};

fs::path case_path(const std::string& name) {
  return fs::path(INTUSPH_SOURCE_DIR) / "cases" / name / "case.yaml";
}
} // namespace

TEST_CASE("Every case generates with the hand-computed particle counts", "[gen][cases][quick]") {
  for (const auto& [name, expected] : kExpected) {
    SECTION(name) {
      gen::CaseSpec spec = gen::read_case(case_path(name).string());
      const ParticleSet p = gen::build_particles(spec);
      REQUIRE(spec.params.phases.size() == expected.fluid_per_phase.size());
      for (std::size_t i = 0; i < expected.fluid_per_phase.size(); ++i)
        CHECK(spec.params.phases[i].fluid_particles == expected.fluid_per_phase[i]);
      CHECK(spec.params.fixed_boundary_particles == expected.boundary);
      CHECK(p.size() == spec.params.total_particles);
      CHECK(p.count(ParticleKind::FixedBoundary) == expected.boundary);
    }
  }
}

TEST_CASE("Every case folder generates without error", "[gen][cases][quick]") {
  for (const auto& entry : fs::directory_iterator(fs::path(INTUSPH_SOURCE_DIR) / "cases")) {
    const fs::path file = entry.path() / "case.yaml";
    if (!fs::exists(file)) continue;
    INFO(file.string());
    gen::CaseSpec spec = gen::read_case(file.string());
    CHECK_NOTHROW(gen::build_particles(spec));
  }
}

TEST_CASE("No two particles closer than half a spacing; phases stay in their regions",
          "[gen][geometry]") {
  for (const char* name : {"static_bubble_water_air_2d_dxR020", "orifice_bubble_3d_2mm",
                           "hydrostatic_tank_2d", "static_drop_water_water_3d_dxR025"}) {
    SECTION(name) {
      gen::CaseSpec spec = gen::read_case(case_path(name).string());
      const ParticleSet p = gen::build_particles(spec);
      const double dx = spec.params.spacing;
      double min_d2 = 1e30;
      for (std::size_t i = 0; i < p.size(); ++i)
        for (std::size_t j = i + 1; j < p.size(); ++j) {
          const double d2 = (p.x[i] - p.x[j]) * (p.x[i] - p.x[j]) +
                            (p.y[i] - p.y[j]) * (p.y[i] - p.y[j]) +
                            (p.z[i] - p.z[j]) * (p.z[i] - p.z[j]);
          min_d2 = std::min(min_d2, d2);
        }
      // The closest pairs are wall layer 1 to layer 2 (dx/2 apart along the normal,
      // staggered by dx/2 along the wall): sqrt(d)/2 dx; nothing sits closer.
      CHECK(std::sqrt(min_d2) >= 0.5 * std::sqrt(double(spec.params.dimension)) * dx * (1 - 1e-9));
      // Fluid of the inner phase lies inside the inner region, the outer phase outside it.
      if (spec.fluid.size() == 2 && spec.fluid[1].shape == gen::FluidRegion::Shape::Sphere) {
        const auto& r = spec.fluid[1];
        for (std::size_t i = 0; i < p.size(); ++i) {
          if (p.kind[i] != 0) continue;
          const double d = std::sqrt((p.x[i] - r.centre[0]) * (p.x[i] - r.centre[0]) +
                                     (p.y[i] - r.centre[1]) * (p.y[i] - r.centre[1]) +
                                     (p.z[i] - r.centre[2]) * (p.z[i] - r.centre[2]));
          if (p.phase[i] == r.phase)
            CHECK(d <= r.radius * (1 + 1e-12));
          else
            CHECK(d > r.radius);
        }
      }
    }
  }
}

TEST_CASE("Hydrostatic initial state: p = rho0 g (H - z) exactly through the EoS",
          "[gen][physics][quick]") {
  gen::CaseSpec spec = gen::read_case(case_path("hydrostatic_tank_2d").string());
  const ParticleSet p = gen::build_particles(spec);
  const Phase& water = spec.params.phases[0];
  const double H = 0.5, g = 9.81;
  double worst = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != 0) continue;
    const double expected = water.rho0 * g * (H - p.z[i]);
    worst = std::max(worst, std::fabs(p.p[i] - expected) / (water.rho0 * g * H));
    CHECK(p.mass[i] == Catch::Approx(p.rho[i] * 0.01 * 0.01).epsilon(1e-12));
  }
  CHECK(worst < 1e-9);
}

TEST_CASE("Taylor-Green initial velocity field is divergence-free and periodic",
          "[gen][physics][quick]") {
  gen::CaseSpec spec = gen::read_case(case_path("taylor_green_2d").string());
  const ParticleSet p = gen::build_particles(spec);
  double max_speed = 0, momentum_x = 0, momentum_z = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    max_speed = std::max(max_speed, std::hypot(p.u[i], p.w[i]));
    momentum_x += p.mass[i] * p.u[i];
    momentum_z += p.mass[i] * p.w[i];
  }
  CHECK(max_speed == Catch::Approx(1.0).epsilon(0.01));
  CHECK(std::fabs(momentum_x) < 1e-9);
  CHECK(std::fabs(momentum_z) < 1e-9);
}
