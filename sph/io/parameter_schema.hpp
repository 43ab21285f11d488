// The parameter schema: every key of case.yaml and params.yaml described once (path, type,
// unit, range, default, one-line doc, the Params member it sets), so that reading, checking,
// writing, the key lists, the nearest-key suggestion, the enum names, `intusph-gen
// --list-keys` and `--set key=value` all come from one table (parameter_keys.cpp).
//
// Scalar keys (real, integer, boolean, choice) are read, checked and written by the schema
// itself. Structured keys (phases, fluid regions, walls, points, names that refer to phases)
// are described here for the key lists and the documentation, and read by hand in
// params.cpp / case_spec.cpp, where their cross-references are checked.
#pragma once

#include "sph/io/params.hpp"
#include "sph/io/yaml_reader.hpp"

#include <functional>
#include <iosfwd>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace YAML {
class Emitter;
}

namespace intusph {

// Which files a key belongs to (a bit mask).
enum SchemaFile : unsigned { kCaseFile = 1u, kParamsFile = 2u, kBothFiles = 3u };

enum class SchemaType { Real, Integer, Boolean, Choice, Map, Structured };

struct SchemaBounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;
  bool contains(double x) const {
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
  std::string text() const; // "(0, 1]", "> 0", ">= 1"
};

struct SchemaKey {
  std::string path; // dotted; "[]" marks the entries of a list ("phases[].rho0")
  SchemaType type = SchemaType::Structured;
  unsigned files = kBothFiles;
  unsigned required_in = 0; // files in which the key must be given
  std::string unit;         // "m", "s", "-" ...
  std::string doc;
  SchemaBounds bounds;              // real and integer keys
  std::vector<std::string> choices; // choice keys
  std::string default_text;         // as --list-keys prints it; "" when there is none
  bool flow = false;                // maps: written on one line in params.yaml

  // Scalar keys only: parse and check a value, reset to the default, emit the value.
  std::function<void(Params&, const YamlValue&)> read;
  std::function<void(Params&)> reset;
  std::function<void(YAML::Emitter&, const Params&)> emit;

  std::string name() const; // the last path segment
  std::string parent() const;
  bool scalar() const { return type != SchemaType::Map && type != SchemaType::Structured; }
};

// The names of each option's values, the one table for reading, writing and to_string.
template <class E> const std::vector<std::pair<E, std::string>>& enum_names();
template <class E> std::vector<std::string> enum_choices() {
  std::vector<std::string> out;
  for (const auto& item : enum_names<E>())
    out.push_back(item.second);
  return out;
}
template <class E> E read_enum(const YamlValue& value) {
  const std::string text = value.as_choice(enum_choices<E>());
  for (const auto& [v, n] : enum_names<E>())
    if (n == text) return v;
  return enum_names<E>().front().first;
}

const std::vector<SchemaKey>& parameter_schema();
const SchemaKey* find_schema_key(const std::string& path);

// The keys a map at `prefix` ("" is the top level, "time", "phases[]") may hold in a file.
std::vector<std::string> schema_keys_of(const std::string& prefix, SchemaFile file);

// Reads every scalar key under the map at `prefix` (and under its sub-maps): a key that is
// given is parsed and checked against its range; one that is not takes its default, or is
// reported missing where it is required. Structured keys are left to the caller.
void read_schema_keys(const YamlMap& map, const std::string& prefix, SchemaFile file, Params& prm);

// Writes the keys under `prefix` that params.yaml holds, in schema order, into an open map;
// `structured(out, key)` writes a structured key (it may write nothing).
void write_schema_keys(YAML::Emitter& out, const std::string& prefix, const Params& prm,
                       const std::function<void(YAML::Emitter&, const SchemaKey&)>& structured);

// `intusph-gen --list-keys`: the schema as a table.
void print_schema(std::ostream& out);

// `--set key=value`: splits and checks the key against the schema (a list entry by its
// index, "phases.1.sound_speed"); an unknown key is refused with the nearest valid one.
std::pair<std::string, std::string> parse_override(const std::string& text, SchemaFile file);

} // namespace intusph
