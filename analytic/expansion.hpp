// Expansion of an intumescent coating (thesis Chapter 3): the Amon & Denson (1984) cell
// model of 2.9-2.11 per layer through the thickness, driven by the gas the melt releases.
//
// The coating (dry film thickness d) is divided into `layers` layers; each holds
// sites_in_plane nucleation sites per plane_area (3,600 per 100 mm x 100 mm, 10 layers:
// the thesis's 36,000 bubbles), so each bubble owns a cell of volume
// V_cell = plane_area (d / layers) / sites_in_plane, S0 = (3 V_cell / 4 pi)^(1/3) (2.10),
// with a nucleus R0 = initial_radius_fraction S0 at ambient pressure.
// Gas (3.1-3.5): the melt of the cell converts to gas as the TGA curve says, irreversibly
// (the fraction is the largest the layer's temperature history has reached); all of it
// stays in the bubble. 3.4-3.5 are the ideal-gas law at fixed volume; applied with the
// bubble's current volume V_b and temperature, Pg = (m0 + f rho V_melt) Rg T / (M V_b).
// Growth (2.8 with 2.9-2.11): dR/dt = R (Pg - Pa - 2 sigma(T)/R) / (4 eta(T)) times the
// shell factor, S^3 = S0^3 + R^3 - R0^3. Expansion is one-dimensional (3.2), so a layer's
// thickness grows as its cell volume, (S/S0)^3, and the coating's expansion ratio is the
// mean over layers. The growth law is stiff where the melt is thin (a relaxation time
// 4 eta / Pa of milliseconds); each layer is advanced by backward Euler with Newton
// iterations on ln R, which follows the quasi-static balance Pg = Pa + 2 sigma/R there
// and the viscous transient where eta is high.
#pragma once

#include "analytic/coating.hpp"

#include <cmath>
#include <vector>

namespace intusph::analytic {

class Expansion {
public:
  Expansion(const CoatingData& coating, double dft, double initial_temperature_C = 20.0);
  // Advances every layer by dt, its temperature moving linearly to T_new[k] (C; layer 0 at
  // the steel). max_substep bounds the implicit sub-steps (s).
  void advance(double dt, const std::vector<double>& T_new, double max_substep = 0.5);
  int layers() const { return static_cast<int>(cells_.size()); }
  double ratio() const;             // expanded thickness / dft
  double layer_ratio(int k) const;  // (S/S0)^D of layer k
  double gas_pressure(int k) const; // Pa, bubble of layer k
  double thickness() const { return ratio() * dft_; }
  const std::vector<double>& temperatures() const { return T_; }
  double initial_shell_radius() const { return S0_; }
  double initial_radius() const { return R0_; }
  double bubble_radius(int k) const { return std::exp(cells_[static_cast<std::size_t>(k)].lnR); }

private:
  struct Cell {
    double lnR;
    double converted; // fraction of the melt converted so far
  };
  double growth_rate(const Cell& c, double lnR, double T_C) const; // d lnR / dt
  double volume(double R) const; // of a bubble (per unit depth in 2-D)
  double pressure(const Cell& c, double lnR, double T_C) const;
  CoatingData coating_; // a copy: an expansion outlives the data it was built from
  double dft_;
  int dimension_;
  double S0_, R0_, V_melt_, m0_;
  std::vector<Cell> cells_;
  std::vector<double> T_;
};

// The cell a uniform heating grows (every layer alike: one layer of the coating's cells).
Expansion uniform_heating_cell(const CoatingData& coating, double dft = 1e-3);

// Thickness-averaged layer temperatures (C) of the coating for the three profiles of
// Figure 3.7 between the steel and the exposed surface.
std::vector<double> layer_temperatures(const CoatingData& coating, int layers, double T_steel,
                                       double T_surface);

// Char conductivity (4.1-4.7): apparent lambda* of the porous char of expansion ratio E
// at T (C), pores d = d_b E / E_max (4.5); effective = apparent / E (4.7).
struct CharConductivity {
  double apparent, effective, porosity;
};
CharConductivity char_conductivity(const CharModel& model, double E, double E_max, double T_C);

// Uniform heating at a constant rate (C/min) from 20 C, sampled every sample_C degrees up
// to T_end (Figure 4.1); each row also carries the char conductivity (Figures 4.2-4.3).
struct HeatingRow {
  double rate, T, E, apparent, effective;
};
std::vector<HeatingRow> uniform_heating(const CoatingData& coating, double rate_C_per_min,
                                        double T_end = 900.0, double sample_C = 10.0,
                                        double dft = 1e-3);

// lambda_eff(T, heating rate) built from uniform-heating runs at several rates (4.2 step 1),
// with E_max the largest expansion over all rates; linear in T and in ln(rate) between
// rows, clamped at the ends (rates below the smallest count as the smallest).
class ConductivityTable {
public:
  // expansion_factor scales every expansion ratio (E -> max(1, f E)): the expansion model's
  // error carried into the conductivity, for a prediction's band.
  static ConductivityTable build(const CoatingData& coating, const std::vector<double>& rates,
                                 double T_end = 900.0, double sample_C = 10.0,
                                 double expansion_factor = 1.0);
  double effective(double T_C, double rate_C_per_min) const;
  // The uniform-heating expansion ratio at (T, rate), interpolated as `effective` is.
  double expansion(double T_C, double rate_C_per_min) const;
  const std::vector<double>& rates() const { return rates_; }
  const std::vector<HeatingRow>& rows() const { return rows_; }
  double max_expansion() const { return E_max_; }

private:
  std::vector<double> rates_, temperatures_;
  std::vector<std::vector<double>> lambda_, expansion_; // [rate][temperature]
  std::vector<HeatingRow> rows_;
  double E_max_ = 1.0;
  void index();
  double interpolate(const std::vector<std::vector<double>>& grid, double T, double rate) const;
};

} // namespace intusph::analytic
