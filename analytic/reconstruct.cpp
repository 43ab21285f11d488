#include "analytic/reconstruct.hpp"

#include "sph/io/input_record.hpp"

#include "sph/io/error.hpp"

#include <unsupported/Eigen/NonLinearOptimization>
#include <unsupported/Eigen/NumericalDiff>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace intusph::analytic {

namespace {

const std::vector<std::string>& table_names() {
  static const std::vector<std::string> names = {"slow", "iso834", "fast", "cone50", "cone65"};
  return names;
}

std::vector<Specimen> of_tables(const std::vector<Specimen>& all,
                                const std::vector<std::string>& tables) {
  std::vector<Specimen> out;
  for (const auto& s : all)
    if (std::find(tables.begin(), tables.end(), s.heating) != tables.end()) out.push_back(s);
  return out;
}

double logistic(double z) {
  return 1.0 / (1.0 + std::exp(-z));
}

// The fit's parameters: the polynomial's coefficients, then (optionally) the logit of the
// retained gas fraction.
struct Fit {
  const CoatingData& base;
  const std::vector<Specimen>& train;
  const ReconstructionOptions& options;
  int order() const { return options.order; }

  CoatingData coating(const Eigen::VectorXd& p) const {
    CoatingData c = base;
    std::vector<double> coefficients(p.data(), p.data() + order() + 1);
    c.viscosity = tabulate_viscosity(coefficients, options.T_lo, options.T_hi);
    c.viscosity_scale = 1.0;
    if (options.fit_gas_retained) c.gas_retained = logistic(p[order() + 1]);
    return c;
  }
  void residuals(const Eigen::VectorXd& p, Eigen::VectorXd& r) const {
    const auto rows = expansion_table(coating(p), train);
    for (std::size_t k = 0; k < rows.size(); ++k)
      r[static_cast<Eigen::Index>(k)] = std::log(rows[k].ours / rows[k].specimen.thesis_E);
  }
};

// The functor shape Eigen's NumericalDiff and LevenbergMarquardt expect.
struct FitFunctor {
  using Scalar = double;
  enum { InputsAtCompileTime = Eigen::Dynamic, ValuesAtCompileTime = Eigen::Dynamic };
  using InputType = Eigen::VectorXd;
  using ValueType = Eigen::VectorXd;
  using JacobianType = Eigen::MatrixXd;
  const Fit* fit;
  int* evaluations;
  int n_inputs, n_values;
  int inputs() const { return n_inputs; }
  int values() const { return n_values; }
  int operator()(const Eigen::VectorXd& p, Eigen::VectorXd& r) const {
    ++*evaluations;
    fit->residuals(p, r);
    return 0;
  }
};

double rms(const Eigen::VectorXd& r) {
  return r.size() > 0 ? std::sqrt(r.squaredNorm() / double(r.size())) : 0.0;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names)
    out += (out.empty() ? "" : ",") + n;
  return out;
}

void check_options(const std::vector<Specimen>& all, const ReconstructionOptions& o) {
  if (o.order < 1 || o.order > 7)
    throw InputError("--order: expected a polynomial order of 1 to 7, got " +
                     std::to_string(o.order));
  if (!(o.T_lo >= 20 && o.T_hi > o.T_lo && o.T_hi <= 1000))
    throw InputError("--window: expected 20 <= lo < hi <= 1000 C");
  if (o.train.empty()) throw InputError("--train: expected at least one table");
  std::set<std::string> seen;
  for (const auto* list : {&o.train, &o.validate})
    for (const auto& t : *list) {
      if (std::find(table_names().begin(), table_names().end(), t) == table_names().end())
        throw InputError("unknown table '" + t + "' (expected slow, iso834, fast, cone50, cone65)");
      if (!seen.insert(t).second)
        throw InputError("table '" + t +
                         "' is named twice (the training and validation tables "
                         "must differ)");
    }
  if (of_tables(all, o.train).size() <= static_cast<std::size_t>(o.order + 1))
    throw InputError("--train: " + std::to_string(of_tables(all, o.train).size()) +
                     " specimens cannot fix " + std::to_string(o.order + 1) + " coefficients");
}

} // namespace

double polynomial_log10_viscosity(const std::vector<double>& coefficients, double T_lo, double T_hi,
                                  double T) {
  const double x = std::clamp((2.0 * T - T_lo - T_hi) / (T_hi - T_lo), -1.0, 1.0);
  double value = 0, power = 1;
  for (double c : coefficients)
    value += c * power, power *= x;
  return std::clamp(value, -3.0, 13.0);
}

HeatingCheck heating_check(const CoatingData& coating) {
  auto final_E = [&](double rate) { return uniform_heating(coating, rate, 900.0, 10.0).back().E; };
  return {final_E(2.0), final_E(20.0), final_E(100.0)};
}

std::string heating_line(const HeatingCheck& h) {
  char text[240];
  std::snprintf(text, sizeof text,
                "Fig. 4.1, uniform heating: E = %.1f / %.1f / %.1f at 2 / 20 / 100 C/min; "
                "100 C/min below 8: %s; 20 C/min at least 0.9 of 2 C/min: %s",
                h.E2, h.E20, h.E100, h.E100 < 8.0 ? "met" : "MISSED",
                h.E20 >= 0.9 * h.E2 ? "met" : "MISSED");
  return text;
}

materials::XyTable tabulate_viscosity(const std::vector<double>& coefficients, double T_lo,
                                      double T_hi) {
  materials::XyTable t;
  t.file = "(fitted viscosity)";
  for (int T = 20; T <= 1000; T += 5) {
    t.x.push_back(T);
    t.y.push_back(std::pow(10.0, polynomial_log10_viscosity(coefficients, T_lo, T_hi, T)));
    t.lines.push_back(0);
  }
  return t;
}

std::vector<TableScore> score_tables(const CoatingData& coating, const std::vector<Specimen>& all,
                                     const std::vector<std::string>& train,
                                     const std::vector<std::string>& validate) {
  std::vector<TableScore> scores;
  const auto rows = expansion_table(coating, all);
  for (const auto* list : {&train, &validate})
    for (const auto& name : *list) {
      TableScore s{name, list == &train, 0, 0, 0, 0, 0};
      for (const auto& r : rows) {
        if (r.specimen.heating != name) continue;
        const double m = r.specimen.measured_E, th = r.specimen.thesis_E;
        s.mape_thesis += std::abs(r.ours - th) / th;
        s.mape_measured += std::abs(r.ours - m) / m;
        s.thesis_mape_measured += std::abs(th - m) / m;
        s.zhang_mape_measured += std::abs(r.specimen.zhang_E - m) / m;
        ++s.specimens;
      }
      const double scale = s.specimens > 0 ? 100.0 / double(s.specimens) : 0.0;
      s.mape_thesis *= scale, s.mape_measured *= scale, s.thesis_mape_measured *= scale,
          s.zhang_mape_measured *= scale;
      scores.push_back(s);
    }
  return scores;
}

Reconstruction reconstruct_viscosity(const CoatingData& base, const std::vector<Specimen>& all,
                                     const ReconstructionOptions& o) {
  check_options(all, o);
  const std::vector<Specimen> train = of_tables(all, o.train);
  const Fit fit{base, train, o};
  const int n = o.order + 1 + (o.fit_gas_retained ? 1 : 0);
  int evaluations = 0;
  FitFunctor functor{&fit, &evaluations, n, static_cast<int>(train.size())};

  // Start: the best constant curve of a coarse scan about the given level (the error is far
  // from quadratic across decades of viscosity), then Levenberg-Marquardt from there.
  Eigen::VectorXd p = Eigen::VectorXd::Zero(n), r(train.size());
  if (o.fit_gas_retained) p[o.order + 1] = 2.0; // 88 % retained
  double best = 1e300, best_level = o.start_log10_eta;
  for (double level = o.start_log10_eta - 2.5; level <= o.start_log10_eta + 2.51; level += 0.5) {
    p[0] = level;
    functor(p, r);
    if (rms(r) < best) best = rms(r), best_level = level;
  }
  p[0] = best_level;

  Eigen::NumericalDiff<FitFunctor> numerical(functor, 1e-4); // steps of about 1 % in log10
  Eigen::LevenbergMarquardt<Eigen::NumericalDiff<FitFunctor>> lm(numerical);
  lm.parameters.maxfev = std::max(1, o.max_evaluations / (n + 1));
  lm.parameters.xtol = 1e-5;
  lm.parameters.ftol = 1e-6;
  const auto status = lm.minimize(p);

  Reconstruction out;
  out.coefficients.assign(p.data(), p.data() + o.order + 1);
  out.gas_retained = o.fit_gas_retained ? logistic(p[o.order + 1]) : base.gas_retained;
  out.viscosity = tabulate_viscosity(out.coefficients, o.T_lo, o.T_hi);
  functor(p, r);
  out.rms_log_residual = rms(r);
  out.evaluations = evaluations;
  using Status = Eigen::LevenbergMarquardtSpace::Status;
  out.converged = status != Status::TooManyFunctionEvaluation &&
                  status != Status::ImproperInputParameters && std::isfinite(out.rms_log_residual);
  switch (status) {
  case Status::RelativeReductionTooSmall:
  case Status::RelativeErrorTooSmall:
  case Status::RelativeErrorAndReductionTooSmall:
  case Status::FtolTooSmall:
  case Status::XtolTooSmall:
    out.stop_reason = "converged (steps and reductions below tolerance)";
    break;
  case Status::CosinusTooSmall:
  case Status::GtolTooSmall:
    out.stop_reason = "converged (gradient orthogonal to the residuals)";
    break;
  case Status::TooManyFunctionEvaluation:
    out.stop_reason = "stopped at the evaluation limit (--max-evaluations)";
    break;
  default:
    out.stop_reason = "the optimiser refused its inputs";
    break;
  }
  CoatingData fitted = base;
  fitted.viscosity = out.viscosity;
  fitted.viscosity_scale = 1.0;
  fitted.gas_retained = out.gas_retained;
  out.scores = score_tables(fitted, all, o.train, o.validate);
  out.heating = heating_check(fitted);
  return out;
}

void print_scores(const std::vector<TableScore>& scores, std::ostream& out) {
  char line[200];
  std::snprintf(line, sizeof line, "%-8s %-9s %4s  %13s  %14s  %14s  %13s\n", "table", "role", "n",
                "ours v thesis", "ours v measured", "thesis v meas.", "Zhang v meas.");
  out << line;
  for (const auto& s : scores) {
    std::snprintf(line, sizeof line, "%-8s %-9s %4zu  %12.1f%%  %14.1f%%  %13.1f%%  %12.1f%%\n",
                  s.table.c_str(), s.train ? "train" : "validate", s.specimens, s.mape_thesis,
                  s.mape_measured, s.thesis_mape_measured, s.zhang_mape_measured);
    out << line;
  }
}

void write_reconstruction(const Reconstruction& r, const CoatingData& base,
                          const ReconstructionOptions& o, const std::string& command,
                          const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError(dir + ": expected an existing folder for the fitted data files");
  std::ostringstream header;
  header << provenance_line(command)
         << "# An explicit inversion (intusph-analytic reconstruct, analytic/reconstruct.hpp):\n"
         << "# log10 eta(T) a polynomial of order " << o.order << " over " << o.T_lo << "-"
         << o.T_hi << " C (held at its ends outside),\n"
         << "# fitted by Levenberg-Marquardt to the thesis's own predictions (thesis_E of\n"
         << "# specimens.csv) of the training tables " << join(o.train) << "; validated on "
         << (o.validate.empty() ? std::string("none") : join(o.validate)) << ".\n"
         << "# " << r.evaluations << " evaluations, " << r.stop_reason
         << "; rms of ln(E_ours / E_thesis) on training: " << r.rms_log_residual << "\n";
  char text[160];
  header << "# coefficients (x = (2T - lo - hi) / (hi - lo)):";
  for (double c : r.coefficients) {
    std::snprintf(text, sizeof text, " %.9g", c);
    header << text;
  }
  header << "\n";
  if (o.fit_gas_retained) header << "# retained gas fraction (fitted): " << r.gas_retained << "\n";
  header << "# " << heating_line(r.heating) << "\n";
  header << "# Mean absolute percentage errors per table:\n";
  std::ostringstream table;
  print_scores(r.scores, table);
  std::istringstream lines(table.str());
  for (std::string line; std::getline(lines, line);)
    header << "#   " << line << "\n";

  std::vector<std::pair<fs::path, std::string>> files;
  std::ostringstream viscosity;
  viscosity << header.str() << "temperature_C,viscosity_Pa_s\n";
  for (std::size_t k = 0; k < r.viscosity.x.size(); ++k) {
    std::snprintf(text, sizeof text, "%g,%.6e\n", r.viscosity.x[k], r.viscosity.y[k]);
    viscosity << text;
  }
  files.emplace_back(fs::path(dir) / "viscosity.csv", viscosity.str());
  if (o.fit_gas_retained) {
    // The retained fraction folded into the conversion curve: the gas that drives growth.
    std::ostringstream tga;
    tga << header.str() << "# The conversion curve of "
        << std::filesystem::path(base.conversion.file).filename().string()
        << " times the retained fraction.\ntemperature_C,fraction_converted\n";
    for (std::size_t k = 0; k < base.conversion.x.size(); ++k) {
      std::snprintf(text, sizeof text, "%g,%.6g\n", base.conversion.x[k],
                    base.conversion.y[k] * r.gas_retained);
      tga << text;
    }
    files.emplace_back(fs::path(dir) / "tga_conversion.csv", tga.str());
  }
  // All written under temporary names first, then renamed: a failure replaces nothing.
  for (const auto& [file, content] : files) {
    std::ofstream out(file.string() + ".part");
    out << content;
    out.flush();
    if (!out) {
      for (const auto& f : files)
        fs::remove(f.first.string() + ".part", ec);
      throw OutputError(file.string() + ": write failed (disk full?); nothing was replaced");
    }
  }
  for (const auto& f : files)
    fs::rename(f.first.string() + ".part", f.first);
}

} // namespace intusph::analytic
