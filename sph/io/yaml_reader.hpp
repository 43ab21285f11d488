// Strict YAML access for case files (case.yaml) and run parameters (params.yaml).
//
// Every read names the file and the YAML line (from yaml-cpp marks) on failure. A map is read
// through YamlMap, which remembers the keys that were asked for; finish() rejects any key
// that nobody asked for and suggests the nearest valid one, so a misspelt option fails
// loudly instead of being silently ignored.
#pragma once

#include "sph/io/error.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace intusph {

class YamlMap;

// A node together with where it came from (file and dotted key path) for messages.
class YamlValue {
public:
  YamlValue(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const std::string& what) const;
  std::string where() const;

  double as_double() const;
  double as_positive() const;     // > 0
  double as_non_negative() const; // >= 0
  long long as_int() const;
  bool as_bool() const;
  std::string as_string() const;
  std::string as_choice(const std::vector<std::string>& choices) const;
  std::vector<double> as_doubles(std::size_t expected_size) const;
  std::vector<YamlValue> as_list() const;
  bool is_map() const { return node_.IsMap(); }
  bool is_list() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  YamlMap as_map(const std::vector<std::string>& allowed_keys) const;

private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
};

class YamlMap {
public:
  YamlMap(YAML::Node node, std::string file, std::string path,
          std::vector<std::string> allowed_keys);

  bool has(const std::string& key) const;
  YamlValue required(const std::string& key) const;
  std::optional<YamlValue> optional(const std::string& key) const;
  double get_double(const std::string& key, double fallback) const;
  long long get_int(const std::string& key, long long fallback) const;
  bool get_bool(const std::string& key, bool fallback) const;
  std::string get_string(const std::string& key, const std::string& fallback) const;
  std::string get_choice(const std::string& key, const std::vector<std::string>& choices,
                         const std::string& fallback) const;
  YamlValue self() const { return YamlValue(node_, file_, path_); }
  // Throws on any key in the file that is not in allowed_keys.
  void check_keys() const;

private:
  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::vector<std::string> allowed_;
};

// Loads a YAML file; a syntax error becomes an InputError naming file and line. Each
// override (dotted key path, YAML value text; a list entry by its index) replaces or adds
// that key before anything reads it; a message about an overridden value names the --set.
YamlValue load_yaml_file(const std::string& file,
                         const std::vector<std::pair<std::string, std::string>>& overrides = {});

} // namespace intusph
