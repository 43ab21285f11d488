// The material curves and temperature histories a run reads besides params.yaml, loaded and
// checked once (by intusph-gen before it writes a run, and by intusph-sph before the first
// step): eta(T) per phase, sigma(T) per surface-tension pair (the readers of materials/, the
// same as intusph-analytic's), and the thermal boundaries' histories (materials::FireCurve).
// A bad table is one InputError naming its file, line and column.
#pragma once

#include "materials/property_tables.hpp"
#include "materials/temperature_history.hpp"
#include "sph/io/params.hpp"

#include <optional>
#include <vector>

namespace intusph {

struct MaterialInputs {
  // Per phase: the dynamic viscosity eta(T) in Pa s (a constant rho0 nu without a table).
  std::vector<materials::TemperatureProperty> dynamic_viscosity;
  std::vector<bool> viscosity_varies; // per phase: from a table
  // Per surface-tension pair (params.surface_tension order): sigma(T) in N/m.
  std::vector<materials::TemperatureProperty> sigma;
  std::vector<materials::TemperatureHistory> walls; // per thermal.walls entry
  std::optional<materials::TemperatureHistory> surface_gas, top, bottom;
  // The melt's TGA conversion to gas (bubble_gas.tga_table), fraction against T in C.
  std::optional<materials::XyTable> conversion;

  bool any_viscosity_table() const {
    for (bool v : viscosity_varies)
      if (v) return true;
    return false;
  }
  bool any_sigma_table() const {
    for (const auto& s : sigma)
      if (!s.is_constant()) return true;
    return false;
  }
};

materials::TemperatureHistory make_history(const TemperatureHistorySpec& spec, double end);
MaterialInputs load_material_inputs(const Params& params);

} // namespace intusph
