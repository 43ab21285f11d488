// intusph-gen --from-sphysics against the original SPHysicsGen_2D output in
// tests/reference/sphysics2d: INDAT, IPART and matlabin must match value by value to
// the printed precision (here: as printed text, field by field).
#include "gen/sphysics_answers.hpp"
#include "sph/io/sphysics_format.hpp"
#include "test_support.hpp"

#include <catch2/catch_test_macros.hpp>

#include <filesystem>
#include <sstream>

namespace fs = std::filesystem;
using namespace intusph;

namespace {
std::vector<std::vector<std::string>> fields_by_line(const std::string& text) {
  std::vector<std::vector<std::string>> out;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream f(line);
    std::vector<std::string> row;
    std::string token;
    while (f >> token)
      row.push_back(token);
    out.push_back(row);
  }
  return out;
}

void compare_files(const fs::path& ours, const fs::path& reference) {
  const auto a = fields_by_line(test_support::read_file(ours));
  const auto b = fields_by_line(test_support::read_file(reference));
  REQUIRE(a.size() == b.size());
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) {
      if (mismatches++ < 5)
        UNSCOPED_INFO(reference.filename().string() << " line " << i + 1 << " differs");
    }
  CHECK(mismatches == 0);
}
} // namespace

TEST_CASE("SPHysicsGen_2D reference datasets are reproduced value by value",
          "[sphysics][reference][quick]") {
  const fs::path root = fs::path(INTUSPH_REFERENCE_DIR) / "sphysics2d";
  const auto dir = test_support::temp_dir("sphysics-ref");
  fs::create_directories(dir / "reference");
  for (const char* dataset :
       {"case1_dambreak", "case1_cubic_shepard", "case1_symplectic_laminar"}) {
    SECTION(dataset) {
      const fs::path ref = root / dataset;
      gen::SphysicsCase sc = gen::read_sphysics_answers((ref / "Case1.txt").string());
      CHECK(sc.particles.size() == 5123);
      CHECK(sc.indat.integer(sphysics::indat::nb) == 801);
      sphysics::write_indat(sc.indat, (dir / "INDAT").string());
      sphysics::write_part(sc.particles, 2, (dir / "IPART").string());
      sphysics::write_matlabin(sc.indat, (dir / "matlabin").string());
      compare_files(dir / "INDAT", ref / "INDAT");
      const fs::path ref_ipart = test_support::plain_copy(ref / "IPART", dir / "reference");
      compare_files(dir / "IPART", ref_ipart);
      compare_files(dir / "matlabin", ref / "matlabin");
      // Stronger still: the files are byte-identical.
      CHECK(test_support::read_file(dir / "IPART") == test_support::read_file(ref_ipart));
      CHECK(test_support::read_file(dir / "INDAT") == test_support::read_file(ref / "INDAT"));
    }
  }
}

TEST_CASE("SPHysics INDAT maps onto native parameters", "[sphysics][reference][quick]") {
  const fs::path ref = fs::path(INTUSPH_REFERENCE_DIR) / "sphysics2d" / "case1_dambreak";
  const auto dir = test_support::temp_dir("indat-mapping");
  const sphysics::Indat d = sphysics::read_indat((ref / "INDAT").string());
  const Params prm = sphysics::params_from_indat(d, 2, "INDAT");
  CHECK(prm.kernel == KernelType::Wendland);
  CHECK(prm.time.scheme == TimeScheme::PredictorCorrector);
  CHECK(prm.density_filter.type == DensityFilterType::Mls);
  CHECK(prm.density_filter.interval == 30);
  CHECK(prm.boundary.density_update_interval == 15);
  CHECK(std::abs(prm.phases[0].viscosity - 0.3) < 3e-8); // one REAL*4 ulp: INDAT holds 0.300000012
  CHECK(prm.total_particles == 5123);
  CHECK(prm.fixed_boundary_particles == 801);
  CHECK(std::abs(prm.phases[0].sound_speed - 44.2944679) < 1e-5);
  const ParticleSet p =
      sphysics::read_part(test_support::plain_copy(ref / "IPART", dir).string(), 2, 5123, 801, 801);
  CHECK(p.count(ParticleKind::FixedBoundary) == 801);
  CHECK(p.count(ParticleKind::Fluid) == 4322);
}

TEST_CASE("The SPHysics 3-D Case 5 input loads", "[sphysics][reference][quick]") {
  const fs::path ref = fs::path(INTUSPH_REFERENCE_DIR) / "sphysics3d" / "case5_input";
  const auto dir = test_support::temp_dir("case5");
  REQUIRE(test_support::run("gzip -dc '" + (ref / "INDAT.gz").string() + "' > '" +
                            (dir / "INDAT").string() + "'")
              .status == 0);
  REQUIRE(test_support::run("gzip -dc '" + (ref / "IPART.gz").string() + "' > '" +
                            (dir / "IPART").string() + "'")
              .status == 0);
  const sphysics::Indat d = sphysics::read_indat((dir / "INDAT").string());
  CHECK(sphysics::indat_dimension(d) == 3);
  CHECK(d.extra_3d.size() == 6);
  const Params prm = sphysics::params_from_indat(d, 3, "INDAT");
  CHECK(prm.kernel == KernelType::CubicSpline);
  CHECK(prm.total_particles == 29814);
  const ParticleSet p = sphysics::read_part((dir / "IPART").string(), 3, 29814, 13987, 13987);
  CHECK(p.count(ParticleKind::Fluid) == 29814 - 13987);
  CHECK(p.mass[0] == 5.6953127e-03);
}
