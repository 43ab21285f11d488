#include "sph/io/yaml_reader.hpp"
#include "sph/io/input_record.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

namespace intusph {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

namespace {
std::string mark_text(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return "";
  std::string text(1, ':');
  text += std::to_string(mark.line + 1);
  return text;
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i)
    out += (i ? ", " : "") + items[i];
  return out;
}
} // namespace

namespace {
// Values given by --set carry this tag, so their messages name the option, not a line.
const std::string kOverrideTag = "!intusph-set";
} // namespace

std::string YamlValue::where() const {
  if (node_.Tag() == kOverrideTag) return "--set " + path_;
  return file_ + mark_text(node_) + ": '" + path_ + "'";
}

void YamlValue::fail(const std::string& what) const {
  throw InputError(where() + ": " + what);
}

double YamlValue::as_double() const {
  if (!node_.IsScalar()) fail("expected a number");
  const std::string text = node_.Scalar();
  try {
    std::size_t used = 0;
    const double value = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(value)) throw std::invalid_argument(text);
    return value;
  } catch (const std::exception&) {
    fail("expected a number, got '" + text + "'");
  }
}

double YamlValue::as_positive() const {
  const double value = as_double();
  if (!(value > 0)) fail("expected a positive number, got " + node_.Scalar());
  return value;
}

double YamlValue::as_non_negative() const {
  const double value = as_double();
  if (value < 0) fail("expected a number >= 0, got " + node_.Scalar());
  return value;
}

long long YamlValue::as_int() const {
  if (!node_.IsScalar()) fail("expected an integer");
  const std::string text = node_.Scalar();
  try {
    std::size_t used = 0;
    const long long value = std::stoll(text, &used);
    if (used != text.size()) throw std::invalid_argument(text);
    return value;
  } catch (const std::exception&) {
    fail("expected an integer, got '" + text + "'");
  }
}

bool YamlValue::as_bool() const {
  if (!node_.IsScalar()) fail("expected true or false");
  const std::string text = node_.Scalar();
  if (text == "true" || text == "yes" || text == "on") return true;
  if (text == "false" || text == "no" || text == "off") return false;
  fail("expected true or false, got '" + text + "'");
}

std::string YamlValue::as_string() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::string YamlValue::as_choice(const std::vector<std::string>& choices) const {
  const std::string text = as_string();
  if (std::find(choices.begin(), choices.end(), text) == choices.end())
    fail("expected one of " + join(choices) + ", got '" + text + "'");
  return text;
}

std::vector<double> YamlValue::as_doubles(std::size_t expected_size) const {
  if (!node_.IsSequence() || node_.size() != expected_size)
    fail("expected a list of " + std::to_string(expected_size) + " numbers");
  std::vector<double> values;
  for (std::size_t i = 0; i < node_.size(); ++i)
    values.push_back(YamlValue(node_[i], file_, path_ + "[" + std::to_string(i) + "]").as_double());
  return values;
}

std::vector<YamlValue> YamlValue::as_list() const {
  if (!node_.IsSequence()) fail("expected a list");
  std::vector<YamlValue> items;
  for (std::size_t i = 0; i < node_.size(); ++i)
    items.emplace_back(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
  return items;
}

YamlMap YamlValue::as_map(const std::vector<std::string>& allowed_keys) const {
  if (!node_.IsMap()) fail("expected a map with keys " + join(allowed_keys));
  YamlMap map(node_, file_, path_, allowed_keys);
  map.check_keys();
  return map;
}

YamlMap::YamlMap(YAML::Node node, std::string file, std::string path,
                 std::vector<std::string> allowed_keys)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)),
      allowed_(std::move(allowed_keys)) {}

bool YamlMap::has(const std::string& key) const {
  return static_cast<bool>(node_[key]);
}

YamlValue YamlMap::required(const std::string& key) const {
  const std::string child_path = path_.empty() ? key : path_ + "." + key;
  if (!node_[key])
    throw InputError(file_ + mark_text(node_) + ": '" + (path_.empty() ? "(top level)" : path_) +
                     "': missing required key '" + key + "'");
  return YamlValue(node_[key], file_, child_path);
}

std::optional<YamlValue> YamlMap::optional(const std::string& key) const {
  if (!node_[key]) return std::nullopt;
  return YamlValue(node_[key], file_, path_.empty() ? key : path_ + "." + key);
}

double YamlMap::get_double(const std::string& key, double fallback) const {
  auto value = optional(key);
  return value ? value->as_double() : fallback;
}

long long YamlMap::get_int(const std::string& key, long long fallback) const {
  auto value = optional(key);
  return value ? value->as_int() : fallback;
}

bool YamlMap::get_bool(const std::string& key, bool fallback) const {
  auto value = optional(key);
  return value ? value->as_bool() : fallback;
}

std::string YamlMap::get_string(const std::string& key, const std::string& fallback) const {
  auto value = optional(key);
  return value ? value->as_string() : fallback;
}

std::string YamlMap::get_choice(const std::string& key, const std::vector<std::string>& choices,
                                const std::string& fallback) const {
  auto value = optional(key);
  return value ? value->as_choice(choices) : fallback;
}

void YamlMap::check_keys() const {
  // yaml-cpp keeps a repeated key and answers lookups with its first value, so a second
  // setting would be ignored without a word: refuse it.
  std::map<std::string, YAML::Mark> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (const auto [first, fresh] = seen.emplace(key, it->first.Mark()); !fresh)
      throw InputError(file_ + mark_text(it->first) + ": duplicate key '" +
                       (path_.empty() ? key : path_ + "." + key) + "' (first given on line " +
                       std::to_string(first->second.line + 1) + ")");
    if (std::find(allowed_.begin(), allowed_.end(), key) != allowed_.end()) continue;
    std::string best;
    std::size_t best_distance = 1000;
    for (const auto& candidate : allowed_) {
      const std::size_t d = edit_distance(key, candidate);
      if (d < best_distance) best_distance = d, best = candidate;
    }
    std::string message = file_ + mark_text(it->first) + ": unknown key '" +
                          echoed(path_.empty() ? key : path_ + "." + key) + "'";
    if (!best.empty() && best_distance <= std::max<std::size_t>(2, key.size() / 3))
      message += " (did you mean '" + best + "'?)";
    else
      message += " (valid keys: " + join(allowed_) + ")";
    throw InputError(message);
  }
}

namespace {
void tag_override(YAML::Node node) {
  node.SetTag(kOverrideTag);
  if (node.IsSequence() || node.IsMap())
    for (auto it = node.begin(); it != node.end(); ++it)
      tag_override(node.IsMap() ? it->second : *it);
}

void apply_override(YAML::Node root, const std::string& full_path, const std::string& text) {
  const std::string path = echoed(full_path); // as the messages quote it
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError("--set " + path + "=" + echoed(text) + ": not a YAML value (" + e.msg + ")");
  }
  if (!value.IsDefined() || value.IsNull())
    throw InputError("--set " + path + "=: expected a value after '='");
  tag_override(value);
  std::vector<std::string> segments;
  std::size_t start = 0;
  for (std::size_t dot; (dot = full_path.find('.', start)) != std::string::npos; start = dot + 1)
    segments.push_back(full_path.substr(start, dot - start));
  segments.push_back(full_path.substr(start));
  // Walk (and where needed create) the maps down to the key; a numeric segment indexes a
  // list that must already hold that entry.
  std::vector<YAML::Node> chain = {root};
  std::string walked;
  for (std::size_t k = 0; k + 1 <= segments.size(); ++k) {
    const std::string& key = segments[k];
    YAML::Node& here = chain.back();
    const bool last = k + 1 == segments.size();
    walked += (walked.empty() ? "" : ".") + key;
    if (here.IsSequence()) {
      std::size_t index = 0;
      try {
        index = std::stoul(key);
      } catch (const std::exception&) {
        throw InputError("--set " + path + ": '" + echoed(walked) +
                         "' is a list; expected an index");
      }
      if (index >= here.size())
        throw InputError("--set " + path + ": the list has " + std::to_string(here.size()) +
                         " entries (indices from 0)");
      if (last)
        here[index] = value;
      else
        chain.push_back(here[index]);
    } else {
      if (here.IsDefined() && !here.IsMap() && !here.IsNull()) // (a new key: not defined yet)
        throw InputError("--set " + path + ": '" + echoed(walked) +
                         "' is inside a value, not a map");
      if (last)
        here[key] = value;
      else
        chain.push_back(here[key]);
    }
  }
}
// Counts the documents of a YAML file. yaml-cpp 0.7's LoadAll never returns on some
// malformed streams (a ',' outside any [] or {}: its parser hands out an empty document
// without reading past the token, for ever; yaml-cpp issue 1040). Here a document that
// starts where the one before it started is that token, and a syntax error.
long count_documents(const std::string& file) {
  struct Counter : YAML::EventHandler {
    YAML::Mark start;
    void OnDocumentStart(const YAML::Mark& mark) override { start = mark; }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  const std::string&) override {}
    void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                         YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                    YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
  } counter;
  std::ifstream in(file);
  if (!in) throw YAML::BadFile(file);
  YAML::Parser parser(in);
  long documents = 0;
  int previous = -1;
  while (parser.HandleNextDocument(counter)) {
    if (counter.start.pos == previous)
      throw InputError(file + ":" + std::to_string(counter.start.line + 1) +
                       ": YAML syntax error: unexpected character the parser cannot read past "
                       "(a ',' outside [] or {}?)");
    previous = counter.start.pos;
    ++documents;
  }
  return documents;
}

} // namespace

YamlValue load_yaml_file(const std::string& file,
                         const std::vector<std::pair<std::string, std::string>>& overrides) {
  check_input_file(file, "a YAML file");
  try {
    // Every document is counted, so that a second one (after a '---') is refused rather
    // than ignored.
    const long documents = count_documents(file);
    if (documents > 1)
      throw InputError(file + ": holds " + std::to_string(documents) +
                       " YAML documents (separated by '---'); expected one");
    YAML::Node root = documents == 0 ? YAML::Node() : YAML::LoadFile(file);
    record_input_file(file);
    for (const auto& [path, text] : overrides)
      apply_override(root, path, text);
    return YamlValue(root, file, "");
  } catch (const YAML::BadFile&) {
    throw InputError(file + ": cannot open file");
  } catch (const YAML::ParserException& e) {
    throw InputError(file + ":" + std::to_string(e.mark.line + 1) +
                     ": YAML syntax error: " + e.msg);
  }
}

} // namespace intusph
