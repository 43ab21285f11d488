#include "materials/property_tables.hpp"

#include <algorithm>

namespace intusph::materials {

XyTable read_viscosity_table(const std::string& file) {
  XyTable t = XyTable::read_csv(file, Column::temperature(), Column::plain("viscosity_Pa_s"));
  t.require_y_within(1e-300, 1e300, "viscosity_Pa_s (must be positive)");
  return t;
}

XyTable read_surface_tension_table(const std::string& file) {
  XyTable t =
      XyTable::read_csv(file, Column::temperature(), Column::plain("surface_tension_N_per_m"));
  t.require_y_within(0.0, 10.0, "surface_tension_N_per_m");
  return t;
}

XyTable read_conversion_table(const std::string& file) {
  XyTable t = XyTable::read_csv(file, Column::temperature(), Column::plain("fraction_converted"));
  t.require_y_within(0.0, 1.0, "fraction_converted");
  return t;
}

double TemperatureProperty::smallest() const {
  if (is_constant()) return constant_;
  return *std::min_element(table_.y.begin(), table_.y.end());
}

} // namespace intusph::materials
