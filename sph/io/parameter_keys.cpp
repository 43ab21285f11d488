// The parameter schema's table: every key of case.yaml and params.yaml described once (name,
// member, type, default, range, unit, doc), and the enum names. Adding an option is one entry
// here and the physics that reads it.
#include "sph/io/parameter_schema.hpp"

#include "sph/io/error.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <type_traits>

namespace intusph {

// ---- enum names ---------------------------------------------------------------------------
template <> const std::vector<std::pair<KernelType, std::string>>& enum_names() {
  static const std::vector<std::pair<KernelType, std::string>> items = {
      {KernelType::Wendland, "wendland"},
      {KernelType::CubicSpline, "cubic"},
      {KernelType::Quadratic, "quadratic"},
      {KernelType::Gaussian, "gaussian"}};
  return items;
}
template <> const std::vector<std::pair<TimeScheme, std::string>>& enum_names() {
  static const std::vector<std::pair<TimeScheme, std::string>> items = {
      {TimeScheme::PredictorCorrector, "predictor_corrector"},
      {TimeScheme::Symplectic, "symplectic"}};
  return items;
}
template <> const std::vector<std::pair<EosType, std::string>>& enum_names() {
  static const std::vector<std::pair<EosType, std::string>> items = {
      {EosType::Tait, "tait"}, {EosType::Morris, "morris"}, {EosType::IdealGas, "ideal_gas"}};
  return items;
}
template <> const std::vector<std::pair<ViscosityModel, std::string>>& enum_names() {
  static const std::vector<std::pair<ViscosityModel, std::string>> items = {
      {ViscosityModel::Artificial, "artificial"}, {ViscosityModel::Laminar, "laminar"}};
  return items;
}
template <> const std::vector<std::pair<DensityFilterType, std::string>>& enum_names() {
  static const std::vector<std::pair<DensityFilterType, std::string>> items = {
      {DensityFilterType::None, "none"},
      {DensityFilterType::Shepard, "shepard"},
      {DensityFilterType::Mls, "mls"}};
  return items;
}
template <> const std::vector<std::pair<ContinuityForm, std::string>>& enum_names() {
  static const std::vector<std::pair<ContinuityForm, std::string>> items = {
      {ContinuityForm::Standard, "standard"},
      {ContinuityForm::Multiphase, "multiphase"},
      {ContinuityForm::Summation, "summation"}};
  return items;
}
template <> const std::vector<std::pair<Precision, std::string>>& enum_names() {
  static const std::vector<std::pair<Precision, std::string>> items = {
      {Precision::Double, "double"}, {Precision::Float, "float"}};
  return items;
}
template <> const std::vector<std::pair<LatticeType, std::string>>& enum_names() {
  static const std::vector<std::pair<LatticeType, std::string>> items = {
      {LatticeType::SimpleCubic, "sc"}, {LatticeType::BodyCentredCubic, "bcc"}};
  return items;
}

namespace {
template <class E> std::string name_of(E value) {
  for (const auto& [v, n] : enum_names<E>())
    if (v == value) return n;
  return "?";
}

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}
} // namespace

std::string to_string(KernelType v) {
  return name_of(v);
}
std::string to_string(TimeScheme v) {
  return name_of(v);
}
std::string to_string(EosType v) {
  return name_of(v);
}
std::string to_string(ViscosityModel v) {
  return name_of(v);
}
std::string to_string(DensityFilterType v) {
  return name_of(v);
}
std::string to_string(ContinuityForm v) {
  return name_of(v);
}
std::string to_string(LatticeType v) {
  return name_of(v);
}
std::string to_string(Precision v) {
  return name_of(v);
}

// ---- keys -----------------------------------------------------------------------------------
std::string SchemaBounds::text() const {
  const bool has_lo = lo > -std::numeric_limits<double>::infinity();
  const bool has_hi = hi < std::numeric_limits<double>::infinity();
  if (has_lo && has_hi)
    return std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + format_number(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + format_number(hi);
  return "";
}

std::string SchemaKey::name() const {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? path : path.substr(dot + 1);
}
std::string SchemaKey::parent() const {
  const auto dot = path.rfind('.');
  return dot == std::string::npos ? "" : path.substr(0, dot);
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const SchemaBounds kPositive{0, kInf, true, false};
const SchemaBounds kNonNegative{0, kInf, false, false};
SchemaBounds closed(double lo, double hi) {
  return {lo, hi, false, false};
}

// The member a key sets, as a function of the parameters (a captureless lambda).
template <class T> using Member = T& (*)(Params&);

SchemaKey base(std::string path, SchemaType type, unsigned files, unsigned required_in,
               std::string unit, std::string doc) {
  SchemaKey k;
  k.path = std::move(path), k.type = type, k.files = files, k.required_in = required_in;
  k.unit = std::move(unit), k.doc = std::move(doc);
  return k;
}

// "expected a value in (0, 1] (CFL number (5.85)), got 2"
void check_bounds(const SchemaKey& key, const YamlValue& value, double x) {
  if (key.bounds.contains(x)) return;
  const std::string range = key.bounds.text();
  const bool interval = range[0] == '(' || range[0] == '[';
  value.fail("expected a value " + std::string(interval ? "in " : "") + range + " (" + key.doc +
             "), got " + value.node().Scalar());
}

SchemaKey real(std::string path, unsigned files, unsigned required_in, std::string unit,
               SchemaBounds bounds, double fallback, std::string doc, Member<double> member) {
  SchemaKey k =
      base(std::move(path), SchemaType::Real, files, required_in, std::move(unit), std::move(doc));
  k.bounds = bounds;
  k.default_text = (required_in & kCaseFile) ? "" : format_number(fallback);
  const SchemaKey copy = k;
  k.read = [member, copy](Params& p, const YamlValue& v) {
    const double x = v.as_double();
    check_bounds(copy, v, x);
    member(p) = x;
  };
  k.reset = [member, fallback](Params& p) { member(p) = fallback; };
  k.emit = [member](YAML::Emitter& out, const Params& p) { out << member(const_cast<Params&>(p)); };
  return k;
}

template <class T>
SchemaKey integer(std::string path, unsigned files, unsigned required_in, std::string unit,
                  SchemaBounds bounds, T fallback, std::string doc, Member<T> member) {
  SchemaKey k = base(std::move(path), SchemaType::Integer, files, required_in, std::move(unit),
                     std::move(doc));
  k.bounds = bounds;
  k.default_text = (required_in & kCaseFile) ? "" : std::to_string(fallback);
  const SchemaKey copy = k;
  k.read = [member, copy](Params& p, const YamlValue& v) {
    const long long x = v.as_int();
    check_bounds(copy, v, static_cast<double>(x));
    member(p) = static_cast<T>(x);
  };
  k.reset = [member, fallback](Params& p) { member(p) = fallback; };
  k.emit = [member](YAML::Emitter& out, const Params& p) { out << member(const_cast<Params&>(p)); };
  return k;
}

SchemaKey boolean(std::string path, unsigned files, bool fallback, std::string doc,
                  Member<bool> member) {
  SchemaKey k = base(std::move(path), SchemaType::Boolean, files, 0, "-", std::move(doc));
  k.default_text = fallback ? "true" : "false";
  k.read = [member](Params& p, const YamlValue& v) { member(p) = v.as_bool(); };
  k.reset = [member, fallback](Params& p) { member(p) = fallback; };
  k.emit = [member](YAML::Emitter& out, const Params& p) { out << member(const_cast<Params&>(p)); };
  return k;
}

// A choice among names, stored as the value each name stands for (an enum or a bool).
template <class T>
SchemaKey choice(std::string path, unsigned files, unsigned required_in,
                 std::vector<std::pair<T, std::string>> table, T fallback, std::string doc,
                 Member<T> member) {
  SchemaKey k = base(std::move(path), SchemaType::Choice, files, required_in, "-", std::move(doc));
  for (const auto& item : table)
    k.choices.push_back(item.second);
  for (const auto& item : table)
    if (item.first == fallback) k.default_text = item.second;
  k.read = [member, table, names = k.choices](Params& p, const YamlValue& v) {
    const std::string text = v.as_choice(names);
    for (const auto& item : table)
      if (item.second == text) member(p) = item.first;
  };
  k.reset = [member, fallback](Params& p) { member(p) = fallback; };
  k.emit = [member, table](YAML::Emitter& out, const Params& p) {
    for (const auto& item : table)
      if (item.first == member(const_cast<Params&>(p))) out << item.second;
  };
  return k;
}

SchemaKey map(std::string path, unsigned files, std::string doc, bool flow = false) {
  SchemaKey k = base(std::move(path), SchemaType::Map, files, 0, "", std::move(doc));
  k.flow = flow;
  return k;
}

SchemaKey structured(std::string path, unsigned files, unsigned required_in, std::string unit,
                     std::string doc) {
  return base(std::move(path), SchemaType::Structured, files, required_in, std::move(unit),
              std::move(doc));
}

std::vector<SchemaKey> build_schema() {
  constexpr unsigned C = kCaseFile, P = kParamsFile, B = kBothFiles;
  std::vector<SchemaKey> s;
  // clang-format off
  s.push_back(structured("format", P, P, "-", "params.yaml format tag, intusph-params-1"));
  s.push_back(structured("name", C, C, "-", "case name (written to params.yaml as `case`)"));
  s.push_back(structured("case", P, 0, "-", "case name"));
  s.push_back(structured("description", C, 0, "-", "free text"));
  s.push_back(integer<int>("dimension", B, B, "-", closed(2, 3), 3, "the dimension, 2 (x-z plane) or 3",
      [](Params& p) -> int& { return p.dimension; }));
  s.push_back(choice<KernelType>("kernel", B, P, enum_names<KernelType>(), KernelType::Wendland,
      "smoothing kernel", [](Params& p) -> KernelType& { return p.kernel; }));
  s.push_back(choice<Precision>("precision", B, 0, enum_names<Precision>(), Precision::Double,
      "particle fields in double or float (the fast path; positions, time and sums stay double)",
      [](Params& p) -> Precision& { return p.precision; }));
  s.push_back(map("decomposition", B, "distributed (MPI) runs: how the slabs are kept balanced", true));
  s.push_back(real("decomposition.rebalance_threshold", B, 0, "-", kPositive, 0.1,
      "MPI runs: rebalance the slabs when the largest rank holds more than (1 + this) x the mean",
      [](Params& p) -> double& { return p.rebalance_threshold; }));
  s.push_back(real("spacing", B, B, "m", kPositive, 0.0, "particle spacing dx",
      [](Params& p) -> double& { return p.spacing; }));
  s.push_back(choice<LatticeType>("lattice", B, P, enum_names<LatticeType>(), LatticeType::SimpleCubic,
      "initial lattice: simple or body-centred cubic", [](Params& p) -> LatticeType& { return p.lattice; }));
  s.push_back(real("h_coefficient", B, 0, "-", kPositive, 1.3, "smoothing length h over dx (or the diagonal)",
      [](Params& p) -> double& { return p.h_coefficient; }));
  s.push_back(structured("h_reference", C, 0, "-", "what h_coefficient multiplies: spacing (default) | diagonal (SPHysics)"));
  s.push_back(real("smoothing_length", P, P, "m", kPositive, 0.0, "smoothing length h (0.5-5 dx)",
      [](Params& p) -> double& { return p.h; }));
  s.push_back(real("cell_size", P, P, "m", kPositive, 0.0, "cell-list cell size (2h)",
      [](Params& p) -> double& { return p.cell_size; }));
  s.push_back(structured("domain", B, B, "m", "box {min: point, max: point}"));
  s.push_back(structured("domain.min", B, B, "m", "lower corner ([x, z] in 2-D)"));
  s.push_back(structured("domain.max", B, B, "m", "upper corner"));
  s.push_back(structured("periodic", B, P, "-", "periodic axes, e.g. [x, z]"));
  s.push_back(structured("gravity", B, P, "m/s^2", "gravity vector (default 0)"));
  s.push_back(structured("phases", B, B, "-", "list of phases (materials), one map each"));
  s.push_back(structured("phases[].name", B, B, "-", "phase name, referred to by the other keys"));
  s.push_back(structured("phases[].id", P, P, "-", "phase id, 0, 1, ... in order"));
  s.push_back(structured("phases[].eos", B, P, "-", "equation of state: tait (default) | morris | ideal_gas"));
  s.push_back(structured("phases[].rho0", B, B, "kg/m^3", "reference density (> 0)"));
  s.push_back(structured("phases[].sound_speed", B, B, "m/s", "c0 (> 0), or {coefficient, depth}: c0 = coefficient sqrt(g depth)"));
  s.push_back(structured("phases[].gamma", B, P, "-", "EoS exponent (default 7 Tait, 1 Morris, 1.4 ideal gas)"));
  s.push_back(structured("phases[].B", P, P, "Pa", "EoS constant B (derived)"));
  s.push_back(structured("phases[].background_pressure", B, P, "Pa", "background pressure X of 5.44 (default 0)"));
  s.push_back(structured("phases[].reservoir_pressure", B, 0, "Pa", "holds the phase at this pressure (a gas reservoir)"));
  s.push_back(structured("phases[].viscosity", B, B, "-", "{model: artificial, alpha} | {model: laminar, nu (m^2/s) | eta (Pa s) | eta_table (CSV, Pa s against C; thermal runs)}"));
  s.push_back(structured("phases[].viscosity.model", B, B, "-", "artificial | laminar"));
  s.push_back(structured("phases[].viscosity.alpha", B, 0, "-", "artificial viscosity alpha (5.50-5.54)"));
  s.push_back(structured("phases[].viscosity.nu", B, 0, "m^2/s", "kinematic viscosity (laminar; with eta_table: its value at the initial temperature)"));
  s.push_back(structured("phases[].viscosity.eta", C, 0, "Pa s", "dynamic viscosity, nu = eta / rho0 (laminar)"));
  s.push_back(structured("phases[].viscosity.eta_table", B, 0, "-", "eta(T): CSV temperature_C,viscosity_Pa_s (log10-interpolated; 'data:viscosity.csv' is the shipped one)"));
  s.push_back(structured("phases[].conductivity", B, 0, "W/(m K)", "thermal conductivity k (> 0; thermal runs)"));
  s.push_back(structured("phases[].heat_capacity", B, 0, "J/(kg K)", "specific heat c (> 0; thermal runs)"));
  s.push_back(structured("phases[].particle_mass", P, P, "kg", "reference particle mass (derived)"));
  s.push_back(structured("phases[].fluid_particles", P, P, "-", "fluid particles of the phase (derived)"));
  s.push_back(structured("surface_tension", B, P, "-", "list of {phases: [a, b], sigma (N/m, >= 0)} (5.58-5.64)"));
  s.push_back(structured("surface_tension[].phases", B, B, "-", "the two phases of the interface"));
  s.push_back(structured("surface_tension[].sigma", B, 0, "N/m", "surface tension coefficient (>= 0); or sigma_table"));
  s.push_back(structured("surface_tension[].sigma_table", B, 0, "-", "sigma(T): CSV temperature_C,surface_tension_N_per_m (thermal runs; 'data:surface_tension.csv')"));
  s.push_back(choice<bool>("surface_tension_model", B, 0, {{false, "hu_adams"}, {true, "wu"}}, false,
      "surface stress with d = dimension (Hu & Adams) or d = 1 (Wu et al.)",
      [](Params& p) -> bool& { return p.surface_tension_wu; }));
  s.push_back(map("no_penetration", B, "Das & Das repulsion between phases (5.86)", true));
  s.push_back(structured("no_penetration_xi", P, 0, "N m", "older params.yaml spelling of no_penetration.xi (read, not written)"));
  s.push_back(real("no_penetration.xi", B, 0, "N m", kNonNegative, 0.0, "repulsion constant xi (0: off)",
      [](Params& p) -> double& { return p.no_penetration_xi; }));
  s.push_back(structured("track_bubble", B, 0, "-", "{phase: NAME}: bubble.csv at every output (6.8)"));
  s.push_back(structured("track_bubble.phase", B, 0, "-", "the tracked gas phase"));
  s.push_back(real("free_surface_threshold", B, 0, "-", kNonNegative, 0.0,
      "div r below which a particle is a surface particle (5.70-5.71; 0: 1.5 in 2-D, 2.5 in 3-D)",
      [](Params& p) -> double& { return p.free_surface_threshold; }));
  s.push_back(map("breakdown_checks", B, "when a run has broken down (exit 3)", true));
  s.push_back(real("breakdown_checks.density_min", B, 0, "rho0", SchemaBounds{0, 1, true, true}, 0.5,
      "smallest liquid density, as a fraction of rho0", [](Params& p) -> double& { return p.breakdown.density_min; }));
  s.push_back(real("breakdown_checks.density_max", B, 0, "rho0", SchemaBounds{1, kInf, true, false}, 2.0,
      "largest liquid density, as a multiple of rho0", [](Params& p) -> double& { return p.breakdown.density_max; }));
  s.push_back(real("breakdown_checks.speed", B, 0, "c_max", kPositive, 5.0,
      "largest liquid speed, as a multiple of the largest sound speed", [](Params& p) -> double& { return p.breakdown.speed; }));
  s.push_back(map("boundary", B, "dynamic boundary particles (DBC)"));
  s.push_back(structured("boundary.type", P, P, "-", "dynamic"));
  s.push_back(structured("boundary.phase", B, P, "-", "the phase whose EoS the walls follow (default: the first)"));
  s.push_back(integer<int>("boundary.density_update_interval", B, 0, "steps", closed(1, kInf), 1,
      "steps between wall density updates (SPHysics ndt_DBCPerform)",
      [](Params& p) -> int& { return p.boundary.density_update_interval; }));
  s.push_back(map("time", B, "time integration and output"));
  s.push_back(choice<TimeScheme>("time.scheme", B, P, enum_names<TimeScheme>(), TimeScheme::PredictorCorrector,
      "integrator (5.75-5.80)", [](Params& p) -> TimeScheme& { return p.time.scheme; }));
  s.push_back(real("time.end", B, B, "s", kPositive, 1.0, "end time",
      [](Params& p) -> double& { return p.time.end; }));
  s.push_back(real("time.output_interval", B, B, "s", kPositive, 0.01, "time between snapshots",
      [](Params& p) -> double& { return p.time.output_interval; }));
  s.push_back(real("time.dt_initial", B, P, "s", kPositive, 1e-5, "first time step",
      [](Params& p) -> double& { return p.time.dt_initial; }));
  s.push_back(boolean("time.variable_dt", B, true, "variable time step (5.81-5.85)",
      [](Params& p) -> bool& { return p.time.variable_dt; }));
  s.push_back(real("time.cfl", B, P, "-", SchemaBounds{0, 1, true, false}, 0.2, "CFL number (5.85)",
      [](Params& p) -> double& { return p.time.cfl; }));
  s.push_back(real("time.first_output", B, 0, "s", kNonNegative, 0.0, "time of the first snapshot after t = 0",
      [](Params& p) -> double& { return p.time.first_output; }));
  s.push_back(map("density_filter", B, "Shepard or MLS density re-initialisation", true));
  s.push_back(choice<DensityFilterType>("density_filter.type", B, P, enum_names<DensityFilterType>(),
      DensityFilterType::None, "filter", [](Params& p) -> DensityFilterType& { return p.density_filter.type; }));
  s.push_back(integer<int>("density_filter.interval", B, 0, "steps", kNonNegative, 30, "steps between filter passes",
      [](Params& p) -> int& { return p.density_filter.interval; }));
  s.push_back(choice<ContinuityForm>("continuity", B, P, enum_names<ContinuityForm>(), ContinuityForm::Standard,
      "continuity: 5.33 standard | 5.34 multiphase | 5.30 summation",
      [](Params& p) -> ContinuityForm& { return p.continuity; }));
  s.push_back(choice<bool>("kernel_correction", B, 0, {{false, "none"}, {true, "gradient"}}, false,
      "kernel gradient correction (Bonet & Lok)", [](Params& p) -> bool& { return p.kernel_gradient_correction; }));
  s.push_back(map("shifting", B, "particle shifting (5.66-5.70); in a case, the map switches it on", true));
  s.push_back(boolean("shifting.enabled", P, false, "shifting on", [](Params& p) -> bool& { return p.shifting.enabled; }));
  s.push_back(real("shifting.coefficient", B, 0, "-", closed(1, 6), 2.0, "shifting coefficient A of 5.67",
      [](Params& p) -> double& { return p.shifting.coefficient; }));
  s.push_back(real("shifting.low_velocity_floor", B, 0, "h^2", closed(0.001, 0.5), 0.01,
      "D0 / h^2, the floor of D (6.7; 0.001 is the thesis's Dmin)",
      [](Params& p) -> double& { return p.shifting.low_velocity_floor; }));
  s.push_back(boolean("shifting.taylor_correction", B, true, "correct v and rho to first order after the shift",
      [](Params& p) -> bool& { return p.shifting.taylor_correction; }));
  s.push_back(choice<bool>("shifting.concentration_gradient", B, 0, {{false, "difference"}, {true, "sum"}}, false,
      "grad C: 5.69 difference (Mokos) | sum (Lind et al.)", [](Params& p) -> bool& { return p.shifting.gradient_sum; }));
  s.push_back(real("shifting.surface_alpha", B, 0, "-", closed(0, 1), 0.1, "alpha_n of 5.70, the normal share kept at a surface",
      [](Params& p) -> double& { return p.shifting.surface_alpha; }));
  s.push_back(real("shifting.max_shift", B, 0, "h", SchemaBounds{0, 1, true, false}, 0.2,
      "the largest shift in one step, as a fraction of h", [](Params& p) -> double& { return p.shifting.max_shift; }));
  s.push_back(structured("insertion", B, 0, "-", "gas insertion (6.6): a map, or a list of them, one per fed phase"));
  s.push_back(structured("insertion[].phase", B, B, "-", "the fed gas phase"));
  s.push_back(structured("insertion[].mass_rate", B, 0, "kg/s", "gas mass rate (kg/(m s) in 2-D); or total_mass"));
  s.push_back(structured("insertion[].total_mass", C, 0, "kg", "gas mass over start-end; or mass_rate"));
  s.push_back(structured("insertion[].start", B, 0, "s", "first insertion time (default 0)"));
  s.push_back(structured("insertion[].end", B, 0, "s", "last insertion time"));
  s.push_back(structured("insertion[].interval", B, 0, "s", "time between insertion events (default 0.001)"));
  s.push_back(structured("insertion[].mode", B, 0, "-", "centre (6.6, default) | interface"));
  s.push_back(structured("insertion[].min_distance", B, 0, "dx", "distance kept from every particle, (0, 1] (default 0.5)"));
  s.push_back(structured("insertion[].spread", B, 0, "R", "centre mode: sampling ball radius / bubble radius, (0, 1] (default 0.5)"));
  s.push_back(real("xsph_epsilon", B, 0, "-", closed(0, 1), 0.0, "XSPH epsilon (0: off)",
      [](Params& p) -> double& { return p.xsph_epsilon; }));
  s.push_back(integer<std::uint64_t>("seed", B, 0, "-", kNonNegative, 1, "random seed (gas insertion)",
      [](Params& p) -> std::uint64_t& { return p.seed; }));
  s.push_back(map("thermal", B, "heat conduction (Cleary & Monaghan 1999) and thermal boundaries; in a case, the map switches it on"));
  s.push_back(boolean("thermal.enabled", P, false, "thermal run (particles carry a temperature)",
      [](Params& p) -> bool& { return p.thermal.enabled; }));
  s.push_back(real("thermal.initial_temperature", B, 0, "C", SchemaBounds{-273.15, 5000, true, false}, 20.0,
      "temperature of every particle at t = 0", [](Params& p) -> double& { return p.thermal.initial_temperature; }));
  s.push_back(choice<ThermalOptions::Solver>("thermal.solver", B, 0,
      {{ThermalOptions::Solver::Implicit, "implicit"}, {ThermalOptions::Solver::Explicit, "explicit"},
       {ThermalOptions::Solver::QuasiSteady, "quasi_steady"}}, ThermalOptions::Solver::Implicit,
      "conduction: implicit (backward Euler, CG) | explicit (dt <= 0.1 rho c h^2 / k) | quasi_steady (the thesis's profile, 3.4.1)",
      [](Params& p) -> ThermalOptions::Solver& { return p.thermal.solver; }));
  s.push_back(real("thermal.tolerance", B, 0, "-", SchemaBounds{0, 0.01, true, false}, 1e-9,
      "implicit conduction: relative residual of the CG solve", [](Params& p) -> double& { return p.thermal.tolerance; }));
  s.push_back(integer<int>("thermal.max_iterations", B, 0, "-", closed(1, 1e7), 5000,
            "implicit conduction: CG iterations before the run stops (exit 3)", [](Params& p) -> int& { return p.thermal.max_iterations; }));
  s.push_back(real("thermal.max_temperature_step", B, 0, "K", SchemaBounds{0, 1e4, true, true}, 10.0,
      "implicit conduction: the largest temperature change of a fluid particle in one step; the next step is shortened to keep to it", [](Params& p) -> double& { return p.thermal.max_temperature_step; }));
  s.push_back(integer<int>("thermal.rate_interval", B, 0, "steps", closed(1, 1000), 10,
      "explicit conduction: its rates are held over at most this many steps, N dt <= 0.1 rho c h^2 / k (1: every step)", [](Params& p) -> int& { return p.thermal.rate_interval; }));
  for (const std::string history : {"thermal.walls", "thermal.surface.gas", "thermal.quasi_steady.top"}) {
    if (history == "thermal.walls") {
      s.push_back(structured(history, B, 0, "-", "walls held at a temperature history, or a list of them each with faces (unnamed walls: adiabatic; none: all adiabatic)"));
      s.push_back(structured(history + ".faces", B, 0, "-", "list entries: the walls it holds, of x-, x+, y-, y+, z-, z+ (container faces) and plates"));
    }
    if (history == "thermal.surface.gas") {
      s.push_back(structured("thermal.surface", B, 0, "-", "free-surface particles exchange heat with a gas: {h_c, emissivity, gas}"));
      s.push_back(structured("thermal.surface.h_c", B, 0, "W/(m^2 K)", "convective coefficient (>= 0)"));
      s.push_back(structured("thermal.surface.emissivity", B, 0, "-", "resultant emissivity, [0, 1]"));
      s.push_back(structured(history, B, 0, "-", "the gas temperature history"));
    }
    if (history == "thermal.quasi_steady.top") {
      s.push_back(structured("thermal.quasi_steady", B, 0, "-", "{profile, top, bottom}: used with thermal.solver quasi_steady; the bottom follows thermal.walls unless given"));
      s.push_back(structured("thermal.quasi_steady.profile", B, 0, "-", "linear (xi) | realistic (xi^2) | lower (xi^4), Fig. 3.7"));
            s.push_back(structured(history, B, 0, "-", "the layer's top (fire-side) temperature history"));
      s.push_back(structured("thermal.quasi_steady.bottom", B, 0, "-", "the bottom's history (default: the first thermal.walls entry's)"));
      for (const char* key : {"type", "value", "start", "rate", "curve", "hold_last"})
        s.push_back(structured(std::string("thermal.quasi_steady.bottom.") + key, B, 0, "-", "as in thermal.walls"));
    }
    s.push_back(structured(history + ".type", B, 0, "-", "constant | rate | fire"));
    s.push_back(structured(history + ".value", B, 0, "C", "type constant: the temperature"));
    s.push_back(structured(history + ".start", B, 0, "C", "type rate: the temperature at t = 0"));
    s.push_back(structured(history + ".rate", B, 0, "C/min", "type rate: the heating rate"));
    s.push_back(structured(history + ".curve", B, 0, "-", "type fire: iso834 | hydrocarbon | smouldering | slow | fast | a CSV (header time_s or time_min, temperature_C or temperature_K)"));
    s.push_back(structured(history + ".hold_last", B, 0, "-", "type fire, a CSV: hold its last temperature after it ends (else time.end must lie within it)"));
  }
  s.push_back(map("implicit_viscosity", B, "laminar viscosity by backward Euler and conjugate gradients (melts); in a case, the map switches it on", true));
  s.push_back(boolean("implicit_viscosity.enabled", P, false, "implicit viscous step on",
      [](Params& p) -> bool& { return p.implicit_viscosity.enabled; }));
  s.push_back(real("implicit_viscosity.tolerance", B, 0, "-", SchemaBounds{0, 0.01, true, false}, 1e-8,
      "relative residual of each velocity component's CG solve", [](Params& p) -> double& { return p.implicit_viscosity.tolerance; }));
  s.push_back(integer<int>("implicit_viscosity.max_iterations", B, 0, "-", closed(1, 1e7), 5000,
      "CG iterations before the run stops (exit 3)", [](Params& p) -> int& { return p.implicit_viscosity.max_iterations; }));
  s.push_back(choice<bool>("implicit_viscosity.preconditioner", B, 0, {{false, "jacobi"}, {true, "aggregation"}}, false,
      "CG's preconditioner: two-level smoothed aggregation (a few times fewer iterations in a creeping melt) or Jacobi",
      [](Params& p) -> bool& { return p.implicit_viscosity.aggregation; }));
  s.push_back(boolean("implicit_viscosity.renormalised", B, true,
      "the laminar operator's lattice renormalisation (SPHysics's form is 3.7 % weak at h = 1.3 dx); false: exactly the explicit operator",
      [](Params& p) -> bool& { return p.implicit_viscosity.renormalised; }));
  s.push_back(map("bubble_gas", B, "the bubble-pressure model (coatings): each void in the melt a bubble at p = m R T / (M V), fed by the melt's TGA conversion; in a case, the map switches it on", true));
  s.push_back(boolean("bubble_gas.enabled", P, false, "bubble-pressure model on",
      [](Params& p) -> bool& { return p.bubble_gas.enabled; }));
  s.push_back(real("bubble_gas.molar_mass", B, 0, "kg/mol", SchemaBounds{0, 1, true, false}, 0.030,
      "molar mass of the released gas", [](Params& p) -> double& { return p.bubble_gas.molar_mass; }));
  s.push_back(real("bubble_gas.ambient_pressure", B, 0, "Pa", SchemaBounds{0, 1e8, true, false}, 101325.0,
      "the atmosphere's pressure, the melt's zero gauge", [](Params& p) -> double& { return p.bubble_gas.ambient_pressure; }));
  s.push_back(real("bubble_gas.initial_pressure", B, 0, "Pa", SchemaBounds{0, 1e9, false, false}, 0.0,
      "the nuclei's absolute gas pressure at t = 0 (0: ambient plus Laplace)", [](Params& p) -> double& { return p.bubble_gas.initial_pressure; }));
  s.push_back(structured("bubble_gas.tga_table", B, 0, "-", "CSV temperature_C,fraction_converted (data:tga_conversion.csv, intusph-analytic's): the melt's conversion to gas; none: closed bubbles"));
  s.push_back(real("bubble_gas.gas_retained", B, 0, "-", closed(0, 1), 1.0,
      "fraction of the converted mass the bubbles keep", [](Params& p) -> double& { return p.bubble_gas.gas_retained; }));
  s.push_back(real("bubble_gas.sigma", B, 0, "N/m", closed(0, 10), 0.0,
      "surface tension of the bubble's interface, as its Laplace pressure (D-1) sigma / R_eq", [](Params& p) -> double& { return p.bubble_gas.sigma; }));
  s.push_back(real("bubble_gas.grid", B, 0, "dx", closed(0.1, 1), 0.5,
      "census node spacing (the voids are found on this grid)", [](Params& p) -> double& { return p.bubble_gas.grid; }));
  s.push_back(real("bubble_gas.min_volume", B, 0, "dx^D", closed(0, 100), 1.0,
      "smallest void counted as a bubble", [](Params& p) -> double& { return p.bubble_gas.min_volume; }));
  s.push_back(real("bubble_gas.volume_step", B, 0, "-", SchemaBounds{0, 1, true, false}, 0.05,
      "largest relative change of a bubble's volume in one step (the next step is shortened to keep to it)", [](Params& p) -> double& { return p.bubble_gas.volume_step; }));
  s.push_back(choice<bool>("bubble_gas.ghosts", B, 0, {{true, "partial"}, {false, "nodes"}}, true,
      "the ghosts that carry a void's pressure: partial (density 1 - C on void and interface nodes) | nodes (whole void nodes)",
      [](Params& p) -> bool& { return p.bubble_gas.partial_ghosts; }));
  s.push_back(real("bubble_gas.background_factor", B, 0, "-", closed(0, 10), 0.0,
      "> 0: the melt's EoS background pressure follows this times the largest bubble gauge pressure (never lowered), so that the melt's tension round the bubbles stays within it; 0: fixed",
      [](Params& p) -> double& { return p.bubble_gas.background_factor; }));
  s.push_back(real("bubble_gas.film_rupture", B, 0, "dx", closed(0, 10), 0.0,
      "> 0: a melt film thinner than this many spacings has ruptured: the voids either side are one bubble (coalescence), or the bubble under it joins the atmosphere (burst, its gas vented); 0: films never rupture",
      [](Params& p) -> double& { return p.bubble_gas.film_rupture; }));
  s.push_back(structured("coating", C, 0, "-", "a melt layer with nucleation sites on the z- wall: {dft, phase, nucleation: {density, radius, placement, seed}}"));
  s.push_back(structured("coating.dft", C, 0, "m", "dry film thickness: the layer's height above the substrate (at least 4 spacings)"));
  s.push_back(structured("coating.phase", C, 0, "-", "the melt's phase"));
  s.push_back(structured("coating.nucleation", C, 0, "-", "{density, radius, placement, seed}"));
  s.push_back(structured("coating.nucleation.density", C, 0, "1/m^D", "nucleation sites per m^3 (per m^2 in 2-D)"));
  s.push_back(structured("coating.nucleation.radius", C, 0, "m", "nucleus radius R0 (at least 1.5 spacings)"));
  s.push_back(structured("coating.nucleation.placement", C, 0, "-", "lattice (default) | random"));
  s.push_back(structured("coating.nucleation.seed", C, 0, "-", "random placement's seed (default 1)"));
  s.push_back(structured("fluid", C, 0, "-", "list of fluid regions, filled in order (a later region replaces an earlier one); required unless a coating gives the layer"));
  s.push_back(structured("fluid[].phase", C, C, "-", "the region's phase, or void: left empty (a bubble of bubble_gas)"));
  s.push_back(structured("fluid[].box", C, 0, "m", "{min: point, max: point}"));
  s.push_back(structured("fluid[].sphere", C, 0, "m", "{centre: point, radius}"));
    s.push_back(structured("fluid[].circle", C, 0, "m", "{centre: point, radius} (2-D)"));
  s.push_back(structured("fluid[].ellipse", C, 0, "m", "{centre: point, semi_axes: [a_x, a_z]} (2-D; a deformed drop)"));
  s.push_back(structured("fluid[].ellipsoid", C, 0, "m", "{centre: point, semi_axes: [a_x, a_y, a_z]} (3-D)"));
  s.push_back(structured("fluid[].hydrostatic_surface", C, 0, "m", "free-surface height: hydrostatic initial density"));
  s.push_back(structured("walls", C, 0, "-", "boundary particles"));
  s.push_back(structured("walls.container", C, 0, "-", "box faces with walls, e.g. [x-, x+, z-]"));
  s.push_back(structured("walls.plates", C, 0, "-", "list of {normal: axis, from, to, hole: {centre, radius}}"));
  s.push_back(structured("walls.depth", C, 0, "dx", "container walls' depth in spacings, two staggered layers each; above 1 also the face's sites (default 1, SPHysics; walls held at a temperature: 2h/dx)"));
  s.push_back(structured("initial_velocity", C, 0, "-", "{type: taylor_green, amplitude (m/s)}"));
  s.push_back(structured("particles", P, P, "-", "{file, total, fluid, fixed_boundary, moving_boundary}"));
  s.push_back(structured("sphysics", P, 0, "-", "SPHysics INDAT values without a native meaning (--format sphysics)"));
  // clang-format on
  return s;
}

} // namespace

const std::vector<SchemaKey>& parameter_schema() {
  static const std::vector<SchemaKey> schema = build_schema();
  return schema;
}

} // namespace intusph
