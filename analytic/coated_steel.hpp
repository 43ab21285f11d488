// A coated steel plate in a furnace or under the cone calorimeter, with the coating's
// conductivity from the uniform-heating table (thesis 4.2-4.4) and its expansion from the
// layer model of Chapter 3.
//
// Furnace (4.9-4.18): fire-side coefficient h = h_conv + e sigma (Tf^2 + Tsurf^2)(Tf + Tsurf)
// (4.10-4.11, taken at the coating surface); coating resistance one-layer (4.12-4.14: one
// conductivity at the mean of surface and steel, T_c = (Tsurf + Ts)/2, and its heating rate)
// or multi-layer (4.15-4.18: `conduction_layers` layers in series, each with its own
// temperature and heating rate, steady conduction, fixed-point iterations); steel by 4.9
// with R_total in place of 1/h + d/lambda. 4.12 as printed lacks the 1/h factor:
// Tsurf = Tf - q / h with q = (Tf - Ts) / R_total.
// Cone (3.6, Omrane et al. 2007, with the conduction to the insulation and the coating's
// heat storage neglected as the thesis does): e sigma Tsurf^4 + h_c (Tsurf - Tinf) + q
// = e Q_e with q = (Tsurf - Ts) / R_coating, and rho_s c_s d_s dTs/dt = q (one heated
// face). The surface temperature the expansion sees is moved later by the time shift of
// 3.6.1.
// The expansion layers take their temperatures from the Figure 3.7 profile between the
// steel and the surface. Steel: EN 1993-1-2 specific heat, 7850 kg/m^3.
// A measured steel record (Scenario::steel_record) replaces the steel model, as the thesis's
// Chapter 3 comparisons did ("the measured steel temperatures were used as input data",
// Section 4.1): the steel follows the record; in a furnace the exposed surface is at the
// fire's temperature (Section 3.4.1: "the coating in contact with the fire has the same
// temperature as the fire"); under the cone the surface comes from 3.6 with the heat the
// record says the steel took, e sigma Tsurf^4 + h_c (Tsurf - Tinf) = e Q_e - rho_s c_s d_s dTs/dt.
#pragma once

#include "analytic/coating.hpp"
#include "analytic/expansion.hpp"
#include "materials/fire_curves.hpp"
#include "materials/steel.hpp"

#include <optional>
#include <string>
#include <vector>

namespace intusph::analytic {

enum class CoatingModel { OneLayer, MultiLayer };

// The heating rate at which a coating layer reads its conductivity from the uniform-heating
// table (4.2). Step is the thesis's 4.14, the change over the last step: the layers follow
// steady conduction, so a layer whose conductivity moves jumps in temperature, which moves
// its rate and so its conductivity again; the conductivity then flickers from step to step
// by up to 2x and the time to 550 C depends on the step (ISO 834, 1 mm, 200 1/m: 40.7 min at
// the thesis's 10 s, 49.1 at 2 s, 48.6 at 1 s). Mean is the layer's mean rate since the
// start, (T - 20 C) / t: the rate of the constant-rate heating from 20 C that the table was
// built from which reaches the same temperature at the same time. It does not depend on the
// step (37.6 min at 10, 2, 1 and 0.5 s). docs/analytic-model.md has the comparison.
enum class LayerRate { Step, Mean };
LayerRate parse_layer_rate(const std::string& name); // "step" | "mean", else InputError
const char* to_string(LayerRate rate);

struct Scenario {
  std::optional<materials::FireCurve> fire; // furnace; empty: cone calorimeter
  double cone_flux = 50e3;                  // W/m^2 (cone)
  double steel_thickness = 0.01;            // m
  double section_factor = 0.0; // 1/m; 0: 2/t in a furnace (both faces), 1/t under the cone
  double dft = 1e-3;           // m
  CoatingModel model = CoatingModel::MultiLayer;
  LayerRate layer_rate = LayerRate::Step; // the thesis's; the fire-engineer commands use Mean
  int conduction_layers = 5;
  double dt = 10.0;       // s (the thesis's 10 s)
  double end = 7200.0;    // s
  bool hold_last = false; // a tabulated fire shorter than `end` holds its last temperature
  bool expansion = true;  // also run the Chapter 3 expansion
  // Measured steel temperatures (time_s -> C) in place of the steel model; see above.
  std::optional<materials::XyTable> steel_record;
  double section() const;
};

// A measured steel temperature record, CSV time_s,steel_C: it must start within the first
// minute and end no earlier than `end` (s), or InputError names the file and what it lacks.
materials::XyTable read_steel_record(const std::string& file);
void check_steel_record(const materials::XyTable& record, double end);

// E is the Chapter 3 expansion model's ratio (1 where Scenario::expansion is off);
// E_conduction the one the conduction used: the mean over the coating's layers of the
// uniform-heating ratio at each layer's temperature and heating rate (the conductivity
// table's), which is the coating's thickness over its DFT in the steel model.
// lambda_coating is the coating's effective conductivity, W/(m K): DFT over its resistance.
struct ScenarioSample {
  double t, T_fire, T_surface, T_steel, E, lambda_coating, E_conduction;
};

std::vector<ScenarioSample> run_scenario(const CoatingData& coating, const ConductivityTable& table,
                                         const Scenario& s);

// The time a scenario's steel takes to reach `limit` (C), and the same with every expansion
// ratio of the coating scaled by 1 - error and 1 + error (the expansion model's relative
// error against measured, e.g. its MAPE): -1 where it is not reached within the run. More
// expansion insulates better, so `low` comes from 1 - error and `high` from 1 + error.
struct LimitBand {
  double point = -1, low = -1, high = -1;
};
LimitBand time_to_limit_band(const CoatingData& coating, const std::vector<double>& rates,
                             const Scenario& s, double limit, double error);

// The steel part of a scenario, for time_to_reach and the EN 1993-1-2 comparisons.
std::vector<materials::SteelSample> steel_history(const std::vector<ScenarioSample>& history);

// EN 13381-4 inverse (4.19): the conductivity each step implies from a steel history
// (4.8 solved for lambda; the fire-side resistance is neglected as in the standard),
// against the mean of gas and steel temperature. Steps with Tf - Ts below 1 K or a
// non-positive result are skipped.
struct InverseRow {
  double t, T_mean, T_steel, lambda;
};
std::vector<InverseRow> en13381_inverse(const std::vector<double>& t, const std::vector<double>& Tf,
                                        const std::vector<double>& Ts, double section_factor,
                                        double dft, double coating_density = 0.0,
                                        double coating_specific_heat = 0.0);

} // namespace intusph::analytic
