// Using the schema (parameter_keys.cpp holds the table): lookup, reading and writing a
// YAML subtree key by key, the --list-keys table and --set overrides.
#include "sph/io/parameter_schema.hpp"

#include "sph/io/error.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <type_traits>

namespace intusph {

namespace {
std::vector<std::string> path_segments(const std::string& path) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    out.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) return out;
    start = dot + 1;
  }
}

} // namespace

const SchemaKey* find_schema_key(const std::string& path) {
  for (const auto& key : parameter_schema())
    if (key.path == path) return &key;
  return nullptr;
}

std::vector<std::string> schema_keys_of(const std::string& prefix, SchemaFile file) {
  std::vector<std::string> out;
  for (const auto& key : parameter_schema())
    if ((key.files & file) && key.parent() == prefix) out.push_back(key.name());
  return out;
}

namespace {
bool subtree_required(const std::string& prefix, SchemaFile file) {
  for (const auto& key : parameter_schema())
    if ((key.required_in & file) && key.path.rfind(prefix + ".", 0) == 0) return true;
  return false;
}

void reset_subtree(const std::string& prefix, SchemaFile file, Params& prm) {
  for (const auto& key : parameter_schema())
    if ((key.files & file) && key.scalar() && key.path.rfind(prefix + ".", 0) == 0) key.reset(prm);
}
} // namespace

void read_schema_keys(const YamlMap& map, const std::string& prefix, SchemaFile file, Params& prm) {
  for (const auto& key : parameter_schema()) {
    if (!(key.files & file) || key.parent() != prefix) continue;
    const std::string name = key.name();
    if (key.scalar()) {
      if (map.has(name))
        key.read(prm, map.required(name));
      else if (key.required_in & file)
        map.required(name); // throws: missing required key
      else
        key.reset(prm);
    } else if (key.type == SchemaType::Map) {
      if (map.has(name))
        read_schema_keys(map.required(name).as_map(schema_keys_of(key.path, file)), key.path, file,
                         prm);
      else if (subtree_required(key.path, file))
        map.required(name);
      else
        reset_subtree(key.path, file, prm);
    }
  }
}

void write_schema_keys(YAML::Emitter& out, const std::string& prefix, const Params& prm,
                       const std::function<void(YAML::Emitter&, const SchemaKey&)>& structured) {
  for (const auto& key : parameter_schema()) {
    if (!(key.files & kParamsFile) || key.parent() != prefix) continue;
    if (key.scalar()) {
      out << YAML::Key << key.name() << YAML::Value;
      key.emit(out, prm);
    } else if (key.type == SchemaType::Map) {
      out << YAML::Key << key.name() << YAML::Value;
      if (key.flow) out << YAML::Flow;
      out << YAML::BeginMap;
      write_schema_keys(out, key.path, prm, structured);
      out << YAML::EndMap;
    } else {
      structured(out, key);
    }
  }
}

void print_schema(std::ostream& out) {
  const auto files = [](unsigned f) {
    return f == kBothFiles ? "case, params" : f == kCaseFile ? "case" : "params";
  };
  const auto type_name = [](SchemaType t) {
    switch (t) {
    case SchemaType::Real:
      return "real";
    case SchemaType::Integer:
      return "integer";
    case SchemaType::Boolean:
      return "boolean";
    case SchemaType::Choice:
      return "choice";
    case SchemaType::Map:
      return "map";
    case SchemaType::Structured:
      break;
    }
    return "structured";
  };
  char line[640];
  std::snprintf(line, sizeof line, "%-34s %-10s %-7s %-39s %-20s %-12s %s\n", "key", "type", "unit",
                "range / choices", "default", "files", "description");
  out << line;
  for (const auto& k : parameter_schema()) {
    std::string range = k.bounds.text();
    for (const auto& c : k.choices)
      range += (range.empty() ? "" : " | ") + c;
    const bool required = (k.required_in & k.files) == k.files;
    const std::string deflt = required                 ? "(required)"
                              : !k.scalar()            ? "-"
                              : k.default_text.empty() ? "-"
                                                       : k.default_text;
    std::snprintf(line, sizeof line, "%-34s %-10s %-7s %-39s %-20s %-12s %s\n", k.path.c_str(),
                  type_name(k.type), k.unit.empty() ? "-" : k.unit.c_str(),
                  range.empty() ? "-" : range.c_str(), deflt.c_str(), files(k.files),
                  k.doc.c_str());
    out << line;
  }
}

std::pair<std::string, std::string> parse_override(const std::string& text, SchemaFile file) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set '" + echoed(text) + "': expected KEY=VALUE (e.g. --set time.end=0.2)");
  const std::string path = text.substr(0, eq), value = text.substr(eq + 1);
  // The schema's path: list indices become "[]" ("phases.1.rho0" -> "phases[].rho0").
  std::string schema_path;
  for (const auto& segment : path_segments(path)) {
    const bool index = !segment.empty() && std::all_of(segment.begin(), segment.end(), ::isdigit);
    if (segment.empty()) throw InputError("--set " + echoed(path) + ": empty key segment");
    schema_path += index ? "[]" : (schema_path.empty() ? "" : ".") + segment;
  }
  // A key inside a structured key the schema does not spell out (fluid[].box.min) is left to
  // the reader, which checks it with the rest of its entry.
  for (const auto& key : parameter_schema()) {
    if (!(key.files & file)) continue;
    if (key.path == schema_path) return {path, value};
    const bool inside =
        schema_path.rfind(key.path + ".", 0) == 0 || schema_path.rfind(key.path + "[].", 0) == 0;
    if (key.type == SchemaType::Structured && inside && !find_schema_key(schema_path))
      return {path, value};
  }
  std::string best;
  std::size_t best_distance = 1000;
  for (const auto& key : parameter_schema()) {
    // (no suggestion for a key far longer than any: its distance is no help, and slow)
    if (!(key.files & file) || schema_path.size() > 200) continue;
    const std::size_t d = edit_distance(schema_path, key.path);
    if (d < best_distance) best_distance = d, best = key.path;
  }
  std::string message = "--set " + echoed(path) + ": unknown key";
  if (!best.empty() && best_distance <= std::max<std::size_t>(2, schema_path.size() / 3))
    message += " (did you mean '" + best + "'?)";
  throw InputError(message + "; intusph-gen --list-keys lists them");
}

} // namespace intusph
