#include "materials/xy_table.hpp"

#include "sph/io/error.hpp"
#include "sph/io/input_record.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace intusph::materials {

std::vector<CsvLine> read_csv_lines(const std::string& file, const std::string& what) {
  check_input_file(file, "a " + what + " (a CSV table)");
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open " + what);
  record_input_file(file);
  std::vector<CsvLine> out;
  std::string line;
  int row = 0;
  while (std::getline(in, line)) {
    ++row;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    CsvLine entry{row, {}};
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');)
      entry.cells.push_back(cell);
    out.push_back(std::move(entry));
  }
  return out;
}

namespace {
std::string_view trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}
} // namespace

std::optional<double> parse_number(std::string_view cell) {
  const std::string_view text = trimmed(cell);
  if (text.empty()) return std::nullopt;
  // from_chars takes no leading '+'; a number written so is still a whole token.
  const std::string_view digits = text.front() == '+' ? text.substr(1) : text;
  double value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value))
    return std::nullopt;
  return value;
}

std::string Column::accepted() const {
  std::string text;
  for (std::size_t k = 0; k < names.size(); ++k)
    text += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k].name;
  return text;
}

ColumnTable ColumnTable::read(const std::string& file, const std::string& what,
                              const std::vector<Column>& columns, bool first_increases) {
  ColumnTable table;
  table.file = file;
  table.values.resize(columns.size());
  std::vector<std::size_t> position(columns.size());
  std::vector<const Column::Name*> unit(columns.size());
  std::size_t header_cells = 0;
  bool header_seen = false;
  for (const CsvLine& entry : read_csv_lines(file, what)) {
    const std::string at = file + ":" + std::to_string(entry.line) + ": ";
    if (!header_seen) {
      header_seen = true;
      std::string wanted;
      for (const Column& c : columns)
        wanted += (wanted.empty() ? "" : "; ") + c.accepted();
      if (!entry.cells.empty() && parse_number(entry.cells[0]))
        throw InputError(at + "expected a header naming the columns (" + wanted +
                         "), got the numbers of a data line");
      header_cells = entry.cells.size();
      for (std::size_t c = 0; c < columns.size(); ++c) {
        int found = 0;
        for (std::size_t k = 0; k < entry.cells.size(); ++k)
          for (const Column::Name& name : columns[c].names)
            if (trimmed(entry.cells[k]) == name.name) position[c] = k, unit[c] = &name, ++found;
        if (found == 0)
          throw InputError(at + "the header has no column " + columns[c].accepted() +
                           " (it names the columns and their units; expected " + wanted + ")");
        if (found > 1)
          throw InputError(at + "the header names " + columns[c].accepted() + " more than once");
        table.names.push_back(unit[c]->name);
        table.positions.push_back(position[c]);
      }
      continue;
    }
    if (entry.cells.size() > header_cells)
      throw InputError(at + "expected at most " + std::to_string(header_cells) +
                       " columns (as the header), got " + std::to_string(entry.cells.size()));
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const std::size_t k = position[c];
      const std::string cell = k < entry.cells.size() ? entry.cells[k] : "";
      const auto value = parse_number(cell);
      const std::string column = "column " + std::to_string(k + 1) + " (" + unit[c]->name + ")";
      if (!value) throw InputError(at + column + ": expected a number, got '" + cell + "'");
      const double converted = *value * unit[c]->scale + unit[c]->offset;
      if (c == 0 && first_increases && !table.values[0].empty() &&
          !(converted > table.values[0].back()))
        throw InputError(at + column + ": values must increase (non-monotonic column)");
      table.values[c].push_back(converted);
    }
    table.lines.push_back(entry.line);
  }
  if (!header_seen) throw InputError(file + ": empty (expected a header and at least two rows)");
  if (table.lines.size() < 2) throw InputError(file + ": a table needs at least two rows");
  return table;
}

XyTable XyTable::read_csv(const std::string& file, const Column& x, const Column& y) {
  ColumnTable columns = ColumnTable::read(file, "table", {x, y});
  XyTable table;
  table.file = file;
  table.x = std::move(columns.values[0]), table.y = std::move(columns.values[1]);
  table.lines = std::move(columns.lines);
  table.x_name = columns.names[0], table.y_name = columns.names[1];
  table.y_position = columns.positions[1];
  return table;
}

double XyTable::at(double value) const {
  if (value <= x.front()) return y.front();
  if (value >= x.back()) return y.back();
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), value) - x.begin());
  const double f = (value - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + f * (y[k] - y[k - 1]);
}

double XyTable::at_log(double value) const {
  if (value <= x.front()) return y.front();
  if (value >= x.back()) return y.back();
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), value) - x.begin());
  const double f = (value - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] * std::pow(y[k] / y[k - 1], f);
}

void XyTable::require_y_within(double lo, double hi, const std::string& name) const {
  for (std::size_t k = 0; k < y.size(); ++k)
    if (y[k] < lo || y[k] > hi)
      throw InputError(file + ":" + std::to_string(k < lines.size() ? lines[k] : 0) + ": column " +
                       std::to_string(y_position + 1) + " (" + name + "): " + std::to_string(y[k]) +
                       " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

} // namespace intusph::materials
