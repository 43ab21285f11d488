// Bad input to intusph-gen: a one-line error naming file, line and key, exit status 2, and
// the run directory left untouched.
#include "sph/io/error.hpp"
#include "sph/io/vtu_io.hpp"
#include "test_support.hpp"

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;
using Catch::Matchers::ContainsSubstring;

namespace {
const std::string kGoodCase = R"(name: tiny
dimension: 2
spacing: 0.1
domain: {min: [0, 0], max: [1, 1]}
gravity: [0, -9.81]
phases:
  - {name: water, rho0: 1000, sound_speed: 20, viscosity: {model: artificial, alpha: 0.1}}
  - {name: air, rho0: 1.2, sound_speed: 50, gamma: 1.4, viscosity: {model: artificial, alpha: 1}}
time: {end: 0.1, output_interval: 0.01}
fluid:
  - {phase: water, box: {min: [0, 0], max: [1, 0.5]}}
walls:
  container: [x-, x+, z-]
)";

// A process id that does not run now (for staging folders a killed generation left).
long dead_process_id() {
  long pid = 4190000;
  while (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH)
    ++pid;
  return pid;
}

struct GenRun {
  test_support::CommandResult result;
  bool untouched = false;
};

// Runs intusph-gen on `text` into a run directory that already holds a marker file.
GenRun run_gen(const std::string& text, const std::string& tag) {
  const fs::path dir = test_support::temp_dir("bad-" + tag);
  const fs::path file = dir / "case.yaml";
  test_support::write_file(file, text);
  const fs::path run = dir / "run";
  fs::create_directories(run);
  test_support::write_file(run / "marker", "previous run");
  GenRun out;
  out.result = test_support::run(std::string(INTUSPH_GEN_EXE) + " '" + file.string() + "' -o '" +
                                 run.string() + "'");
  out.untouched = fs::exists(run / "marker") && !fs::exists(run / "params.yaml");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir))
    ++entries;
  out.untouched = out.untouched && entries == 2; // no staging directory left behind
  return out;
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

void expect_error(const GenRun& run, const std::string& fragment) {
  INFO(run.result.output);
  CHECK(run.result.status == 2);
  CHECK_THAT(run.result.output, ContainsSubstring("intusph-gen: error: "));
  CHECK_THAT(run.result.output, ContainsSubstring(fragment));
  CHECK(std::count(run.result.output.begin(), run.result.output.end(), '\n') == 1);
  CHECK(run.untouched);
}

// DIR/case.yaml holds the good case, generated into `run`: a run directory to misuse.
void generate_good_run(const fs::path& dir, const fs::path& run) {
  test_support::write_file(dir / "case.yaml", kGoodCase);
  REQUIRE(test_support::run(std::string(INTUSPH_GEN_EXE) + " '" + (dir / "case.yaml").string() +
                            "' -o '" + run.string() + "'")
              .status == 0);
}
} // namespace

TEST_CASE("The good case replaces an earlier run directory", "[gen][bad-input][quick]") {
  const fs::path dir = test_support::temp_dir("good");
  const fs::path file = dir / "case.yaml", run = dir / "run";
  test_support::write_file(file, kGoodCase);
  const std::string gen = std::string(INTUSPH_GEN_EXE) + " '" + file.string() + "' -o '";
  const auto first = test_support::run(gen + run.string() + "'");
  INFO(first.output);
  REQUIRE(first.status == 0);
  CHECK_THAT(first.output, ContainsSubstring("phase water"));
  CHECK(fs::exists(run / ".intusph-run"));
  test_support::write_file(run / "notes.txt", "from the first run");
  const auto second = test_support::run(gen + run.string() + "'");
  INFO(second.output);
  CHECK(second.status == 0);
  CHECK_FALSE(fs::exists(run / "notes.txt")); // an earlier run is replaced whole
}

TEST_CASE("intusph-gen -o never replaces what is not an earlier run directory unless --force",
          "[gen][bad-input][quick]") {
  const fs::path dir = test_support::temp_dir("gen-output-guard");
  const fs::path file = dir / "case.yaml";
  test_support::write_file(file, kGoodCase);
  const std::string gen = std::string(INTUSPH_GEN_EXE) + " '" + file.string() + "' -o '";
  // A folder of earlier runs (as `-o runs` once deleted every run under runs/).
  const fs::path runs = dir / "runs";
  REQUIRE(test_support::run(gen + (runs / "a").string() + "'").status == 0);
  auto r = test_support::run(gen + runs.string() + "'");
  INFO(r.output);
  CHECK(r.status == 2);
  CHECK_THAT(r.output,
             ContainsSubstring("is not an intusph run directory") && ContainsSubstring("--force"));
  CHECK(fs::exists(runs / "a" / "params.yaml"));
  // The case's own folder, and an existing file.
  r = test_support::run(gen + dir.string() + "'");
  CHECK(r.status == 2);
  CHECK(fs::exists(file));
  const fs::path plain = dir / "results.csv";
  test_support::write_file(plain, "keep me");
  r = test_support::run(gen + plain.string() + "'");
  CHECK(r.status == 2);
  CHECK(test_support::read_file(plain) == "keep me");
  std::size_t entries = 0; // and no staging folder left beside them
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir))
    ++entries;
  CHECK(entries == 3);
  // --force replaces it, as asked.
  r = test_support::run(gen + plain.string() + "' --force");
  CHECK(r.status == 0);
  CHECK(fs::is_directory(plain));
}

TEST_CASE("A misspelt key is rejected with the nearest valid key", "[gen][bad-input][quick]") {
  expect_error(run_gen(replace(kGoodCase, "spacing:", "spacng:"), "key"),
               "case.yaml:3: unknown key 'spacng' (did you mean 'spacing'?)");
  expect_error(run_gen(replace(kGoodCase, "output_interval", "output_intervall"), "nested"),
               "unknown key 'time.output_intervall' (did you mean 'output_interval'?)");
}

TEST_CASE("A wrong type names file, line and key", "[gen][bad-input][quick]") {
  expect_error(run_gen(replace(kGoodCase, "spacing: 0.1", "spacing: fine"), "type"),
               "case.yaml:3: 'spacing': expected a number, got 'fine'");
}

TEST_CASE("A missing required key is named", "[gen][bad-input][quick]") {
  expect_error(run_gen(replace(kGoodCase, "time: {end: 0.1, output_interval: 0.01}",
                               "time: {output_interval: 0.01}"),
                       "missing"),
               "'time': missing required key 'end'");
}

TEST_CASE("A CFL number above 1 is rejected (1e300 once overflowed the cell grid)",
          "[gen][bad-input][quick]") {
  const auto r =
      run_gen(replace(kGoodCase, "time: {end: 0.1,", "time: {cfl: 1.0e300, end: 0.1,"), "cfl");
  CHECK(r.result.status == 2);
  CHECK_THAT(r.result.output,
             ContainsSubstring("'time.cfl': expected a value in (0, 1] (CFL number (5.85))"));
  CHECK(r.untouched);
}

TEST_CASE("A non-positive spacing is rejected", "[gen][bad-input][quick]") {
  expect_error(run_gen(replace(kGoodCase, "spacing: 0.1", "spacing: -0.1"), "spacing"),
               "'spacing': expected a value > 0 (particle spacing dx), got -0.1");
}

TEST_CASE("A region outside the domain is rejected", "[gen][bad-input][quick]") {
  expect_error(run_gen(replace(kGoodCase, "max: [1, 0.5]", "max: [1.5, 0.5]"), "outside"),
               "region lies partly outside the domain along x");
}

TEST_CASE("Phases that partly overlap are rejected", "[gen][bad-input][quick]") {
  const std::string text = kGoodCase + "  # second region\n";
  const std::string overlapping =
      replace(text, "  - {phase: water, box: {min: [0, 0], max: [1, 0.5]}}",
              "  - {phase: water, box: {min: [0, 0], max: [1, 0.5]}}\n"
              "  - {phase: air, circle: {centre: [0.5, 0.5], radius: 0.2}}");
  expect_error(run_gen(overlapping, "overlap"), "region partly overlaps");
}

TEST_CASE("An unknown phase in a region is named", "[gen][bad-input][quick]") {
  expect_error(run_gen(replace(kGoodCase, "{phase: water, box", "{phase: oil, box"), "phase"),
               "unknown phase 'oil'");
}

TEST_CASE("A surface tension pair naming an unknown phase is named", "[gen][bad-input][quick]") {
  const std::string text =
      kGoodCase + "surface_tension:\n  - {phases: [water, oil], sigma: 0.07}\n";
  expect_error(run_gen(text, "tension"), "'surface_tension[0].phases[1]': unknown phase 'oil'");
}

TEST_CASE("A reservoir phase without a pressure is rejected", "[gen][bad-input][quick]") {
  const std::string empty = replace(kGoodCase, "gamma: 1.4,", "gamma: 1.4, reservoir_pressure: ,");
  expect_error(run_gen(empty, "reservoir"), "'phases[1].reservoir_pressure': expected a number");
  const std::string negative =
      replace(kGoodCase, "gamma: 1.4,", "gamma: 1.4, reservoir_pressure: -1,");
  expect_error(run_gen(negative, "reservoir-negative"), "'phases[1].reservoir_pressure'");
  // A flag alone is no reservoir: the key list points to reservoir_pressure.
  const std::string flag = replace(kGoodCase, "gamma: 1.4,", "gamma: 1.4, reservoir: true,");
  expect_error(run_gen(flag, "reservoir-flag"), "reservoir_pressure");
}

TEST_CASE("A SPHysics answer file that ends early is rejected", "[gen][bad-input][quick]") {
  const fs::path dir = test_support::temp_dir("bad-answers");
  const fs::path answers = dir / "Case1.txt";
  test_support::write_file(answers, "0  start\n5  kernel\n1  algorithm\n");
  const fs::path run = dir / "run";
  const auto result = test_support::run(std::string(INTUSPH_GEN_EXE) + " --from-sphysics '" +
                                        answers.string() + "' -o '" + run.string() + "'");
  INFO(result.output);
  CHECK(result.status == 2);
  CHECK_THAT(result.output,
             ContainsSubstring("Case1.txt:4: answer file ends early: expected density filter"));
  CHECK_FALSE(fs::exists(run));
}

TEST_CASE("A key given twice is an error naming both lines, not a silent first-wins",
          "[gen][bad-input][quick]") {
  expect_error(run_gen(replace(kGoodCase, "spacing: 0.1", "spacing: 0.1\nspacing: 0.05"), "dup"),
               "case.yaml:4: duplicate key 'spacing' (first given on line 3)");
  expect_error(run_gen(replace(kGoodCase, "end: 0.1,", "end: 0.1, end: 0.2,"), "dup-nested"),
               "duplicate key 'time.end'");
}

TEST_CASE("A case file of two YAML documents is refused, not read as its first (issue 32)",
          "[gen][bad-input][quick]") {
  expect_error(run_gen(kGoodCase + "---\n" + kGoodCase, "two-documents"),
               "case.yaml: holds 2 YAML documents (separated by '---'); expected one");
}

TEST_CASE("A summary.json that cannot be replaced is exit 4 with one line, not exit 0 beside the "
          "old one; more threads than 4 per core are refused (issue 32)",
          "[sph][bad-input][quick]") {
  const fs::path dir = test_support::temp_dir("summary-blocked");
  const fs::path run = dir / "run";
  generate_good_run(dir, run);
  // (As root a read-only folder is still writable; a folder in the summary's place is not.)
  fs::create_directories(run / "summary.json" / "keep");
  const auto r =
      test_support::run(std::string(INTUSPH_SPH_EXE) + " '" + run.string() + "' --quiet --steps 3");
  INFO(r.output);
  CHECK(r.status == 4);
  CHECK_THAT(r.output, ContainsSubstring("intusph-sph: error: ") &&
                           ContainsSubstring("summary.json: cannot be replaced"));
  CHECK(r.output.find("error:") == r.output.rfind("error:")); // one line
  CHECK_THAT(r.output, !ContainsSubstring("finished:"));
  const auto threads =
      test_support::run(std::string(INTUSPH_SPH_EXE) + " '" + run.string() + "' --threads 100000");
  CHECK(threads.status == 2);
  CHECK_THAT(threads.output, ContainsSubstring("--threads: 100000 is more than 4 per core"));
}

TEST_CASE("Every input is a regular file of bounded size: a device, a folder or a huge table "
          "is refused with one line (issue 32)",
          "[gen][analytic][bad-input][quick]") {
  const std::string gen = INTUSPH_GEN_EXE, analytic = INTUSPH_ANALYTIC_EXE;
  const fs::path dir = test_support::temp_dir("input-files");
  // /dev/zero once made intusph-analytic read forever.
  const auto zero =
      test_support::run(analytic + " expansion --fire iso834 --steel-history /dev/zero");
  INFO(zero.output);
  CHECK(zero.status == 2);
  CHECK_THAT(zero.output, ContainsSubstring("/dev/zero: not a regular file (a device, a pipe or a "
                                            "socket, which could be read forever)"));
  const auto folder =
      test_support::run(gen + " '" + dir.string() + "' -o '" + (dir / "out").string() + "'");
  CHECK(folder.status == 2);
  CHECK_THAT(folder.output, ContainsSubstring(": a folder, not a file; expected a YAML file"));
  CHECK(!fs::exists(dir / "out"));
  // A sparse 65 MiB table: refused by its size before a byte is read.
  const fs::path huge = dir / "viscosity.csv";
  test_support::write_file(huge, "temperature_C,viscosity_Pa_s\n");
  fs::resize_file(huge, 65ull << 20);
  const auto big = test_support::run(analytic + " expansion --specimen B08ISO --viscosity '" +
                                     huge.string() + "'");
  CHECK(big.status == 2);
  CHECK_THAT(big.output, ContainsSubstring("68157440 bytes, more than the 64 MiB that a "));
  CHECK(big.output.find("error:") == big.output.rfind("error:"));
}

TEST_CASE("A run directory has one writer: a second intusph-sph or an intusph-gen replacing it "
          "while a run writes is refused with the holder's pid (issue 32)",
          "[gen][sph][bad-input]") {
  const std::string gen = INTUSPH_GEN_EXE, sph = INTUSPH_SPH_EXE;
  const fs::path dir = test_support::temp_dir("run-lock");
  const fs::path run = dir / "run";
  test_support::write_file(dir / "case.yaml", kGoodCase);
  const std::string make =
      gen + " '" + (dir / "case.yaml").string() + "' -o '" + run.string() + "'";
  REQUIRE(test_support::run(make).status == 0);
  // The first run holds the lock while the others try (it waits for the lock file to name
  // it, then is killed: a killed holder leaves the lock free).
  // (SPH, RUN, LOCK and MAKE stand for the paths, replaced below.)
  std::string script = R"SH(SPH RUN --quiet --end 1e5 --steps 100000000 > /dev/null 2>&1 & first=$!
for i in $(seq 200); do grep -q intusph-sph LOCK 2>/dev/null && break; sleep 0.05; done
SPH RUN --quiet --restart; echo "second: $?"
MAKE; echo "gen: $?"
kill $first; wait $first 2>/dev/null
SPH RUN --quiet --steps 2 > /dev/null; echo "after: $?"
)SH";
  const auto replace = [&](const std::string& key, const std::string& value) {
    for (auto at = script.find(key); at != std::string::npos;
         at = script.find(key, at + value.size()))
      script.replace(at, key.size(), value);
  };
  replace("SPH", "'" + sph + "'");
  replace("RUN", "'" + run.string() + "'");
  replace("LOCK", "'" + (run / ".intusph-lock").string() + "'");
  replace("MAKE", make);
  test_support::write_file(dir / "race.sh", script);
  const auto r = test_support::run("bash '" + (dir / "race.sh").string() + "'");
  INFO(r.output);
  CHECK_THAT(r.output, ContainsSubstring("second: 2") && ContainsSubstring("gen: 2") &&
                           ContainsSubstring("after: 0"));
  CHECK_THAT(r.output, ContainsSubstring(run.string() + ": in use by intusph-sph (pid "));
  CHECK(fs::exists(run / "params.yaml")); // intusph-gen replaced nothing
}

TEST_CASE("intusph-gen -o replaces a folder with a params.yaml only if it holds nothing but a "
          "run's files "
          "(issue 32)",
          "[gen][bad-input][quick]") {
  const fs::path dir = test_support::temp_dir("weak-mark");
  const fs::path target = dir / "mine";
  fs::create_directories(target);
  test_support::write_file(target / "params.yaml", "format: intusph-params-1\n");
  test_support::write_file(target / "thesis.tex", "a user's own file\n");
  test_support::write_file(dir / "case.yaml", kGoodCase);
  const std::string make = std::string(INTUSPH_GEN_EXE) + " '" + (dir / "case.yaml").string() +
                           "' -o '" + target.string() + "'";
  const auto refused = test_support::run(make);
  CHECK(refused.status == 2);
  CHECK_THAT(refused.output, ContainsSubstring("exists and is not an intusph run directory"));
  CHECK(fs::exists(target / "thesis.tex"));
  fs::remove(target / "thesis.tex"); // a run from before the marker: replaced
  CHECK(test_support::run(make).status == 0);
  CHECK(fs::exists(target / ".intusph-run"));
}

TEST_CASE("A damaged AVX2 build beside intusph-sph is not exec'd: one warning, the portable "
          "build runs (issue 32)",
          "[sph][bad-input][quick]") {
  const fs::path bin = fs::path(INTUSPH_SPH_EXE).parent_path();
  const fs::path sibling = bin / "intusph-sph-x86-64-v3";
  if (!fs::exists(sibling)) return; // built without the level builds: nothing to check
  const fs::path dir = test_support::temp_dir("damaged-isa");
  fs::copy_file(INTUSPH_SPH_EXE, dir / "intusph-sph");
  fs::permissions(dir / "intusph-sph", fs::perms::owner_all);
  // The first 64 kB of the real one: an ELF header whose segments run past the end.
  const std::string whole = test_support::read_file(sibling);
  test_support::write_file(dir / "intusph-sph-x86-64-v3", whole.substr(0, 65536));
  fs::permissions(dir / "intusph-sph-x86-64-v3", fs::perms::owner_all);
  generate_good_run(dir, dir / "run");
  const auto r = test_support::run("'" + (dir / "intusph-sph").string() + "' '" +
                                   (dir / "run").string() + "' --steps 2");
  INFO(r.output);
  // Where the CPU lacks AVX2 the sibling is never tried; where it has it (the real build
  // beside the real sibling says so), the probe must fail and say so.
  const auto real = test_support::run(std::string(INTUSPH_SPH_EXE) + " '" + (dir / "run").string() +
                                      "' --steps 1");
  if (real.output.find("x86-64-v3 build") != std::string::npos) {
    CHECK_THAT(r.output, ContainsSubstring("intusph-sph-x86-64-v3 does not run ("));
    CHECK_THAT(r.output, ContainsSubstring("Running the portable build"));
    const auto insisted =
        test_support::run("INTUSPH_ISA=x86-64-v3 '" + (dir / "intusph-sph").string() + "' '" +
                          (dir / "run").string() + "' --steps 2");
    CHECK(insisted.status == 2);
    CHECK_THAT(insisted.output, ContainsSubstring("does not run"));
  }
  CHECK(r.status == 0);
  CHECK_THAT(r.output, ContainsSubstring("x86-64 build") && !ContainsSubstring("x86-64-v3 build"));
}

TEST_CASE("A record named in a specimen table stays inside the table's folder or the data folder "
          "(issue 32)",
          "[analytic][bad-input][quick]") {
  const fs::path dir = test_support::temp_dir("confined") / "tables";
  fs::create_directories(dir);
  fs::create_directories(dir.parent_path() / "elsewhere");
  test_support::write_file(dir.parent_path() / "elsewhere" / "secret.csv", "root:x:0:0\n");
  fs::create_symlink(dir.parent_path() / "elsewhere", dir / "link");
  const std::string header =
      "id,heating,steel_mm,dft_mm,measured_E,zhang_E,thesis_E,steel_history\n";
  for (const std::string cell : {"../elsewhere/secret.csv", "/etc/passwd", "link/secret.csv"}) {
    test_support::write_file(dir / "specimens.csv",
                             header + "B08ISO,iso834,10,0.8670,23.0,25.7,28.47," + cell + "\n");
    const auto r = test_support::run(std::string(INTUSPH_ANALYTIC_EXE) +
                                     " expansion --specimen B08ISO --specimens '" +
                                     (dir / "specimens.csv").string() + "'");
    INFO(r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, ContainsSubstring("specimens.csv:2: steel_history: '" + cell +
                                           "' leaves the table's folder"));
    CHECK_THAT(r.output, !ContainsSubstring("root:"));
  }
}

TEST_CASE("A particle thrown far out (velocity 1e200) is a breakdown with last_good.vtu and "
          "summary.json, not a crash or a bare 'cell grid too large' (issue 32)",
          "[sph][bad-input][quick]") {
  const fs::path dir = test_support::temp_dir("thrown-out");
  // The SPHysics dam break (its clock deactivates the particle, as the original does, and its
  // log line once crashed on the infinite position) and a case of intusph's own.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"sphysics", "--from-sphysics '" +
                       (fs::path(INTUSPH_SOURCE_DIR) / "cases/dambreak_2d/Case1.txt").string() +
                       "'"},
      {"yaml", "'" +
                   (fs::path(INTUSPH_SOURCE_DIR) / "cases/hydrostatic_tank_2d/case.yaml").string() +
                   "'"}};
  for (const auto& [name, input] : cases) {
    const fs::path run = dir / name;
    REQUIRE(
        test_support::run(std::string(INTUSPH_GEN_EXE) + " " + input + " -o '" + run.string() + "'")
            .status == 0);
    // The last fluid particle given a horizontal velocity of 1e200 m/s.
    intusph::ParticleSet p = intusph::read_particles_vtu((run / "particles.vtu").string(), 2);
    std::size_t k = p.size() - 1;
    while (p.kind[k] != static_cast<std::uint8_t>(intusph::ParticleKind::Fluid))
      --k;
    p.u[k] = 1e200;
    intusph::write_particles_vtu(p, (run / "particles.vtu").string());
    const auto r = test_support::run(std::string(INTUSPH_SPH_EXE) + " '" + run.string() +
                                     "' --steps 5 --quiet");
    INFO(name << ": " << r.output);
    CHECK(r.status == 3);
    CHECK_THAT(r.output, ContainsSubstring("run stopped: "));
    CHECK(fs::exists(run / "output" / "last_good.vtu"));
    CHECK_THAT(test_support::read_file(run / "summary.json"),
               ContainsSubstring("\"exit_reason\": \"broke down\""));
  }
}

TEST_CASE("Two Ctrl-C 10 ms apart still end the run with its checkpoint and summary (issue 32)",
          "[sph][bad-input]") {
  const fs::path dir = test_support::temp_dir("double-interrupt");
  const fs::path run = dir / "run";
  generate_good_run(dir, run);
  // Started, holding its lock and past its first steps (diagnostics rows), then two signals.
  std::string script = R"SH(SPH RUN --quiet --end 1e5 --steps 100000000 > /dev/null 2> ERR & pid=$!
for i in $(seq 400); do [ "$(wc -l < DIAG 2>/dev/null || echo 0)" -gt 3 ] && break; sleep 0.05; done
kill -INT $pid; sleep 0.01; kill -INT $pid; wait $pid; echo "status: $?"
)SH";
  for (const auto& [key, value] :
       {std::pair<std::string, std::string>{"SPH", "'" + std::string(INTUSPH_SPH_EXE) + "'"},
        {"RUN", "'" + run.string() + "'"},
        {"ERR", "'" + (dir / "err").string() + "'"},
        {"DIAG", "'" + (run / "diagnostics.csv").string() + "'"}})
    script.replace(script.find(key), key.size(), value);
  test_support::write_file(dir / "twice.sh", script);
  const auto r = test_support::run("bash '" + (dir / "twice.sh").string() + "'");
  INFO(r.output << test_support::read_file(dir / "err"));
  CHECK_THAT(r.output, ContainsSubstring("status: 130"));
  CHECK(fs::exists(run / "checkpoint" / "state.bin"));
  CHECK_THAT(test_support::read_file(run / "summary.json"), ContainsSubstring("interrupted"));
}

TEST_CASE("intusph-analytic -o into a folder it cannot write fails before it computes (issue 32)",
          "[analytic][bad-input][quick]") {
  // /sys refuses new files even to root.
  const auto r = test_support::run(std::string(INTUSPH_ANALYTIC_EXE) +
                                   " steel --fire iso834 --section-factor 200 -o /sys/steel.csv");
  INFO(r.output);
  CHECK(r.status == 4);
  CHECK_THAT(r.output, ContainsSubstring(
                           "intusph-analytic: error: /sys/steel.csv: cannot write into /sys ("));
  CHECK_THAT(r.output, !ContainsSubstring("steel reaches")); // no result printed, then lost
}

TEST_CASE("A failed write to standard output is exit 4 with one line, not exit 0 (issue 32)",
          "[gen][analytic][bad-input][quick]") {
  for (const std::string& command : {std::string("'") + INTUSPH_ANALYTIC_EXE + "' fire iso834",
                                     std::string("'") + INTUSPH_GEN_EXE + "' --list-keys"}) {
    const auto r = test_support::run("sh -c \"" + command + " > /dev/full\"");
    INFO(command << "\n" << r.output);
    CHECK(r.status == 4);
    CHECK_THAT(r.output, ContainsSubstring("error: standard output: write failed"));
  }
}

TEST_CASE("A 100 kB --set key or value is quoted cut to 80 characters, on one line (issue 32)",
          "[gen][bad-input][quick]") {
  const fs::path dir = test_support::temp_dir("long-set");
  test_support::write_file(dir / "case.yaml", kGoodCase);
  const std::string gen = std::string(INTUSPH_GEN_EXE) + " '" + (dir / "case.yaml").string() +
                          "' -o '" + (dir / "run").string() + "' --set ";
  const std::string huge(100000, 'k');
  for (const auto& [set, what] : std::vector<std::pair<std::string, std::string>>{
           {huge + "=1", ": unknown key; intusph-gen --list-keys lists them"},
           {"spacing=[" + huge, ": not a YAML value"},
           {huge, "': expected KEY=VALUE"}}) {
    const auto r = test_support::run(gen + "'" + set + "'");
    INFO(r.output.substr(0, 300));
    CHECK(r.status == 2);
    CHECK(r.output.size() < 300);
    CHECK_THAT(r.output, ContainsSubstring("kkk...") && ContainsSubstring(what));
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  }
  CHECK(intusph::echoed(std::string("a\nb")) == "a?b");
}

TEST_CASE("A YAML syntax error names the line", "[gen][bad-input][quick]") {
  expect_error(run_gen(replace(kGoodCase, "dimension: 2", "dimension: [2"), "syntax"),
               "YAML syntax error");
}

TEST_CASE("Shifting settings outside their ranges are named", "[gen][bad-input][quick]") {
  const std::string with_shifting =
      replace(kGoodCase, "time:", "shifting: {coefficient: 2}\ntime:");
  expect_error(run_gen(replace(with_shifting, "coefficient: 2", "coefficient: 8"), "shift-a"),
               "expected a value in [1, 6] (shifting coefficient A of 5.67)");
  expect_error(
      run_gen(replace(with_shifting, "coefficient: 2", "low_velocity_floor: 0.9"), "shift-d0"),
      "expected a value in [0.001, 0.5] (D0 / h^2, the floor of D (6.7");
  expect_error(run_gen(replace(with_shifting, "coefficient: 2", "concentration_gradient: lind"),
                       "shift-grad"),
               "concentration_gradient");
}

TEST_CASE("Command-line errors of every tool are one line and exit status 2; --help exits 0",
          "[gen][sph][analytic][bad-input][quick]") {
  const std::string gen = INTUSPH_GEN_EXE, sph = INTUSPH_SPH_EXE, analytic = INTUSPH_ANALYTIC_EXE;
  const std::vector<std::pair<std::string, std::string>> errors = {
      {sph + " --bogus", "intusph-sph: error: The following argument was not expected: --bogus"},
      {sph + " RUN --threads abc", "intusph-sph: error: --threads: expected a whole number of at"},
      {gen + " case.yaml -o out --format xml", "intusph-gen: error: --format: xml not in"},
      {gen + " case.yaml", "intusph-gen: error: --output is required"},
      {analytic + " steel --nonsense", "intusph-analytic: error: The following argument was not"},
      // Values a run cannot use: NaN, zero or negative times and counts, and outputs too
      // large to hold (each of these once hung, ran without end or was ignored).
      {sph + " RUN --end nan", "--end: expected a finite number above zero, got nan"},
      {sph + " RUN --end -1", "--end: expected a finite number above zero, got -1"},
      {sph + " RUN --threads 0", "--threads: expected a whole number of at least 1, got 0"},
      {sph + " RUN --steps -1", "--steps: expected a whole number of at least 0, got -1"},
      {sph + " RUN --diagnostics-every 0", "--diagnostics-every: expected a whole number of at"},
      {analytic + " fire iso834 --every 0", "--every: expected a time above zero in s, or with its "
                                            "unit (0.5ms, 90s, 120min, 2h), got 0"},
      {analytic + " patel --end inf", "--end: expected a time above zero in s, or with its unit "
                                      "(0.5ms, 90s, 120min, 2h), got inf"},
      {analytic + " steel --end 1e9", "--end: 1e+09 s (2.78e+05 h) is longer than the 6 h"},
      {analytic + " steel --end 1e9 --force", "--end / --dt: 1e+08 rows asked for, more than the"},
      // Physical quantities: a range check where one applies, and NaN / infinity refused in
      // every number option by parse_command_line even where none does (--limit).
      {analytic + " patel --Pa nan", "--Pa: expected a finite number >= 0, got nan"},
      {analytic + " patel --gas-sound-speed -5", "--gas-sound-speed: expected a finite number"},
      {analytic + " patel --molar-mass 0", "--molar-mass: expected a finite number above zero"},
      {analytic + " steel --limit nan", "--limit: expected a finite number, got nan"},
      {analytic + " expansion --specimen B08ISO --cone -1", "--cone: expected a finite number >="},
      {analytic + " parametric --dfts 1e308", "--dfts: 1e+308 mm is outside the 0.05-20 mm"},
      {analytic + " parametric --dfts 0.001", "--dfts: 0.001 mm is outside the 0.05-20 mm of an "
                                              "intumescent coating (a bare number is in mm"},
      {analytic + " parametric --dfts 1ft", "--dfts: expected thicknesses in mm (or with a unit"},
      {analytic + " parametric --section-factors 5000", "--section-factors: 5000 1/m is outside"},
      {analytic + " expansion --fire iso834 --end 1y", "--end: "},
      {gen + " case.yaml -o ''", "intusph-gen: error: -o: expected the run directory to write"},
  };
  for (const auto& [command, message] : errors) {
    const auto r = test_support::run(command);
    INFO(command << "\n" << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, ContainsSubstring(message));
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
  }
  for (const std::string& tool : {gen, sph, analytic + " steel"})
    CHECK(test_support::run(tool + " --help").status == 0);
}

TEST_CASE("A spacing that would need more particles than the limit is refused before allocating",
          "[gen][bad-input][quick]") {
  expect_error(run_gen(replace(kGoodCase, "spacing: 0.1", "spacing: 1.0e-6"), "huge"),
               "'spacing': 1e-06 m gives up to 1e+12 particles, more than the limit of 5e+07 "
               "(raise it with --max-particles)");
  // The limit is the user's to raise.
  const fs::path dir = test_support::temp_dir("max-particles");
  test_support::write_file(dir / "case.yaml", kGoodCase);
  const auto r =
      test_support::run(std::string(INTUSPH_GEN_EXE) + " '" + (dir / "case.yaml").string() +
                        "' -o '" + (dir / "run").string() + "' --max-particles 100");
  CHECK(r.status == 2);
  CHECK_THAT(r.output, ContainsSubstring("more than the limit of 100"));
}

TEST_CASE("A full disk stops intusph-gen with one line and leaves no run behind",
          "[gen][bad-input][io][quick]") {
  const fs::path dir = test_support::temp_dir("disk-full"), disk = dir / "disk";
  fs::create_directories(disk);
  // A 24 kB file system: too small for the case's particles.vtu.
  if (test_support::run("mount -t tmpfs -o size=24k tmpfs '" + disk.string() + "'").status != 0)
    SKIP("cannot mount a small tmpfs here (needs root): the disk-full test needs one");
  const fs::path file = dir / "case.yaml";
  test_support::write_file(file, replace(kGoodCase, "spacing: 0.1", "spacing: 0.005"));
  const auto r = test_support::run(std::string(INTUSPH_GEN_EXE) + " '" + file.string() + "' -o '" +
                                   (disk / "run").string() + "'");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(disk))
    ++entries;
  test_support::run("umount '" + disk.string() + "'");
  INFO(r.output);
  CHECK(r.status == 4); // an output that could not be written
  CHECK_THAT(r.output, ContainsSubstring("intusph-gen: error: ") &&
                           ContainsSubstring("No space left on device"));
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1); // VTK's own log is silenced
  CHECK(entries == 0); // neither a run nor a staging folder
}

TEST_CASE("Staging folders of killed generations are removed by the next one beside them",
          "[gen][bad-input][quick]") {
  const fs::path dir = test_support::temp_dir("abandoned-staging");
  test_support::write_file(dir / "case.yaml", kGoodCase);
  const long dead = dead_process_id();
  const fs::path abandoned = dir / (".run.staging-" + std::to_string(dead));
  const fs::path alive = dir / (".other.staging-" + std::to_string(::getpid()));
  fs::create_directories(abandoned);
  fs::create_directories(alive);
  test_support::write_file(abandoned / "particles.vtu", "half written");
  const auto r =
      test_support::run(std::string(INTUSPH_GEN_EXE) + " '" + (dir / "case.yaml").string() +
                        "' -o '" + (dir / "run").string() + "'");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK_FALSE(fs::exists(abandoned));
  CHECK(fs::exists(alive)); // its process still runs: not ours to remove
}

TEST_CASE("Ctrl-C while intusph-gen writes leaves the earlier run as it was and no staging folder",
          "[gen][bad-input][io][quick]") {
  const fs::path dir = test_support::temp_dir("gen-interrupt");
  test_support::write_file(dir / "small.yaml", kGoodCase);
  // Half a million particles: their particles.vtu takes about a second to write.
  test_support::write_file(dir / "large.yaml",
                           replace(kGoodCase, "spacing: 0.1", "spacing: 0.001"));
  const std::string gen = std::string(INTUSPH_GEN_EXE) + " '" + dir.string();
  REQUIRE(test_support::run(gen + "/small.yaml' -o '" + (dir / "run").string() + "'").status == 0);
  const std::string before = test_support::read_file(dir / "run" / "params.yaml");
  // Interrupt once the staging folder holds params.yaml, i.e. while particles.vtu is written.
  const auto r = test_support::run(
      "sh -c \"" + gen + "/large.yaml' -o '" + (dir / "run").string() +
      "' & pid=\\$!; n=0; while [ ! -e '" + dir.string() +
      "/.run.staging-'\\$pid/params.yaml ] && [ \\$n -lt 1000 ]; do sleep 0.01; n=\\$((n+1)); "
      "done; kill -INT \\$pid; wait \\$pid\"");
  INFO(r.output);
  CHECK(r.status == 130);
  CHECK_THAT(r.output, ContainsSubstring("intusph-gen: interrupted"));
  CHECK(test_support::read_file(dir / "run" / "params.yaml") == before);
  std::vector<std::string> left;
  for (const auto& e : fs::directory_iterator(dir))
    left.push_back(e.path().filename().string());
  std::sort(left.begin(), left.end());
  CHECK(left == std::vector<std::string>{"large.yaml", "run", "small.yaml"});
}

TEST_CASE("A generation killed between its two renames gets its earlier run back next time",
          "[gen][bad-input][quick]") {
  const fs::path dir = test_support::temp_dir("killed-commit");
  test_support::write_file(dir / "case.yaml", kGoodCase);
  const long dead = dead_process_id();
  // The earlier "first" was moved aside and the new run not yet moved in.
  const fs::path moved_aside = dir / (".first.old-" + std::to_string(dead));
  fs::create_directories(moved_aside);
  test_support::write_file(moved_aside / "notes.txt", "the earlier run");
  const auto r =
      test_support::run(std::string(INTUSPH_GEN_EXE) + " '" + (dir / "case.yaml").string() +
                        "' -o '" + (dir / "second").string() + "'");
  INFO(r.output);
  CHECK(r.status == 0);
  CHECK_FALSE(fs::exists(moved_aside));
  CHECK(test_support::read_file(dir / "first" / "notes.txt") == "the earlier run");
}

TEST_CASE("A disk that fills during a run stops intusph-sph at once with exit 4",
          "[sph][bad-input][io][quick]") {
  const fs::path dir = test_support::temp_dir("sph-disk-full"), disk = dir / "disk";
  fs::create_directories(disk);
  // 64 kB: the run's inputs fit (about 20 kB), a few hundred diagnostics rows do not.
  if (test_support::run("mount -t tmpfs -o size=64k tmpfs '" + disk.string() + "'").status != 0)
    SKIP("cannot mount a small tmpfs here (needs root): the disk-full test needs one");
  test_support::write_file(dir / "case.yaml", kGoodCase);
  const auto gen =
      test_support::run(std::string(INTUSPH_GEN_EXE) + " '" + (dir / "case.yaml").string() +
                        "' -o '" + (disk / "run").string() + "'");
  const auto r = test_support::run(std::string(INTUSPH_SPH_EXE) + " '" + (disk / "run").string() +
                                   "' --quiet --no-vtu --checkpoint-every 0 --end 10");
  test_support::run("umount '" + disk.string() + "'");
  INFO(gen.output << r.output);
  REQUIRE(gen.status == 0);
  CHECK(r.status == 4);
  // The row that did not fit is reported when it fails, not at the end of the run.
  CHECK_THAT(r.output, ContainsSubstring("diagnostics.csv: write failed (disk full?)"));
  CHECK_THAT(r.output, !ContainsSubstring("finished"));
}

TEST_CASE("intusph-analytic -o a device writes through it, never renames a file over it",
          "[analytic][bad-input][io][quick]") {
  const std::string fire = std::string(INTUSPH_ANALYTIC_EXE) + " fire iso834 --end 600";
  const auto to_stdout = test_support::run(fire + " -o /dev/stdout");
  CHECK(to_stdout.status == 0);
  CHECK_THAT(to_stdout.output, ContainsSubstring("time_s,"));
  CHECK(fs::is_symlink("/dev/stdout"));
  const auto full = test_support::run(fire + " -o /dev/full");
  INFO(full.output);
  CHECK(full.status == 4);
  CHECK_THAT(full.output, ContainsSubstring("/dev/full: write failed"));
  CHECK(fs::is_character_file("/dev/full"));
  CHECK_FALSE(fs::exists("/dev/full.part"));
}
