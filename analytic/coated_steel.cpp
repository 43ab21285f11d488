#include "analytic/coated_steel.hpp"

#include "materials/steel.hpp"
#include "sph/io/error.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>

namespace intusph::analytic {

namespace {
constexpr double kStefan = 5.670374419e-8;
constexpr double kKelvin = 273.15;
constexpr double kSteelDensity = 7850.0;
constexpr double kLongestRun = 1.0e6; // s

std::string seconds(double t) {
  std::ostringstream out;
  out << t << " s";
  return out.str();
}

double kelvin(double T_C) {
  return T_C + kKelvin;
}

// Surface temperature under the cone: e sigma T^4 + hc (T - Tinf) + (T - Ts)/R = e Q.
double cone_surface(const CoatingData& c, double Q, double Ts, double R) {
  auto balance = [&](double T) {
    const double Tk = kelvin(T);
    return c.cone_emissivity * kStefan * Tk * Tk * Tk * Tk +
           c.cone_convection * (T - c.cone_ambient) + (T - Ts) / R - c.cone_emissivity * Q;
  };
  double lo = std::min(Ts, c.cone_ambient) - 1.0, hi = 3000.0;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (balance(mid) > 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

// Surface temperature under the cone when the heat into the coating is known (a measured
// steel record): e sigma T^4 + hc (T - Tinf) = e Q - q.
double cone_surface_given_flux(const CoatingData& c, double Q, double q) {
  auto balance = [&](double T) {
    const double Tk = kelvin(T);
    return c.cone_emissivity * kStefan * Tk * Tk * Tk * Tk +
           c.cone_convection * (T - c.cone_ambient) + q - c.cone_emissivity * Q;
  };
  double lo = -273.0, hi = 3000.0;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (balance(mid) > 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}
} // namespace

materials::XyTable read_steel_record(const std::string& file) {
  materials::XyTable record = materials::XyTable::read_csv(file, materials::Column::time(),
                                                           materials::Column::temperature("steel"));
  record.require_y_within(-50.0, 1600.0, "steel_C"); // below freezing to past melting
  return record;
}

void check_steel_record(const materials::XyTable& record, double end) {
  if (record.x.front() < 0.0 || record.x.front() > 60.0)
    throw InputError(record.file +
                     ": the steel record must start within the first minute (0-60 s), " +
                     "its first time is " + seconds(record.x.front()));
  if (record.x.back() < end - 1e-9)
    throw InputError(record.file + ": the steel record ends at " + seconds(record.x.back()) +
                     ", before the run's end at " + seconds(end) +
                     " (give --end at most the record's last time)");
}

double Scenario::section() const {
  if (section_factor > 0) return section_factor;
  return (fire ? 2.0 : 1.0) / steel_thickness;
}

std::vector<ScenarioSample> run_scenario(const CoatingData& c, const ConductivityTable& table,
                                         const Scenario& s) {
  if (!(s.dft > 0))
    throw InputError(
        "--dft: expected a positive dry film thickness (a DFT of zero protects nothing)");
  if (!(s.steel_thickness > 0)) throw InputError("--steel: expected a positive steel thickness");
  if (!(s.dt > 0) || s.dt > 30.0) throw InputError("--dt: expected 0 < dt <= 30 s");
  // Fire tests last hours; beyond this a run means nothing and would take minutes or, for
  // an absurd end, never start (a step count past what a long holds).
  if (!(s.end > 0) || s.end > kLongestRun)
    throw InputError("--end: expected a run of at most " + seconds(kLongestRun) +
                     " (11.6 days), got " + seconds(s.end) +
                     (s.steel_record ? " (a steel record's run lasts as long as the record unless "
                                       "--end says less)"
                                     : ""));
  if (s.conduction_layers < 1) throw InputError("--conduction-layers: expected at least 1");
  if (s.fire) s.fire->require_until(s.end, s.hold_last, "--end");
  const double Ap_V = s.section();
  const int n = s.model == CoatingModel::MultiLayer ? s.conduction_layers : 1;
  const double slab = s.dft / n;
  const double min_rate = table.rates().front();

  const materials::XyTable* record = s.steel_record ? &*s.steel_record : nullptr;
  if (record) check_steel_record(*record, s.end);
  double Ts = record ? record->at(0.0) : 20.0;
  double Tf = s.fire ? s.fire->temperature(0.0) : c.cone_ambient;
  double Tsurf = record && s.fire ? Tf : Ts;
  constexpr double kLayerStart = 20.0; // C: the layers' and the table's start
  std::vector<double> T_layer(static_cast<std::size_t>(n), kLayerStart), T_prev = T_layer;
  std::optional<Expansion> expansion;
  if (s.expansion) expansion.emplace(c, s.dft);
  std::deque<std::pair<double, double>> surface_history; // for the cone's time shift
  std::vector<ScenarioSample> out;
  out.push_back({0.0, Tf, Tsurf, Ts, 1.0, table.effective(kLayerStart, min_rate),
                 table.expansion(kLayerStart, min_rate)});

  const long steps = std::lround(s.end / s.dt);
  for (long k = 1; k <= steps; ++k) {
    const double t = k * s.dt;
    const double Tf_new = s.fire ? s.fire->temperature(t) : c.cone_ambient;
    // Steady conduction through the coating at the start of the step (fixed point: the
    // layer conductivities depend on the layer temperatures they produce).
    std::vector<double> R(static_cast<std::size_t>(n)), layer_rate(R.size());
    double R_coating = 0, q = 0, h = 0;
    for (int pass = 0; pass < 4; ++pass) {
      R_coating = 0;
      for (int j = 0; j < n; ++j) {
        const double rate = std::max(min_rate, s.layer_rate == LayerRate::Step
                                                   ? (T_layer[j] - T_prev[j]) / s.dt * 60.0
                                                   : (T_layer[j] - kLayerStart) / t * 60.0);
        R[j] = slab / table.effective(T_layer[j], rate);
        layer_rate[j] = rate;
        R_coating += R[j];
      }
      if (record && s.fire) { // 3.4.1: the exposed surface at the fire's temperature
        Tsurf = Tf;
        q = (Tf - Ts) / R_coating;
      } else if (record) { // 3.6 with the heat the measured steel took over this step
        q = kSteelDensity * materials::steel_specific_heat(Ts) * s.steel_thickness *
            (record->at(t) - record->at(t - s.dt)) / s.dt;
        Tsurf = cone_surface_given_flux(c, s.cone_flux, q);
      } else if (s.fire) {
        const double a = kelvin(Tf), b = kelvin(Tsurf);
        h = c.fire_convection + c.fire_emissivity * kStefan * (a * a + b * b) * (a + b);
        q = (Tf - Ts) / (1.0 / h + R_coating);
        Tsurf = Ts + q * R_coating;
      } else {
        Tsurf = cone_surface(c, s.cone_flux, Ts, R_coating);
        q = (Tsurf - Ts) / R_coating;
      }
      double below = 0;
      for (int j = 0; j < n; ++j) {
        T_layer[j] = Ts + q * (below + 0.5 * R[j]);
        below += R[j];
      }
      if (s.model == CoatingModel::OneLayer) T_layer[0] = 0.5 * (Tsurf + Ts); // 4.13
    }
    const double ca = materials::steel_specific_heat(Ts);
    double dTs;
    if (record) {
      dTs = record->at(t) - Ts;
    } else if (s.fire) {
      const double phi = c.specific_heat * c.density * s.dft * Ap_V / (ca * kSteelDensity);
      dTs = (Tf - Ts) * Ap_V / ((1.0 / h + R_coating) * ca * kSteelDensity * (1.0 + phi / 3.0)) *
                s.dt -
            (std::exp(phi / 10.0) - 1.0) * (Tf_new - Tf);
      if (dTs < 0 && Tf_new > Tf) dTs = 0;
    } else {
      dTs = q * Ap_V / (ca * kSteelDensity) * s.dt;
    }
    double E_conduction = 0;
    for (int j = 0; j < n; ++j)
      E_conduction += table.expansion(T_layer[j], layer_rate[j]) / n;
    T_prev = T_layer;
    Ts += dTs;
    Tf = Tf_new;

    double E = 1.0;
    if (expansion) {
      // With a measured steel record in a furnace the surface is the fire at the step's end.
      double T_exp_surface = record && s.fire ? Tf : Tsurf;
      if (!s.fire && c.cone_time_shift > 0) { // 3.6.1: the surface curve moved later
        surface_history.emplace_back(t, Tsurf);
        const double t_seen = t - c.cone_time_shift;
        T_exp_surface = c.cone_ambient;
        for (const auto& [th, Th] : surface_history)
          if (th <= t_seen) T_exp_surface = Th;
      }
      expansion->advance(s.dt, layer_temperatures(c, expansion->layers(), Ts, T_exp_surface));
      E = expansion->ratio();
    }
    out.push_back({t, Tf, record && s.fire ? Tf : Tsurf, Ts, E, s.dft / R_coating, E_conduction});
  }
  return out;
}

LayerRate parse_layer_rate(const std::string& name) {
  if (name == "step") return LayerRate::Step;
  if (name == "mean") return LayerRate::Mean;
  throw InputError("--layer-rate: expected step (the thesis's 4.14) or mean (since the start), "
                   "got '" +
                   echoed(name) + "'");
}

const char* to_string(LayerRate rate) {
  return rate == LayerRate::Step ? "step" : "mean";
}

std::vector<materials::SteelSample> steel_history(const std::vector<ScenarioSample>& history) {
  std::vector<materials::SteelSample> out;
  out.reserve(history.size());
  for (const auto& r : history)
    out.push_back({r.t, r.T_fire, r.T_steel});
  return out;
}

std::vector<InverseRow> en13381_inverse(const std::vector<double>& t, const std::vector<double>& Tf,
                                        const std::vector<double>& Ts, double Ap_V, double dft,
                                        double rho_p, double c_p) {
  if (!(dft > 0)) throw InputError("--dft: expected a positive dry film thickness");
  if (!(Ap_V > 0)) throw InputError("--section-factor: expected a positive Ap/V");
  std::vector<InverseRow> out;
  for (std::size_t k = 1; k < t.size(); ++k) {
    const double dt = t[k] - t[k - 1];
    if (!(dt > 0) || dt > 30.0 + 1e-9)
      throw InputError("inverse: time steps must be positive and at most 30 s (EN 13381-4), row " +
                       std::to_string(k + 1));
    const double ca = materials::steel_specific_heat(Ts[k - 1]);
    const double phi = c_p * rho_p * dft * Ap_V / (ca * kSteelDensity);
    const double gap = Tf[k - 1] - Ts[k - 1];
    if (gap < 1.0) continue;
    const double lambda =
        dft / Ap_V * ca * kSteelDensity * (1.0 + phi / 3.0) / (gap * dt) *
        ((Ts[k] - Ts[k - 1]) + (std::exp(phi / 10.0) - 1.0) * (Tf[k] - Tf[k - 1]));
    if (lambda > 0) out.push_back({t[k], 0.5 * (Tf[k - 1] + Ts[k - 1]), Ts[k - 1], lambda});
  }
  return out;
}

LimitBand time_to_limit_band(const CoatingData& coating, const std::vector<double>& rates,
                             const Scenario& s, double limit, double error) {
  if (!(error >= 0 && error < 1))
    throw InputError("the expansion model's error must lie in [0, 1), got " +
                     std::to_string(error));
  const auto time_with = [&](double factor) {
    const ConductivityTable table = ConductivityTable::build(coating, rates, 900.0, 10.0, factor);
    return materials::time_to_reach(steel_history(run_scenario(coating, table, s)), limit);
  };
  return {time_with(1.0), time_with(1.0 - error), time_with(1.0 + error)};
}

} // namespace intusph::analytic
