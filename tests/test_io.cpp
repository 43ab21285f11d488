// Round trips of the files gen and sph exchange, and clear errors on damaged files.
#include "gen/case_spec.hpp"
#include "gen/sphysics_answers.hpp"
#include "sph/io/checkpoint.hpp"
#include "sph/io/error.hpp"
#include "sph/io/params.hpp"
#include "sph/io/sphysics_format.hpp"
#include "sph/io/vtu_io.hpp"
#include "test_support.hpp"
#include "tests/fuzz/checkpoint_fuzz_run.hpp"

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

using namespace intusph;
namespace fs = std::filesystem;
using Catch::Matchers::ContainsSubstring;

namespace {
ParticleSet sample_particles() {
  ParticleSet p;
  p.dimension = 3;
  p.push_back(0.1, 0.2, 0.3, 1, 2, 3, 1000.5, 12.25, 1e-6, 0, ParticleKind::FixedBoundary);
  p.push_back(-0.1, 0.0, 1.0 / 3.0, -1, 0, 0.5, 1.25, -3.5, 2e-9, 1, ParticleKind::Fluid);
  return p;
}
} // namespace

TEST_CASE("VTU particle files round-trip every field in double precision", "[io][vtu][quick]") {
  const auto dir = test_support::temp_dir("vtu");
  const auto file = (dir / "p.vtu").string();
  const ParticleSet a = sample_particles();
  write_particles_vtu(a, file);
  const ParticleSet b = read_particles_vtu(file, 3);
  REQUIRE(b.size() == a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(b.x[i] == a.x[i]);
    CHECK(b.z[i] == a.z[i]);
    CHECK(b.w[i] == a.w[i]);
    CHECK(b.rho[i] == a.rho[i]);
    CHECK(b.p[i] == a.p[i]);
    CHECK(b.mass[i] == a.mass[i]);
    CHECK(b.phase[i] == a.phase[i]);
    CHECK(b.kind[i] == a.kind[i]);
    CHECK(b.id[i] == a.id[i]);
  }
  CHECK_FALSE(std::filesystem::exists(file + ".part"));
}

TEST_CASE("A truncated VTU file is rejected with its name", "[io][vtu][bad-input][quick]") {
  const auto dir = test_support::temp_dir("vtu-trunc");
  const auto file = (dir / "p.vtu").string();
  write_particles_vtu(sample_particles(), file);
  const std::string text = test_support::read_file(file);
  test_support::write_file(file, text.substr(0, text.size() * 2 / 3));
  CHECK_THROWS_WITH(read_particles_vtu(file, 3), ContainsSubstring("p.vtu"));
  CHECK_THROWS_AS(read_particles_vtu((dir / "missing.vtu").string(), 3), InputError);
}

TEST_CASE("params.yaml round-trips", "[io][params][quick]") {
  Params prm;
  prm.case_name = "roundtrip";
  prm.dimension = 2;
  prm.h = 0.013;
  prm.spacing = 0.01;
  prm.cell_size = 0.026;
  prm.domain_max = {1, 0, 2};
  prm.periodic = {true, false, false};
  prm.gravity = {0, 0, -9.81};
  Phase water;
  water.name = "water";
  water.B = 14285.7;
  water.particle_mass = 0.1;
  Phase air = water;
  air.name = "air";
  air.rho0 = 1.25;
  air.gamma = 1.4;
  air.viscosity_model = ViscosityModel::Laminar;
  air.viscosity = 1.5e-5;
  prm.phases = {water, air};
  prm.surface_tension = {{0, 1, 0.07, ""}};
  prm.time.scheme = TimeScheme::Symplectic;
  prm.density_filter = {DensityFilterType::Shepard, 20};
  prm.total_particles = 10;
  const auto dir = test_support::temp_dir("params");
  const auto file = (dir / "params.yaml").string();
  write_params(prm, file);
  const Params back = read_params(file);
  CHECK(back.case_name == "roundtrip");
  CHECK(back.dimension == 2);
  CHECK(back.h == prm.h);
  CHECK(back.periodic[0]);
  CHECK_FALSE(back.periodic[2]);
  CHECK(back.gravity[2] == -9.81);
  REQUIRE(back.phases.size() == 2);
  CHECK(back.phases[1].viscosity_model == ViscosityModel::Laminar);
  CHECK(back.phases[1].viscosity == 1.5e-5);
  CHECK(back.phases[1].gamma == 1.4);
  REQUIRE(back.surface_tension.size() == 1);
  CHECK(back.surface_tension[0].sigma == 0.07);
  CHECK(back.time.scheme == TimeScheme::Symplectic);
  CHECK(back.density_filter.type == DensityFilterType::Shepard);
  CHECK(back.density_filter.interval == 20);
}

TEST_CASE("A truncated IPART is reported with the row count", "[io][sphysics][bad-input][quick]") {
  const auto dir = test_support::temp_dir("ipart");
  const auto file = (dir / "IPART").string();
  test_support::write_file(file,
                           "  0.1E+00  0.2E+00  0.0E+00  0.0E+00  0.1E+04  0.0E+00  0.45E+00\n");
  CHECK_THROWS_WITH(sphysics::read_part(file, 2, 3, 0, 0),
                    ContainsSubstring("ends after 1 particle rows"));
  test_support::write_file(file, "  0.1E+00  0.2E+00  0.0E+00\n");
  CHECK_THROWS_WITH(sphysics::read_part(file, 2, 1, 0, 0),
                    ContainsSubstring("IPART:1: expected 7 columns"));
}

TEST_CASE("Inputs the fuzzers found are refused with one line (tests/fuzz/regressions)",
          "[io][bad-input][fuzz][quick]") {
  const fs::path dir = fs::path(INTUSPH_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
  // An INDAT integer entry beyond int (was undefined behaviour in the cast).
  CHECK_THROWS_AS(sphysics::params_from_indat(
                      sphysics::read_indat((dir / "indat_huge_integer").string()), 2, "INDAT"),
                  InputError);
  // An answer-file integer beyond int (the same, in the answer reader).
  CHECK_THROWS_AS(gen::read_sphysics_answers((dir / "answer_huge_integer.txt").string()),
                  InputError);
  // A periodicity flag of 6.7e122 (the same, found in a 10-minute run).
  CHECK_THROWS_AS(
      gen::read_sphysics_answers((dir / "answer_periodic_flag_beyond_int.txt").string()),
      InputError);
  // A ',' at the top of a case file: yaml-cpp 0.7's LoadAll never returned (found by the
  // case_yaml fuzzer in a 10-minute run).
  CHECK_THROWS_WITH(gen::read_case((dir / "case_yaml_stray_comma.yaml").string()),
                    ContainsSubstring("case_yaml_stray_comma.yaml:1: YAML syntax error"));
  // The same in a params.yaml (found by the params_yaml fuzzer).
  CHECK_THROWS_AS(read_params((dir / "params_yaml_stray_comma.yaml").string()), InputError);
  // Every damaged VTU the fuzzers found (each once a crash, hang or runaway allocation in
  // VTK), with the cause its one line names ("" where VTK's own message is the cause). Every
  // vtu_* file of the folder must be listed.
  struct Damaged {
    const char* file;
    const char* cause;
  };
  const Damaged damaged[] = {
      // A compression header declaring a block of petabytes (was std::bad_alloc).
      {"vtu_corrupt_block_size.vtu", ""},
      // One declaring 6.6 TB, refused from its header before VTK allocates anything.
      {"vtu_out_of_memory_block.vtu", "a data block's size is corrupt"},
      // One whose header the pre-check does not parse as ours: VTK's bad_alloc, one line.
      {"vtu_huge_compressed_block.vtu", ""},
      // A block size of 0 (VTK divides by it: SIGFPE).
      {"vtu_zero_block_size.vtu", "a data block's size is corrupt"},
      // No blocks but a block size of exabytes (VTK allocates it).
      {"vtu_empty_array_huge_block.vtu", "a data block's size is corrupt"},
      // No blocks but a last block of 156 bytes (VTK reads block 0 from a null buffer).
      {"vtu_no_blocks_but_data.vtu", "a data block's size is corrupt"},
      // A byte before the appended data's '_' (VTK reads every header one byte off).
      {"vtu_appended_data_misaligned.vtu", "does not start with '_'"},
      // A damaged piece on which VTK 9.1 leaks an array (suppressed in tests/fuzz/lsan.supp).
      {"vtu_vtk_leak_damaged_piece.vtu", ""},
      // Found by the PVTU/merge fuzzer (tests/fuzz/merge_fuzz.py) in pieces of a distributed
      // run, which carry field data; each crashed or hung intusph-sph's reader too:
      {"vtu_negative_tuple_count.vtu", "NumberOfTuples is negative"},           // SIGSEGV
      {"vtu_offset_minus_inf.vtu", "an array's offset is not a number"},        // SIGSEGV
      {"vtu_field_data_unknown_type.vtu", "an array of unknown type 'Float0'"}, // SIGSEGV
      {"vtu_negative_components.vtu", "an array of -1 components"},             // SIGABRT
      // A string array read from a double's bytes (SIGSEGV).
      {"vtu_overlapping_arrays.vtu", "two arrays' data overlap"},
      // VTK hung allocating 2^31 - 1 components.
      {"vtu_components_beyond_file.vtu", "2147483647 components is more than the file can hold"},
  };
  for (const auto& [file, cause] : damaged) {
    INFO(file);
    CHECK_THROWS_WITH(read_particles_vtu((dir / file).string(), 2),
                      ContainsSubstring(std::string(file) + ": not a readable VTU particle file") &&
                          ContainsSubstring(cause));
  }
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("vtu_", 0) != 0) continue;
    INFO(name << " is not in the list above");
    CHECK(std::any_of(std::begin(damaged), std::end(damaged),
                      [&](const Damaged& d) { return name == d.file; }));
  }
}

TEST_CASE("The checkpoint fuzzer's seed is a valid checkpoint, and one flipped byte is refused",
          "[io][checkpoint][fuzz][quick]") {
  const fs::path seed =
      fs::path(INTUSPH_SOURCE_DIR) / "tests" / "fuzz" / "corpus" / "checkpoint" / "seed_2d_16.bin";
  ParticleState<2> s = fuzz::checkpoint_state();
  const Checkpoint c = read_checkpoint<2>(seed, fuzz::checkpoint_expectation(), s);
  const Checkpoint expected = fuzz::checkpoint_seed();
  CHECK(c.clock.step == expected.clock.step);
  CHECK(c.pvd == expected.pvd);
  CHECK(c.insertion_states == expected.insertion_states);
  CHECK(s.id[0] == 15);
  CHECK(s.rho[15] == 1015.0);
  InsertionState insertion;
  CHECK(insertion.deserialise(c.insertion_states.at(0)));
  CHECK_FALSE(insertion.deserialise("1 2 nan"));

  // The harness's writer reproduces the stored seed byte for byte.
  const auto dir = test_support::temp_dir("checkpoint-seed");
  write_checkpoint<2>(dir / "state.bin", expected, fuzz::checkpoint_state());
  const auto bytes = [](const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  std::string image = bytes(dir / "state.bin");
  CHECK(image == bytes(seed));
  // A flip in the particle arrays is caught by the CRC; one in the precision (bytes 12-15) or
  // the count (16-23) by the header checks.
  for (const std::size_t at : {image.size() / 2, std::size_t{12}, std::size_t{16}}) {
    std::string flipped = image;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x10);
    test_support::write_file((dir / "flipped.bin").string(), flipped);
    ParticleState<2> t = fuzz::checkpoint_state();
    CHECK_THROWS_WITH(read_checkpoint<2>(dir / "flipped.bin", fuzz::checkpoint_expectation(), t),
                      ContainsSubstring("flipped.bin: checkpoint"));
  }
}
