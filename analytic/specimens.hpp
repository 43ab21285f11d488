// The test specimens of Zhang et al. (2012a; 2012b) behind the thesis's Tables 3.1-3.5
// (analytic/data/specimens.csv), the scenario each one stands for, the side-by-side table
// with mean absolute percentage errors, and the explicit calibration of one named
// parameter on named training specimens.
#pragma once

#include "analytic/coated_steel.hpp"
#include "analytic/coating.hpp"

#include <optional>
#include <string>
#include <vector>

namespace intusph::analytic {

struct Specimen {
  std::string id, heating; // heating: slow | iso834 | fast | cone50 | cone65
  double steel_mm, dft_mm, measured_E, zhang_E, thesis_E;
  // Optional measured records (columns steel_history, fire_history of the table: CSV files
  // relative to it). A steel record replaces the steel model as the thesis's comparisons
  // did (Section 4.1), and the run lasts as long as the record; a fire record replaces the
  // named furnace curve.
  std::optional<materials::XyTable> steel_record;
  std::optional<materials::FireCurve> fire_record;
};

std::vector<Specimen> read_specimens(const std::string& file = ""); // "" : the shipped table
// A copy: callers often pass a temporary table.
Specimen find_specimen(const std::vector<Specimen>& all, const std::string& id);

// A heating name or a CSV: slow and fast are the reconstructed furnace curves in
// analytic/data; iso834, hydrocarbon, smouldering the standard curves.
materials::FireCurve heating_curve(const std::string& name);

// Furnace specimens run 120 min, cone specimens 60 min (the thesis's "one hour").
Scenario specimen_scenario(const Specimen& s, CoatingModel model = CoatingModel::MultiLayer);
double predicted_expansion(const CoatingData& coating, const ConductivityTable& table,
                           const Specimen& s); // the largest E of the run

struct TableRow {
  Specimen specimen;
  double ours;
};
std::vector<TableRow> expansion_table(const CoatingData& coating, const std::vector<Specimen>& s);

// Mean absolute percentage error of a column against a reference column (default: measured).
double measured_column(const TableRow& row);
double mape(const std::vector<TableRow>& rows, double (*column)(const TableRow&),
            double (*reference)(const TableRow&) = measured_column);

// What a prediction in `fire` can claim: the expansion model's MAPE (a fraction) against the
// measured expansions of the table closest to that fire (slow for slow and smouldering, fast
// for fast and hydrocarbon, cone50 / cone65 for the cone tables, iso834 otherwise), with the
// shipped coating and specimens.
struct ValidationBasis {
  std::string table;
  double mape = 0;
};
ValidationBasis expansion_validation(const std::string& fire);

// Heating rates of the conductivity table every scenario uses.
const std::vector<double>& default_rates();

} // namespace intusph::analytic
