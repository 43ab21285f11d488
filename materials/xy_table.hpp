// Numeric tables (CSV) for user-supplied material and fire data, read by the names in their
// header, with one-line errors naming file, line and column. Lines starting with '#' are
// comments (the data files say there where their values come from). The first other line
// is the header: each column the code needs is found by its name there, whatever its
// position, and a name carries its unit (time_s or time_min, temperature_C or temperature_K),
// which is converted; a header without any accepted name of a column is refused, as is a
// missing header. Every cell is a whole number token (std::from_chars: "600abc", "" and
// "nan" are refused). The first column of a two-column table must increase strictly; values
// between rows are interpolated linearly and held constant beyond the ends.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace intusph::materials {

// The data lines of a CSV file (comment and blank lines dropped, CR stripped), split at
// commas, with their line numbers for messages. `what` names the file's role in the
// message when it cannot be opened.
struct CsvLine {
  int line;
  std::vector<std::string> cells;
};
std::vector<CsvLine> read_csv_lines(const std::string& file, const std::string& what);

// A whole cell as a finite number (blanks around it allowed), or nothing.
std::optional<double> parse_number(std::string_view cell);

// A column a table needs: the header names it accepts, each with the conversion of its values
// into the unit the code works in (value * scale + offset). The first name is the canonical one.
struct Column {
  struct Name {
    std::string name;
    double scale = 1.0, offset = 0.0;
  };
  std::vector<Name> names;
  std::string accepted() const; // "time_s or time_min", for messages

  static Column plain(const std::string& name) { return {{{name}}}; }
  static Column time() { return {{{"time_s"}, {"time_min", 60.0}}}; } // s
  // stem_C or stem_K, in C: temperature_C / temperature_K, steel_C / steel_K, T_C / T_K.
  static Column temperature(const std::string& stem = "temperature") {
    return {{{stem + "_C"}, {stem + "_K", 1.0, -273.15}}};
  }
};

// The columns of a CSV file, found by name in its header and converted: values[c][row], with
// the file line of each row. The first requested column must increase strictly when
// `first_increases`. At least two rows.
struct ColumnTable {
  std::string file;
  std::vector<std::vector<double>> values;
  std::vector<std::string> names;     // the header name each column was found under
  std::vector<std::size_t> positions; // and its place in the header (from 0)
  std::vector<int> lines;
  static ColumnTable read(const std::string& file, const std::string& what,
                          const std::vector<Column>& columns, bool first_increases = true);
};

struct XyTable {
  std::string file;
  std::vector<double> x, y;
  std::vector<int> lines;     // file line of each row, for messages
  std::string x_name, y_name; // header names the columns were read from
  std::size_t y_position = 1; // the y column's place in the header (from 0)

  static XyTable read_csv(const std::string& file, const Column& x, const Column& y);
  // Columns of one name each, no unit conversion.
  static XyTable read_csv(const std::string& file, const std::string& x, const std::string& y) {
    return read_csv(file, Column::plain(x), Column::plain(y));
  }
  double at(double value) const;
  // Interpolates log10(y) linearly (for quantities spanning decades, such as viscosity).
  double at_log(double value) const;
  // Throws naming the row and column unless every y lies in [lo, hi].
  void require_y_within(double lo, double hi, const std::string& y_name) const;
};

} // namespace intusph::materials
