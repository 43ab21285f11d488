#include "analytic/expansion.hpp"

#include "sph/io/error.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace intusph::analytic {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kGasConstant = 8.314462618;
constexpr double kStefan = 5.670374419e-8;
constexpr double kKelvin = 273.15;
} // namespace

Expansion::Expansion(const CoatingData& c, double dft, double T0)
    : coating_(c), dft_(dft), dimension_(c.dimension) {
  if (!(dft > 0))
    throw InputError("dft: expected a positive dry film thickness, got " + std::to_string(dft));
  if (dimension_ != 2 && dimension_ != 3)
    throw InputError("--dimension: expected 2 or 3, got " + std::to_string(dimension_));
  if (dimension_ == 2 && !(c.nucleation_density > 0))
    throw InputError("--dimension 2: give the nucleation density in sites per m^2");
  const double V_cell = c.nucleation_density > 0
                            ? 1.0 / c.nucleation_density
                            : c.plane_area * (dft / c.layers) / c.sites_in_plane;
  S0_ = dimension_ == 2 ? std::sqrt(V_cell / kPi) : std::cbrt(3.0 * V_cell / (4.0 * kPi));
  R0_ = c.initial_radius > 0 ? c.initial_radius : c.initial_radius_fraction * S0_;
  if (!(R0_ < S0_))
    throw InputError("--R0: the nucleus (" + std::to_string(R0_) +
                     " m) must be smaller than its cell (S0 = " + std::to_string(S0_) + " m)");
  V_melt_ = volume(S0_) - volume(R0_);
  // The nucleus starts in equilibrium with the ambient pressure and its Laplace pressure.
  m0_ = (c.ambient_pressure + (dimension_ - 1) * c.sigma(T0) / R0_) * volume(R0_) *
        c.gas_molar_mass / (kGasConstant * (T0 + kKelvin));
  cells_.assign(static_cast<std::size_t>(c.layers), Cell{std::log(R0_), c.conversion.at(T0)});
  T_.assign(cells_.size(), T0);
}

double Expansion::volume(double R) const {
  return dimension_ == 2 ? kPi * R * R : 4.0 / 3.0 * kPi * R * R * R;
}

double Expansion::pressure(const Cell& cell, double lnR, double T) const {
  const CoatingData& c = coating_;
  const double f = std::max(cell.converted, c.conversion.at(T));
  const double gas_mass = m0_ + c.gas_retained * f * c.density * V_melt_;
  return gas_mass * kGasConstant * (T + kKelvin) / (c.gas_molar_mass * volume(std::exp(lnR)));
}

double Expansion::gas_pressure(int k) const {
  const Cell& cell = cells_[static_cast<std::size_t>(k)];
  return pressure(cell, cell.lnR, T_[static_cast<std::size_t>(k)]);
}

double Expansion::growth_rate(const Cell& cell, double lnR, double T) const {
  const CoatingData& c = coating_;
  const double R = std::exp(lnR);
  const double melt = std::pow(S0_, dimension_) - std::pow(R0_, dimension_); // S^D - R^D fixed
  return amon_denson_strain_rate(pressure(cell, lnR, T), c.ambient_pressure, c.sigma(T), c.eta(T),
                                 R, melt, c.shell_factor, dimension_);
}

void Expansion::advance(double dt, const std::vector<double>& T_new, double max_substep) {
  if (T_new.size() != cells_.size())
    throw InputError("expansion: one temperature per layer expected");
  const int substeps = std::max(1, static_cast<int>(std::ceil(dt / max_substep - 1e-12)));
  const double h = dt / substeps;
  for (std::size_t k = 0; k < cells_.size(); ++k) {
    Cell& cell = cells_[k];
    const double T_old = T_[k];
    for (int s = 1; s <= substeps; ++s) {
      const double T = T_old + (T_new[k] - T_old) * s / substeps;
      // Backward Euler on ln R: y = y_n + h F(y); Newton with a finite-difference slope.
      const double y_n = cell.lnR;
      double y = y_n;
      for (int it = 0; it < 60; ++it) {
        const double F = growth_rate(cell, y, T);
        const double dF = (growth_rate(cell, y + 1e-7, T) - F) / 1e-7;
        const double g = y - y_n - h * F, dg = 1.0 - h * dF;
        double step = -g / (dg > 0.1 ? dg : 0.1);
        step = std::clamp(step, -2.0, 2.0);
        y += step;
        if (std::abs(step) < 1e-12) break;
      }
      cell.lnR = y;
      cell.converted = std::max(cell.converted, coating_.conversion.at(T));
    }
    T_[k] = T_new[k];
  }
}

double Expansion::layer_ratio(int k) const {
  const double R = std::exp(cells_[static_cast<std::size_t>(k)].lnR);
  return (volume(S0_) + volume(R) - volume(R0_)) / volume(S0_);
}

double Expansion::ratio() const {
  double sum = 0;
  for (int k = 0; k < layers(); ++k)
    sum += layer_ratio(k);
  return sum / layers();
}

std::vector<double> layer_temperatures(const CoatingData& c, int layers, double Ts, double Tsurf) {
  // Mean of the profile over each layer (Simpson's rule), layer 0 at the steel.
  std::vector<double> T(static_cast<std::size_t>(layers));
  for (int k = 0; k < layers; ++k) {
    const double a = double(k) / layers, b = double(k + 1) / layers;
    T[static_cast<std::size_t>(k)] =
        (profile_temperature(c.profile, Ts, Tsurf, a) +
         4.0 * profile_temperature(c.profile, Ts, Tsurf, 0.5 * (a + b)) +
         profile_temperature(c.profile, Ts, Tsurf, b)) /
        6.0;
  }
  return T;
}

CharConductivity char_conductivity(const CharModel& m, double E, double E_max, double T_C) {
  E = std::max(E, 1.0);
  const double T = T_C + kKelvin;
  const double porosity = (E - 1.0) / E;                                                // 4.2
  const double d = m.bubble_diameter * E / std::max(E_max, E);                          // 4.5
  const double lambda_g = 4.815e-4 * std::pow(T, 0.717) +                               // 4.3
                          2.0 / 3.0 * 4.0 * d * m.gas_emissivity * kStefan * T * T * T; // 4.4, 4.6
  const double ls = m.solid_conductivity, r = lambda_g / ls, e23 = std::pow(porosity, 2.0 / 3.0);
  const double apparent =
      ls * (r * e23 + 1.0 - e23) / (r * (e23 - porosity) + 1.0 - e23 + porosity); // 4.1
  return {apparent, apparent / E, porosity};                                      // 4.7
}

Expansion uniform_heating_cell(const CoatingData& coating, double dft) {
  // A uniform temperature: every layer grows alike, so one layer of the same cells stands for
  // them (its thickness dft / layers, its sites those of one layer).
  CoatingData one = coating;
  one.layers = 1;
  return Expansion(one, dft / coating.layers);
}

std::vector<HeatingRow> uniform_heating(const CoatingData& coating, double rate, double T_end,
                                        double sample_C, double dft) {
  // The model's material curves span 20-1000 C, and the time step follows the rate: outside
  // these bounds a run means nothing (or, for an absurd T_end, never ends).
  if (!(rate >= 0.01 && rate <= 1.0e4))
    throw InputError("heating rate: expected 0.01 to 10000 C/min, got " + std::to_string(rate));
  if (!(T_end > 20.0 && T_end <= 2000.0))
    throw InputError("--T-end: expected a temperature above 20 C and at most 2000 C, got " +
                     std::to_string(T_end));
  Expansion e = uniform_heating_cell(coating, dft);
  const double dT_step = std::min(1.0, sample_C);
  const double dt = dT_step / rate * 60.0;
  std::vector<HeatingRow> rows;
  rows.push_back({rate, 20.0, 1.0, 0, 0});
  double T = 20.0, next = 20.0 + sample_C;
  while (T < T_end - 1e-9) {
    const double T_next = std::min(T_end, T + dT_step);
    e.advance(dt * (T_next - T) / dT_step, {T_next});
    T = T_next;
    if (T >= next - 1e-9) {
      rows.push_back({rate, T, e.ratio(), 0, 0});
      next += sample_C;
    }
  }
  return rows;
}

ConductivityTable ConductivityTable::build(const CoatingData& coating,
                                           const std::vector<double>& rates, double T_end,
                                           double sample_C, double expansion_factor) {
  if (rates.empty()) throw InputError("conductivity: expected at least one heating rate");
  ConductivityTable t;
  t.rates_ = rates;
  std::sort(t.rates_.begin(), t.rates_.end());
  std::vector<std::vector<HeatingRow>> runs;
  for (double r : t.rates_) {
    runs.push_back(uniform_heating(coating, r, T_end, sample_C));
    for (auto& row : runs.back()) {
      row.E = std::max(1.0, expansion_factor * row.E);
      t.E_max_ = std::max(t.E_max_, row.E);
    }
  }
  for (const auto& row : runs.front())
    t.temperatures_.push_back(row.T);
  for (auto& run : runs) {
    std::vector<double> lambda, expansion;
    for (auto& row : run) {
      const CharConductivity k = char_conductivity(coating.char_model, row.E, t.E_max_, row.T);
      row.apparent = k.apparent;
      row.effective = k.effective;
      lambda.push_back(k.effective);
      expansion.push_back(row.E);
      t.rows_.push_back(row);
    }
    t.lambda_.push_back(lambda);
    t.expansion_.push_back(expansion);
  }
  return t;
}

double ConductivityTable::effective(double T, double rate) const {
  return interpolate(lambda_, T, rate);
}

double ConductivityTable::expansion(double T, double rate) const {
  return interpolate(expansion_, T, rate);
}

double ConductivityTable::interpolate(const std::vector<std::vector<double>>& grid, double T,
                                      double rate) const {
  auto bracket = [](const std::vector<double>& x, double v, std::size_t& k, double& f, bool log) {
    // A non-finite rate or temperature (a run that has already failed) must not index past
    // the table: NaN passes neither end test below.
    if (!std::isfinite(v))
      throw std::runtime_error("char conductivity asked at a non-finite temperature or rate");
    if (x.size() == 1 || v <= x.front()) {
      k = 0, f = 0;
      return;
    }
    if (v >= x.back()) {
      k = x.size() - 2, f = 1;
      return;
    }
    k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), v) - x.begin()) - 1;
    f = log ? std::log(v / x[k]) / std::log(x[k + 1] / x[k]) : (v - x[k]) / (x[k + 1] - x[k]);
  };
  std::size_t i, j;
  double fi, fj;
  bracket(rates_, rate, i, fi, true);
  bracket(temperatures_, T, j, fj, false);
  auto at = [&](std::size_t r) {
    const auto& l = grid[r];
    return l.size() == 1 ? l[0] : l[j] + fj * (l[j + 1] - l[j]);
  };
  if (rates_.size() == 1) return at(0);
  return at(i) + fi * (at(i + 1) - at(i));
}

} // namespace intusph::analytic
