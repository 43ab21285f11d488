#include "sph/io/material_inputs.hpp"

namespace intusph {

// A CSV fire must last the run (time.end), unless it holds its last temperature.
materials::TemperatureHistory make_history(const TemperatureHistorySpec& spec, double end) {
  switch (spec.type) {
  case TemperatureHistorySpec::Type::Constant:
    return materials::TemperatureHistory::constant(spec.value);
  case TemperatureHistorySpec::Type::Rate:
    return materials::TemperatureHistory::ramp(spec.value, spec.rate);
  case TemperatureHistorySpec::Type::Fire:
    break;
  }
  materials::FireCurve curve = materials::FireCurve::resolve(spec.curve);
  curve.require_until(end, spec.hold_last, "time.end", "hold_last: true");
  return materials::TemperatureHistory::fire(std::move(curve));
}

MaterialInputs load_material_inputs(const Params& prm) {
  MaterialInputs in;
  if (!prm.bubble_gas.tga_table.empty())
    in.conversion = materials::read_conversion_table(prm.bubble_gas.tga_table);
  for (const auto& ph : prm.phases) {
    if (ph.viscosity_table.empty()) {
      in.dynamic_viscosity.emplace_back(ph.rho0 * ph.viscosity);
      in.viscosity_varies.push_back(false);
    } else {
      in.dynamic_viscosity.emplace_back(materials::read_viscosity_table(ph.viscosity_table),
                                        materials::TemperatureProperty::Interpolation::Log10);
      in.viscosity_varies.push_back(true);
    }
  }
  for (const auto& pair : prm.surface_tension)
    in.sigma.push_back(pair.table.empty()
                           ? materials::TemperatureProperty(pair.sigma)
                           : materials::TemperatureProperty(
                                 materials::read_surface_tension_table(pair.table),
                                 materials::TemperatureProperty::Interpolation::Linear));
  const ThermalOptions& t = prm.thermal;
  if (t.enabled) {
    for (const auto& wall : t.walls)
      in.walls.push_back(make_history(wall.history, prm.time.end));
    if (t.surface.enabled) in.surface_gas = make_history(t.surface.gas, prm.time.end);
    if (t.solver == ThermalOptions::Solver::QuasiSteady) {
      in.top = make_history(t.quasi_steady.top, prm.time.end);
      in.bottom = t.quasi_steady.bottom ? make_history(*t.quasi_steady.bottom, prm.time.end)
                                        : in.walls.front();
    }
  }
  return in;
}

} // namespace intusph
