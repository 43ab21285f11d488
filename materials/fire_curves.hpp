// Fire and furnace curves, gas temperature in degrees C against time in s: the one
// implementation that intusph-analytic (the fire of Chapters 3-4) and the solver (a wall or
// free-surface temperature history) both use.
//
// ISO 834 / EN 1991-1-2 standard fire: T = 20 + 345 log10(8 t/60 + 1) (t in s here).
// EN 1991-1-2 hydrocarbon: T = 20 + 1080 (1 - 0.325 exp(-0.167 t_min) - 0.675 exp(-2.5 t_min)).
// Smouldering (EN 13381-8, thesis 4.20-4.21): T = 154 t_min^0.25 + 20 up to 21 min, then
// 345 log10(8 (t_min - 20) + 1) + 20.
// A tabulated curve (CSV time_s,temperature_C, strictly increasing time) for the slow and
// fast furnace curves of the thesis, which it gives only as figures (data/furnace_*.csv).
#pragma once

#include "materials/xy_table.hpp"

#include <string>
#include <vector>

namespace intusph::materials {

class FireCurve {
public:
  static FireCurve named(const std::string& name); // iso834 | hydrocarbon | smouldering
  static FireCurve from_csv(const std::string& file);
  // A curve by the name a user gives: iso834, hydrocarbon, smouldering, slow or fast (the
  // furnace CSVs of the material data folder), or the path of a CSV file (it holds a '.' or
  // a '/'). An unknown name is an InputError that lists the known ones.
  static FireCurve resolve(const std::string& name);
  // The names resolve() knows besides files, for messages and --help.
  static const char* known_names() { return "iso834, hydrocarbon, smouldering, slow, fast"; }
  double temperature(double t_seconds) const;
  // A tabulated curve that ends before `end` (s) is an InputError naming its file and
  // `end_option`, unless hold_last: its last temperature is then held (the named curves
  // have no end).
  void require_until(double end, bool hold_last, const std::string& end_option,
                     const std::string& hold_option = "--hold-last") const;
  const std::string& name() const { return name_; }
  bool tabulated() const { return !table_.x.empty(); }
  const XyTable& table() const { return table_; }

private:
  std::string name_;
  XyTable table_; // tabulated curves only
};

} // namespace intusph::materials
