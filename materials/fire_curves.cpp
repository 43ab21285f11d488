#include "materials/fire_curves.hpp"

#include "materials/data_dir.hpp"
#include "sph/io/error.hpp"

#include <cmath>
#include <cstdio>

namespace intusph::materials {

FireCurve FireCurve::named(const std::string& name) {
  if (name != "iso834" && name != "hydrocarbon" && name != "smouldering")
    throw InputError("--fire: expected iso834, hydrocarbon, smouldering or a CSV file, got '" +
                     name + "'");
  FireCurve curve;
  curve.name_ = name;
  return curve;
}

FireCurve FireCurve::from_csv(const std::string& file) {
  FireCurve curve;
  curve.name_ = file;
  curve.table_ = XyTable::read_csv(file, Column::time(), Column::temperature());
  curve.table_.require_y_within(-273.15, 5000.0, "temperature_C");
  return curve;
}

FireCurve FireCurve::resolve(const std::string& name) {
  if (name == "slow") return from_csv(default_data_dir() + "/furnace_slow.csv");
  if (name == "fast") return from_csv(default_data_dir() + "/furnace_fast.csv");
  if (name.find('.') != std::string::npos || name.find('/') != std::string::npos)
    return from_csv(name);
  return named(name);
}

double FireCurve::temperature(double t) const {
  const double minutes = t / 60.0;
  if (!table_.x.empty()) return table_.at(t);
  if (name_ == "iso834") return 20.0 + 345.0 * std::log10(8.0 * minutes + 1.0);
  if (name_ == "hydrocarbon")
    return 20.0 +
           1080.0 * (1.0 - 0.325 * std::exp(-0.167 * minutes) - 0.675 * std::exp(-2.5 * minutes));
  // smouldering
  if (minutes <= 21.0) return 154.0 * std::pow(minutes, 0.25) + 20.0;
  return 345.0 * std::log10(8.0 * (minutes - 20.0) + 1.0) + 20.0;
}

void FireCurve::require_until(double end, bool hold_last, const std::string& end_option,
                              const std::string& hold_option) const {
  if (!tabulated() || hold_last || !(table_.x.back() < end)) return;
  char text[512];
  std::snprintf(text, sizeof text,
                ": the fire curve ends at %g s, before the run's end at %g s (%s); extend the "
                "table, or give %s to hold its last temperature (%g C) from there",
                table_.x.back(), end, end_option.c_str(), hold_option.c_str(), table_.y.back());
  throw InputError(table_.file + text);
}

} // namespace intusph::materials
