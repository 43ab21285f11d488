#include "materials/steel.hpp"

#include "sph/io/error.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace intusph::materials {

double steel_specific_heat(double T) {
  if (T < 600.0) return 425.0 + 0.773 * T - 1.69e-3 * T * T + 2.22e-6 * T * T * T;
  if (T < 735.0) return 666.0 + 13002.0 / (738.0 - T);
  if (T < 900.0) return 545.0 + 17820.0 / (T - 731.0);
  return 650.0;
}

double Conductivity::at(double temperature) const {
  return table.x.empty() ? constant : table.at(temperature);
}

Conductivity Conductivity::from_csv(const std::string& file) {
  Conductivity c;
  c.table = XyTable::read_csv(file, Column::temperature("T"), {{{"lambda"}, {"lambda_W_per_m_K"}}});
  c.table.require_y_within(1e-6, 100.0, "lambda");
  return c;
}

std::vector<SteelSample> protected_steel(const SteelProblem& p, const FireCurve& fire) {
  if (!(p.thickness > 0)) throw InputError("--dft: expected a positive coating thickness (m)");
  if (!(p.section_factor > 0)) throw InputError("--section-factor: expected a positive Ap/V (1/m)");
  if (!(p.dt > 0) || p.dt > 30.0) throw InputError("--dt: expected 0 < dt <= 30 s (EN 1993-1-2)");
  fire.require_until(p.end, p.hold_last, "--end");
  constexpr double rho_a = 7850.0, stefan = 5.67e-8;
  std::vector<SteelSample> out;
  double Ts = p.T0, Tg = fire.temperature(0.0);
  out.push_back({0.0, Tg, Ts});
  const long steps = std::lround(p.end / p.dt);
  for (long k = 1; k <= steps; ++k) {
    const double t = k * p.dt;
    const double Tg_new = fire.temperature(t);
    const double ca = steel_specific_heat(Ts);
    const double Tc = 0.5 * (Tg + Ts); // EN 1993-1-2: protection at the mean temperature
    double resistance = p.thickness / p.conductivity.at(Tc);
    if (p.fire_side_resistance) {
      const double Tgk = Tg + 273.15, Tsk = Ts + 273.15;
      const double h = p.h_conv + p.emissivity * stefan * (Tgk * Tgk + Tsk * Tsk) * (Tgk + Tsk);
      resistance += 1.0 / h;
    }
    const double phi =
        p.coating_specific_heat * p.coating_density * p.thickness * p.section_factor / (ca * rho_a);
    double dTs =
        (Tg - Ts) * p.section_factor / (resistance * ca * rho_a * (1.0 + phi / 3.0)) * p.dt -
        (std::exp(phi / 10.0) - 1.0) * (Tg_new - Tg);
    if (dTs < 0 && Tg_new > Tg) dTs = 0; // the steel does not cool while the gas heats
    Ts += dTs;
    Tg = Tg_new;
    out.push_back({t, Tg, Ts});
  }
  return out;
}

double time_to_reach(const std::vector<SteelSample>& h, double limit) {
  for (std::size_t k = 1; k < h.size(); ++k)
    if (h[k].Ts >= limit && h[k - 1].Ts < limit)
      return h[k - 1].t + (limit - h[k - 1].Ts) / (h[k].Ts - h[k - 1].Ts) * (h[k].t - h[k - 1].t);
  return -1.0;
}

} // namespace intusph::materials
