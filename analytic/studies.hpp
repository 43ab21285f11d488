// The multi-run commands of intusph-analytic: the Chapter 4 parametric study (4.6), the
// formulation screener and the explicit calibration of one parameter. Each writes CSV to
// `csv` and a summary to standard error.
#pragma once

#include "analytic/coating.hpp"
#include "analytic/specimens.hpp"

#include <array>
#include <ostream>
#include <string>
#include <vector>

namespace intusph::analytic {

// time_s,gas_C,steel_C columns of a CSV (the `steel` output), by header name.
std::array<std::vector<double>, 3> read_history(const std::string& file);
std::vector<std::string> split_names(const std::string& text);

struct ParametricRow {
  double section_factor, dft_mm;
  std::string fire;
  double t_limit_multilayer, t_limit_iso_lambda; // s, < 0: not reached in 4 h
  double T60_multilayer, T60_iso_lambda;         // steel C at 60 min
};
std::vector<ParametricRow> parametric_study(const CoatingData& coating,
                                            const std::vector<double>& section_factors,
                                            const std::vector<double>& dfts_mm,
                                            const std::vector<std::string>& fires, double limit,
                                            LayerRate layer_rate = LayerRate::Step);
void run_parametric(const CoatingData& coating, const std::vector<double>& section_factors,
                    const std::vector<double>& dfts_mm, const std::vector<std::string>& fires,
                    double limit, std::ostream& csv, LayerRate layer_rate = LayerRate::Step);

void run_screen(const std::vector<std::string>& formulations, const std::string& fire,
                double section_factor, double dft, double limit, double end, bool hold_last,
                std::ostream& csv, LayerRate layer_rate = LayerRate::Mean);

struct Calibration {
  double value, train_mape, validate_mape;
};
Calibration calibrate_parameter(const CoatingData& coating, const std::string& parameter,
                                const std::vector<Specimen>& train,
                                const std::vector<Specimen>& validate, double lo, double hi);
void run_calibration(const CoatingData& coating, const std::string& parameter,
                     const std::vector<std::string>& train_ids, double lo, double hi,
                     const std::vector<Specimen>& all, std::ostream& csv);

} // namespace intusph::analytic
