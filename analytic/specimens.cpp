#include "analytic/specimens.hpp"

#include "sph/io/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace intusph::analytic {

const std::vector<double>& default_rates() {
  static const std::vector<double> rates = {2, 5, 10, 20, 50, 100};
  return rates;
}

namespace {
// A record named in a specimen table, confined to the table's own folder or the data folder:
// a relative path without "..", which does not leave them through a symbolic link either
// (the column once followed ../../etc/passwd and quoted a line of it in its error).
std::string confined_path(const std::filesystem::path& folder, const std::string& cell,
                          const std::string& where, const std::string& column) {
  namespace fs = std::filesystem;
  const fs::path relative(cell);
  const bool climbs = std::any_of(relative.begin(), relative.end(),
                                  [](const fs::path& part) { return part == ".."; });
  const std::string expected = "; expected a file inside the table's folder " +
                               echoed(folder.empty() ? "." : folder.string()) +
                               " or the data folder (a relative path without '..')";
  if (relative.is_absolute() || climbs)
    throw InputError(where + column + ": '" + echoed(cell) + "' leaves the table's folder" +
                     expected);
  const auto inside = [](const fs::path& base, const fs::path& path) {
    std::error_code ec;
    const fs::path b = fs::weakly_canonical(base.empty() ? fs::path(".") : base, ec);
    const fs::path p = fs::weakly_canonical(path, ec);
    return !ec && std::mismatch(b.begin(), b.end(), p.begin(), p.end()).first == b.end();
  };
  const fs::path path = folder / relative;
  if (!inside(folder, path) && !inside(default_data_dir(), path))
    throw InputError(where + column + ": '" + echoed(cell) +
                     "' leaves the table's folder through a symbolic link" + expected);
  return path.string();
}
} // namespace

std::vector<Specimen> read_specimens(const std::string& given) {
  const std::string file = given.empty() ? default_data_dir() + "/specimens.csv" : given;
  const std::filesystem::path folder = std::filesystem::path(file).parent_path();
  static const std::vector<std::string> required = {"id",         "heating", "steel_mm", "dft_mm",
                                                    "measured_E", "zhang_E", "thesis_E"};
  std::vector<Specimen> out;
  std::vector<std::string> columns;
  for (const materials::CsvLine& entry : materials::read_csv_lines(file, "the specimen table")) {
    const int row = entry.line;
    const auto& cells = entry.cells;
    const std::string where = file + ":" + std::to_string(row) + ": ";
    if (columns.empty()) {
      // The seven columns of Tables 3.1-3.5, then optionally the measured records.
      columns = cells;
      const bool extra_ok = std::all_of(cells.begin() + std::min(cells.size(), required.size()),
                                        cells.end(), [](const std::string& name) {
                                          return name == "steel_history" || name == "fire_history";
                                        });
      if (cells.size() < required.size() ||
          !std::equal(required.begin(), required.end(), cells.begin()) || !extra_ok)
        throw InputError(where + "expected the header id,heating,steel_mm,dft_mm,measured_E," +
                         "zhang_E,thesis_E (then optionally steel_history, fire_history)");
      continue;
    }
    // A trailing empty cell (no record for this specimen) is dropped by the line splitter.
    if (cells.size() < required.size() || cells.size() > columns.size())
      throw InputError(where + "expected " + std::to_string(required.size()) +
                       (columns.size() > required.size() ? " to " + std::to_string(columns.size())
                                                         : std::string()) +
                       " columns, got " + std::to_string(cells.size()));
    Specimen sp;
    sp.id = cells[0];
    sp.heating = cells[1];
    double* fields[] = {nullptr,        nullptr,     &sp.steel_mm, &sp.dft_mm,
                        &sp.measured_E, &sp.zhang_E, &sp.thesis_E};
    for (std::size_t k = 2; k < required.size(); ++k) {
      const double v = materials::parse_number(cells[k]).value_or(0.0);
      if (!(v > 0))
        throw InputError(where + "column " + std::to_string(k + 1) + " (" + required[k] +
                         "): expected a positive number, got '" + cells[k] + "'");
      *fields[k] = v;
    }
    if (sp.heating != "slow" && sp.heating != "iso834" && sp.heating != "fast" &&
        sp.heating != "cone50" && sp.heating != "cone65")
      throw InputError(where + "column 2 (heating): expected slow, iso834, fast, " +
                       "cone50 or cone65, got '" + sp.heating + "'");
    for (std::size_t k = required.size(); k < cells.size(); ++k) {
      if (cells[k].empty()) continue;
      const std::string path = confined_path(folder, cells[k], where, columns[k]);
      if (columns[k] == "steel_history") {
        sp.steel_record = read_steel_record(path);
      } else {
        if (sp.heating == "cone50" || sp.heating == "cone65")
          throw InputError(where + "column " + std::to_string(k + 1) +
                           " (fire_history): a cone specimen has no fire record");
        sp.fire_record = materials::FireCurve::from_csv(path);
      }
    }
    out.push_back(sp);
  }
  if (out.empty()) throw InputError(file + ": no specimens");
  return out;
}

Specimen find_specimen(const std::vector<Specimen>& all, const std::string& id) {
  for (const auto& s : all)
    if (s.id == id) return s;
  std::string known;
  for (std::size_t k = 0; k < all.size() && k < 4; ++k)
    known += (k ? ", " : "") + all[k].id;
  throw InputError("unknown specimen id '" + id + "' (the table has " + std::to_string(all.size()) +
                   " specimens, e.g. " + known + ")");
}

materials::FireCurve heating_curve(const std::string& name) {
  return materials::FireCurve::resolve(name);
}

Scenario specimen_scenario(const Specimen& sp, CoatingModel model) {
  Scenario s;
  s.steel_thickness = sp.steel_mm * 1e-3;
  s.dft = sp.dft_mm * 1e-3;
  s.model = model;
  if (sp.heating == "cone50" || sp.heating == "cone65") {
    s.cone_flux = sp.heating == "cone50" ? 50e3 : 65e3;
    s.end = 3600.0;
  } else {
    s.fire = sp.fire_record ? *sp.fire_record : heating_curve(sp.heating);
    s.end = 7200.0;
  }
  if (sp.steel_record) { // the test lasted as long as its record
    s.steel_record = sp.steel_record;
    s.end = sp.steel_record->x.back();
  }
  return s;
}

double predicted_expansion(const CoatingData& c, const ConductivityTable& table,
                           const Specimen& sp) {
  double E = 1.0;
  for (const auto& row : run_scenario(c, table, specimen_scenario(sp)))
    E = std::max(E, row.E);
  return E;
}

std::vector<TableRow> expansion_table(const CoatingData& c, const std::vector<Specimen>& all) {
  const ConductivityTable table = ConductivityTable::build(c, default_rates());
  std::vector<TableRow> rows;
  for (const auto& sp : all)
    rows.push_back({sp, predicted_expansion(c, table, sp)});
  return rows;
}

double measured_column(const TableRow& row) {
  return row.specimen.measured_E;
}

double mape(const std::vector<TableRow>& rows, double (*column)(const TableRow&),
            double (*reference)(const TableRow&)) {
  double sum = 0;
  for (const auto& r : rows)
    sum += std::abs(column(r) - reference(r)) / reference(r);
  return rows.empty() ? 0.0 : 100.0 * sum / double(rows.size());
}

ValidationBasis expansion_validation(const std::string& fire) {
  ValidationBasis v;
  if (fire == "slow" || fire == "smouldering")
    v.table = "slow";
  else if (fire == "fast" || fire == "hydrocarbon")
    v.table = "fast";
  else if (fire == "cone50" || fire == "cone65")
    v.table = fire;
  else
    v.table = "iso834";
  std::vector<Specimen> in_table;
  for (const Specimen& sp : read_specimens(""))
    if (sp.heating == v.table) in_table.push_back(sp);
  const CoatingData shipped = CoatingData::load("", "", "", "");
  v.mape = mape(expansion_table(shipped, in_table), [](const TableRow& r) { return r.ours; }) /
           100.0; // mape() is in percent
  return v;
}

} // namespace intusph::analytic
