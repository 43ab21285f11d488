#include "fire_curves.hpp"

#include "error.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace intusph::analytic {

FireCurve FireCurve::named(const std::string& name) {
  if (name != "iso834" && name != "hydrocarbon" && name != "smouldering")
    throw InputError("--fire: expected iso834, hydrocarbon, smouldering or a CSV file, got '" +
                     name + "'");
  FireCurve curve;
  curve.name_ = name;
  return curve;
}

FireCurve FireCurve::from_csv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open fire curve");
  FireCurve curve;
  curve.name_ = file;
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
    const double t = std::strtod(a.c_str(), &end);
    if (end == a.c_str()) {
      if (curve.times_.empty()) continue; // header
      throw InputError(file + ":" + std::to_string(row) +
                       ": column 1 (time_s): expected a number, got '" + a + "'");
    }
    const double T = std::strtod(b.c_str(), &end);
    if (end == b.c_str() || !std::isfinite(T))
      throw InputError(file + ":" + std::to_string(row) +
                       ": column 2 (temperature_C): expected a number, got '" + b + "'");
    if (!curve.times_.empty() && !(t > curve.times_.back()))
      throw InputError(file + ":" + std::to_string(row) +
                       ": column 1 (time_s): times must increase");
    if (T < -273.15)
      throw InputError(file + ":" + std::to_string(row) +
                       ": column 2 (temperature_C): below absolute zero");
    curve.times_.push_back(t);
    curve.temperatures_.push_back(T);
  }
  if (curve.times_.size() < 2) throw InputError(file + ": a fire curve needs at least two rows");
  return curve;
}

double FireCurve::temperature(double t) const {
  const double minutes = t / 60.0;
  if (!times_.empty()) {
    if (t <= times_.front()) return temperatures_.front();
    if (t >= times_.back()) return temperatures_.back();
    std::size_t k = 1;
    while (times_[k] < t)
      ++k;
    const double f = (t - times_[k - 1]) / (times_[k] - times_[k - 1]);
    return temperatures_[k - 1] + f * (temperatures_[k] - temperatures_[k - 1]);
  }
  if (name_ == "iso834") return 20.0 + 345.0 * std::log10(8.0 * minutes + 1.0);
  if (name_ == "hydrocarbon")
    return 20.0 +
           1080.0 * (1.0 - 0.325 * std::exp(-0.167 * minutes) - 0.675 * std::exp(-2.5 * minutes));
  // smouldering
  if (minutes <= 21.0) return 154.0 * std::pow(minutes, 0.25) + 20.0;
  return 345.0 * std::log10(8.0 * (minutes - 20.0) + 1.0) + 20.0;
}

} // namespace intusph::analytic
