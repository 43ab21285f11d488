#include "materials/property_tables.hpp"

#include "sph/io/error.hpp"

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
  // Conversion to gas is irreversible: a falling curve is a mistyped or mislabelled file.
  for (std::size_t k = 1; k < t.y.size(); ++k)
    if (t.y[k] < t.y[k - 1])
      throw InputError(file + ": fraction_converted falls from " + std::to_string(t.y[k - 1]) +
                       " at " + std::to_string(t.x[k - 1]) + " C to " + std::to_string(t.y[k]) +
                       " at " + std::to_string(t.x[k]) +
                       " C; a TGA conversion never decreases (expected a monotone curve)");
  return t;
}

double TemperatureProperty::smallest() const {
  if (is_constant()) return constant_;
  return *std::min_element(table_.y.begin(), table_.y.end());
}

} // namespace intusph::materials
