#include "steel.hpp"

#include "error.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace intusph::analytic {

double steel_specific_heat(double T) {
  if (T < 600.0) return 425.0 + 0.773 * T - 1.69e-3 * T * T + 2.22e-6 * T * T * T;
  if (T < 735.0) return 666.0 + 13002.0 / (738.0 - T);
  if (T < 900.0) return 545.0 + 17820.0 / (T - 731.0);
  return 650.0;
}

double Conductivity::at(double temperature) const {
  if (T.empty()) return constant;
  if (temperature <= T.front()) return lambda.front();
  if (temperature >= T.back()) return lambda.back();
  std::size_t k = 1;
  while (T[k] < temperature)
    ++k;
  const double f = (temperature - T[k - 1]) / (T[k] - T[k - 1]);
  return lambda[k - 1] + f * (lambda[k] - lambda[k - 1]);
}

Conductivity Conductivity::from_csv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open conductivity table");
  Conductivity c;
  std::string line;
  int row = 0;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty() || line[0] == '#') continue;
    std::stringstream s(line);
    std::string a, b;
    std::getline(s, a, ',');
    std::getline(s, b, ',');
    char* end = nullptr;
    const double T = std::strtod(a.c_str(), &end);
    if (end == a.c_str()) {
      if (c.T.empty()) continue; // header
      throw InputError(file + ":" + std::to_string(row) +
                       ": column 1 (T_C): expected a number, got '" + a + "'");
    }
    const double lambda = std::strtod(b.c_str(), &end);
    if (end == b.c_str())
      throw InputError(file + ":" + std::to_string(row) + ": column 2 (lambda): expected a number");
    if (!(lambda > 0))
      throw InputError(file + ":" + std::to_string(row) +
                       ": column 2 (lambda): expected a positive conductivity");
    if (!c.T.empty() && !(T > c.T.back()))
      throw InputError(file + ":" + std::to_string(row) +
                       ": column 1 (T_C): temperatures must increase");
    c.T.push_back(T);
    c.lambda.push_back(lambda);
  }
  if (c.T.empty()) throw InputError(file + ": empty conductivity table");
  return c;
}

std::vector<SteelSample> protected_steel(const SteelProblem& p, const FireCurve& fire) {
  if (!(p.thickness > 0)) throw InputError("--dft: expected a positive coating thickness (m)");
  if (!(p.section_factor > 0)) throw InputError("--section-factor: expected a positive Ap/V (1/m)");
  if (!(p.dt > 0) || p.dt > 30.0) throw InputError("--dt: expected 0 < dt <= 30 s (EN 1993-1-2)");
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

} // namespace intusph::analytic
