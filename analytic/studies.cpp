#include "analytic/studies.hpp"

#include "materials/steel.hpp"
#include "sph/io/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace intusph::analytic {

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');)
    if (!item.empty()) out.push_back(item);
  if (out.empty()) throw InputError("expected a comma-separated list, got '" + text + "'");
  return out;
}

std::array<std::vector<double>, 3> read_history(const std::string& file) {
  materials::ColumnTable t = materials::ColumnTable::read(
      file, "the steel history",
      {materials::Column::time(), materials::Column::temperature("gas"),
       materials::Column::temperature("steel")});
  return {std::move(t.values[0]), std::move(t.values[1]), std::move(t.values[2])};
}

namespace {
double steel_at(const std::vector<materials::SteelSample>& h, double t) {
  for (const auto& s : h)
    if (s.t >= t - 1e-9) return s.Ts;
  return h.back().Ts;
}
} // namespace

std::vector<ParametricRow> parametric_study(const CoatingData& coating,
                                            const std::vector<double>& section_factors,
                                            const std::vector<double>& dfts_mm,
                                            const std::vector<std::string>& fires, double limit,
                                            LayerRate layer_rate) {
  const ConductivityTable table = ConductivityTable::build(coating, default_rates());
  std::vector<ParametricRow> rows;
  for (double sf : section_factors)
    for (double dft_mm : dfts_mm) {
      auto multilayer = [&](const std::string& fire) {
        Scenario s;
        s.fire = heating_curve(fire);
        s.section_factor = sf;
        s.dft = dft_mm * 1e-3;
        s.end = 14400.0;
        // The thesis's furnace curves are given to 3 h; its 4 h study holds their last
        // temperature beyond (the named fires run on).
        s.hold_last = true;
        s.expansion = false;
        s.layer_rate = layer_rate;
        return run_scenario(coating, table, s);
      };
      // EN 13381-4: the conductivity the ISO 834 test implies (4.19, no fire-side
      // resistance; the coating's heat capacity in phi), applied by the same equation (4.8) to the
      // other fires, as a designer would; against the multi-layer model in each fire.
      const auto iso = multilayer("iso834");
      std::vector<double> t, Tf, Ts;
      for (const auto& r : iso)
        t.push_back(r.t), Tf.push_back(r.T_fire), Ts.push_back(r.T_steel);
      materials::Conductivity iso_lambda;
      for (const auto& r :
           en13381_inverse(t, Tf, Ts, sf, dft_mm * 1e-3, coating.density, coating.specific_heat))
        if (iso_lambda.table.x.empty() || r.T_mean > iso_lambda.table.x.back())
          iso_lambda.table.x.push_back(r.T_mean), iso_lambda.table.y.push_back(r.lambda);
      if (iso_lambda.table.x.size() < 2)
        throw InputError("parametric: the ISO 834 run gave no conductivity");
      for (const auto& fire : fires) {
        const auto ml = steel_history(fire == "iso834" ? iso : multilayer(fire));
        materials::SteelProblem p;
        p.section_factor = sf;
        p.thickness = dft_mm * 1e-3;
        p.conductivity = iso_lambda;
        p.coating_density = coating.density;
        p.coating_specific_heat = coating.specific_heat;
        p.end = 14400.0;
        p.hold_last = true; // as the multi-layer runs above
        const auto designed = materials::protected_steel(p, heating_curve(fire));
        rows.push_back({sf, dft_mm, fire, materials::time_to_reach(ml, limit),
                        materials::time_to_reach(designed, limit), steel_at(ml, 3600.0),
                        steel_at(designed, 3600.0)});
      }
    }
  return rows;
}

void run_parametric(const CoatingData& coating, const std::vector<double>& sfs,
                    const std::vector<double>& dfts, const std::vector<std::string>& fires,
                    double limit, std::ostream& csv, LayerRate layer_rate) {
  const auto rows = parametric_study(coating, sfs, dfts, fires, limit, layer_rate);
  csv << "# intusph-analytic parametric: multi-layer steel temperatures (4.9, 4.15-4.18, layer "
         "heating rate "
      << to_string(layer_rate)
      << ") against the ISO 834 conductivity of EN 13381-4 (4.19) applied with 4.8; -1: not "
         "reached in 4 h\n";
  // What the prediction can claim, per fire: the expansion model against measured on the
  // closest table, and no steel record.
  csv << "# validation: the expansion model's MAPE against measured, by the table closest to "
         "each fire:";
  for (std::size_t k = 0; k < fires.size(); ++k) {
    const ValidationBasis basis = expansion_validation(fires[k]);
    char text[96];
    std::snprintf(text, sizeof text, "%s %s %.1f %%", k == 0 ? "" : ",", fires[k].c_str(),
                  100 * basis.mape);
    csv << text;
  }
  csv << "; the steel temperatures have not been compared with measured records here\n";
  csv << "section_factor_per_m,dft_mm,fire,t_limit_multilayer_min,t_limit_iso_lambda_min,"
         "steel60_multilayer_C,steel60_iso_lambda_C\n";
  int unsafe = 0, conservative = 0;
  for (const auto& r : rows) {
    auto minutes = [](double s) { return s < 0 ? -1.0 : s / 60.0; };
    csv << r.section_factor << "," << r.dft_mm << "," << r.fire << ","
        << minutes(r.t_limit_multilayer) << "," << minutes(r.t_limit_iso_lambda) << ","
        << r.T60_multilayer << "," << r.T60_iso_lambda << "\n";
    if (r.fire != "iso834") (r.T60_iso_lambda < r.T60_multilayer ? unsafe : conservative)++;
  }
  std::fprintf(
      stderr,
      "%zu cases; outside ISO 834 the ISO conductivity under-predicts the steel at 60 min in %d"
      " (unsafe) and over-predicts it in %d (safe side)\n",
      rows.size(), unsafe, conservative);
}

void run_screen(const std::vector<std::string>& files, const std::string& fire, double sf,
                double dft, double limit, double end, bool hold_last, std::ostream& csv,
                LayerRate layer_rate) {
  struct Entry {
    std::string name, file;
    double t_limit, E_max;
    LimitBand band;
  };
  // Every formulation's band carries the model's error as validated on the one coating with
  // measured tables (the shipped one), on the table closest to this fire.
  const ValidationBasis basis = expansion_validation(fire);
  std::vector<Entry> entries;
  for (const auto& file : files) {
    const CoatingData c = CoatingData::load(file, "", "", "");
    const ConductivityTable table = ConductivityTable::build(c, default_rates());
    Scenario s;
    s.fire = heating_curve(fire);
    s.section_factor = sf;
    s.dft = dft;
    s.end = end;
    s.hold_last = hold_last;
    s.layer_rate = layer_rate;
    const auto history = run_scenario(c, table, s);
    double E = 1;
    for (const auto& r : history)
      E = std::max(E, r.E);
    s.expansion = false;
    entries.push_back({c.name, file, materials::time_to_reach(steel_history(history), limit), E,
                       time_to_limit_band(c, default_rates(), s, limit, basis.mape)});
  }
  std::stable_sort(entries.begin(), entries.end(), [&](const Entry& a, const Entry& b) {
    const double ta = a.t_limit < 0 ? 1e300 : a.t_limit, tb = b.t_limit < 0 ? 1e300 : b.t_limit;
    return ta > tb;
  });
  csv << "# intusph-analytic screen: fire " << fire << ", Ap/V " << sf << " 1/m, DFT " << dft * 1e3
      << " mm, limit " << limit << " C, layer heating rate " << to_string(layer_rate)
      << "; best first; -1: not reached in " << end / 60 << " min\n";
  csv << "# band: each formulation's run with its expansion ratios scaled by 1 -/+ "
      << 100 * basis.mape << " %, the expansion model's MAPE against measured on table "
      << basis.table
      << " (the shipped coating's); the steel temperatures have not been compared with "
         "measured records here\n";
  csv << "rank,name,file,time_to_limit_min,band_low_min,band_high_min,overlaps_next,"
         "largest_expansion_ratio\n";
  const auto minutes = [](double t) { return t < 0 ? -1.0 : t / 60; };
  // A band that is not reached within the run ends at the run's end.
  const auto high = [&](const Entry& e) { return e.band.high < 0 ? end : e.band.high; };
  const auto low = [&](const Entry& e) { return e.band.low < 0 ? end : e.band.low; };
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const auto& e = entries[k];
    const bool overlaps = k + 1 < entries.size() && low(e) <= high(entries[k + 1]);
    csv << k + 1 << "," << e.name << "," << e.file << "," << minutes(e.t_limit) << ","
        << minutes(e.band.low) << "," << minutes(e.band.high) << ","
        << (k + 1 < entries.size() ? (overlaps ? "yes" : "no") : "-") << "," << e.E_max << "\n";
    std::fprintf(stderr, "%zu. %s: %s (band %.1f-%.1f min; E %.1f)%s\n", k + 1, e.name.c_str(),
                 e.t_limit < 0 ? "does not reach the limit"
                               : (std::to_string(e.t_limit / 60) + " min").c_str(),
                 low(e) / 60, high(e) / 60, e.E_max,
                 overlaps ? "; its band overlaps the next one's: the model cannot rank these two"
                          : "");
  }
}

namespace {
CoatingData with_parameter(const CoatingData& c, const std::string& parameter, double value) {
  CoatingData out = c;
  if (parameter == "viscosity_scale")
    out.viscosity_scale = value;
  else if (parameter == "gas_retained")
    out.gas_retained = value;
  else
    throw InputError("--parameter: expected viscosity_scale or gas_retained, got '" + parameter +
                     "'");
  return out;
}
double mape_of(const CoatingData& c, const std::vector<Specimen>& specimens) {
  return mape(expansion_table(c, specimens), [](const TableRow& r) { return r.ours; });
}
} // namespace

Calibration calibrate_parameter(const CoatingData& coating, const std::string& parameter,
                                const std::vector<Specimen>& train,
                                const std::vector<Specimen>& validate, double lo, double hi) {
  with_parameter(coating, parameter, 1.0); // validates the name
  if (!(lo > 0) || !(hi > lo)) throw InputError("calibrate: expected 0 < --lo < --hi");
  if (train.empty()) throw InputError("--train: expected at least one specimen");
  auto objective = [&](double log_value) {
    return mape_of(with_parameter(coating, parameter, std::exp(log_value)), train);
  };
  // A coarse scan (the error need not be unimodal), then golden-section refinement.
  const double a0 = std::log(lo), b0 = std::log(hi);
  const int scan = 13;
  int best = 0;
  std::vector<double> f(scan);
  for (int k = 0; k < scan; ++k) {
    f[k] = objective(a0 + (b0 - a0) * k / (scan - 1));
    if (f[k] < f[best]) best = k;
  }
  double a = a0 + (b0 - a0) * std::max(0, best - 1) / (scan - 1);
  double b = a0 + (b0 - a0) * std::min(scan - 1, best + 1) / (scan - 1);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a), f1 = objective(x1), f2 = objective(x2);
  for (int it = 0; it < 20; ++it) {
    if (f1 < f2)
      b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a), f1 = objective(x1);
    else
      a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a), f2 = objective(x2);
  }
  const double value = std::exp(f1 < f2 ? x1 : x2);
  const CoatingData fitted = with_parameter(coating, parameter, value);
  return {value, mape_of(fitted, train), validate.empty() ? 0.0 : mape_of(fitted, validate)};
}

void run_calibration(const CoatingData& coating, const std::string& parameter,
                     const std::vector<std::string>& train_ids, double lo, double hi,
                     const std::vector<Specimen>& all, std::ostream& csv) {
  if (parameter == "gas_retained") lo = std::max(lo, 1e-3), hi = std::min(hi, 1.0);
  std::vector<Specimen> train, validate;
  for (const auto& id : train_ids)
    train.push_back(find_specimen(all, id));
  for (const auto& s : all)
    if (std::find(train_ids.begin(), train_ids.end(), s.id) == train_ids.end())
      validate.push_back(s);
  const Calibration cal = calibrate_parameter(coating, parameter, train, validate, lo, hi);
  const auto before = expansion_table(coating, all);
  const auto after = expansion_table(with_parameter(coating, parameter, cal.value), all);
  csv << "# intusph-analytic calibrate: " << parameter << " = " << cal.value << " fitted on "
      << train.size() << " training specimens (MAPE " << cal.train_mape
      << " %); validation on the other " << validate.size() << " (MAPE " << cal.validate_mape
      << " %). Not the default path: pass the value explicitly to use it.\n";
  csv << "id,role,heating,measured_E,thesis_E,default_E,calibrated_E\n";
  for (std::size_t k = 0; k < all.size(); ++k) {
    const bool is_train =
        std::find(train_ids.begin(), train_ids.end(), all[k].id) != train_ids.end();
    csv << all[k].id << "," << (is_train ? "train" : "validate") << "," << all[k].heating << ","
        << all[k].measured_E << "," << all[k].thesis_E << "," << before[k].ours << ","
        << after[k].ours << "\n";
  }
  std::fprintf(stderr,
               "%s = %.6g: training MAPE %.1f %% (%zu specimens), validation MAPE %.1f %% (%zu)\n",
               parameter.c_str(), cal.value, cal.train_mape, train.size(), cal.validate_mape,
               validate.size());
}

} // namespace intusph::analytic
