// The parameter schema (sph/io/parameter_schema.hpp): well-formed entries whose defaults are
// the Params defaults, every shipped case read through it, and intusph-gen's --set and
// --list-keys end to end.
#include "gen/case_spec.hpp"
#include "sph/io/parameter_schema.hpp"
#include "test_support.hpp"

#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>

namespace fs = std::filesystem;
using namespace intusph;
using Catch::Matchers::ContainsSubstring;

namespace {
const std::string kGen = std::string(INTUSPH_GEN_EXE);

std::string emitted(const SchemaKey& key, const Params& prm) {
  YAML::Emitter out;
  key.emit(out, prm);
  return out.c_str();
}

std::string case_file(const std::string& name) {
  return (fs::path(INTUSPH_SOURCE_DIR) / "cases" / name / "case.yaml").string();
}
} // namespace

TEST_CASE("Every schema key is well formed and its default is the Params default",
          "[schema][quick]") {
  std::set<std::string> paths;
  for (const auto& key : parameter_schema()) {
    INFO(key.path);
    CHECK(paths.insert(key.path).second); // described once
    CHECK_FALSE(key.doc.empty());
    CHECK((key.files & kBothFiles) != 0);
    if (!key.parent().empty()) {
      std::string list_or_map = key.parent(); // "phases[]": an entry of the list "phases"
      if (list_or_map.size() > 2 && list_or_map.substr(list_or_map.size() - 2) == "[]")
        list_or_map.resize(list_or_map.size() - 2);
      const SchemaKey* parent = find_schema_key(list_or_map);
      REQUIRE(parent != nullptr);
      CHECK((parent->files & key.files) == key.files);
    }
    if (!key.scalar()) continue;
    REQUIRE(key.read);
    REQUIRE(key.reset);
    REQUIRE(key.emit);
    // A default-constructed Params already holds the default (so a key that nobody sets and
    // a key set to its default write the same params.yaml).
    if ((key.required_in & kCaseFile) == 0) {
      const Params plain;
      Params reset = plain;
      key.reset(reset);
      CHECK(emitted(key, reset) == emitted(key, plain));
    }
    if (key.type == SchemaType::Choice) CHECK(key.choices.size() >= 2);
  }
}

TEST_CASE("Every shipped case reads through the schema", "[schema][quick]") {
  for (const auto& entry : fs::directory_iterator(fs::path(INTUSPH_SOURCE_DIR) / "cases")) {
    if (!fs::exists(entry.path() / "case.yaml")) continue;
    INFO(entry.path());
    CHECK_NOTHROW(gen::read_case((entry.path() / "case.yaml").string()));
  }
}

TEST_CASE("intusph-gen --set changes a case as editing its file would, and the run records it",
          "[schema][gen][quick]") {
  const auto dir = test_support::temp_dir("set");
  // By hand: the case's text edited.
  std::string text = test_support::read_file(case_file("hydrostatic_tank_2d"));
  const auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    REQUIRE(at != std::string::npos);
    text.replace(at, from.size(), to);
  };
  replace("spacing: 0.01", "spacing: 0.025");
  replace("end: 2.0", "end: 0.3");
  test_support::write_file(dir / "edited.yaml", text);
  REQUIRE(test_support::run(kGen + " '" + (dir / "edited.yaml").string() + "' -o '" +
                            (dir / "edited").string() + "'")
              .status == 0);
  // The same with --set.
  const auto r = test_support::run(kGen + " '" + case_file("hydrostatic_tank_2d") +
                                   "' --set spacing=0.025 --set time.end=0.3 -o '" +
                                   (dir / "set").string() + "'");
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK(test_support::read_file(dir / "set" / "particles.vtu") ==
        test_support::read_file(dir / "edited" / "particles.vtu"));
  CHECK(test_support::read_file(dir / "set" / "params.yaml") ==
        test_support::read_file(dir / "edited" / "params.yaml"));
  // The run's case.yaml is the case that ran: it regenerates the same run.
  const std::string recorded = test_support::read_file(dir / "set" / "case.yaml");
  CHECK_THAT(recorded, ContainsSubstring("--set spacing=0.025 --set time.end=0.3"));
  REQUIRE(test_support::run(kGen + " '" + (dir / "set" / "case.yaml").string() + "' -o '" +
                            (dir / "again").string() + "'")
              .status == 0);
  CHECK(test_support::read_file(dir / "again" / "particles.vtu") ==
        test_support::read_file(dir / "set" / "particles.vtu"));
  CHECK(test_support::read_file(dir / "again" / "params.yaml") ==
        test_support::read_file(dir / "set" / "params.yaml"));
}

TEST_CASE("A bad --set is one line naming the option, exit 2, and nothing is written",
          "[schema][gen][bad-input][quick]") {
  const auto dir = test_support::temp_dir("set-bad");
  const auto gen_with = [&](const std::string& set) {
    return test_support::run(kGen + " '" + case_file("hydrostatic_tank_2d") + "' --set '" + set +
                             "' -o '" + (dir / "run").string() + "'");
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"time.cfll=0.1", "--set time.cfll: unknown key (did you mean 'time.cfl'?)"},
      {"time.cfl=2", "--set time.cfl: expected a value in (0, 1] (CFL number (5.85)), got 2"},
      {"spacing=fine", "--set spacing: expected a number, got 'fine'"},
      {"phases.3.rho0=1", "--set phases.3.rho0: the list has 1 entries (indices from 0)"},
      {"kernel=wendlnd", "--set kernel: expected one of wendland, cubic, quadratic, gaussian"},
      {"spacing", "--set 'spacing': expected KEY=VALUE"},
      {"spacing=", "--set spacing=: expected a value after '='"}};
  for (const auto& [set, message] : cases) {
    const auto r = gen_with(set);
    INFO(set << ": " << r.output);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, ContainsSubstring(message));
    CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(dir / "run"));
  }
}

TEST_CASE("intusph-gen --list-keys prints the whole schema", "[schema][gen][quick]") {
  const auto r = test_support::run(kGen + " --list-keys");
  REQUIRE(r.status == 0);
  for (const auto& key : parameter_schema()) {
    INFO(key.path);
    CHECK_THAT(r.output, ContainsSubstring(key.path + " "));
  }
  CHECK_THAT(r.output, ContainsSubstring("(0, 1]"));
}
