#include "params.hpp"

#include "error.hpp"
#include "yaml_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace intusph {

namespace {

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}
template <class E> struct EnumNames;
template <> struct EnumNames<KernelType> {
  static inline const std::vector<std::pair<KernelType, std::string>> items = {
      {KernelType::Gaussian, "gaussian"},
      {KernelType::Quadratic, "quadratic"},
      {KernelType::CubicSpline, "cubic"},
      {KernelType::Wendland, "wendland"}};
};
template <> struct EnumNames<TimeScheme> {
  static inline const std::vector<std::pair<TimeScheme, std::string>> items = {
      {TimeScheme::PredictorCorrector, "predictor_corrector"},
      {TimeScheme::Symplectic, "symplectic"}};
};
template <> struct EnumNames<EosType> {
  static inline const std::vector<std::pair<EosType, std::string>> items = {
      {EosType::Tait, "tait"}, {EosType::Morris, "morris"}, {EosType::IdealGas, "ideal_gas"}};
};
template <> struct EnumNames<ViscosityModel> {
  static inline const std::vector<std::pair<ViscosityModel, std::string>> items = {
      {ViscosityModel::Artificial, "artificial"}, {ViscosityModel::Laminar, "laminar"}};
};
template <> struct EnumNames<DensityFilterType> {
  static inline const std::vector<std::pair<DensityFilterType, std::string>> items = {
      {DensityFilterType::None, "none"},
      {DensityFilterType::Shepard, "shepard"},
      {DensityFilterType::Mls, "mls"}};
};
template <> struct EnumNames<ContinuityForm> {
  static inline const std::vector<std::pair<ContinuityForm, std::string>> items = {
      {ContinuityForm::Standard, "standard"},
      {ContinuityForm::Multiphase, "multiphase"},
      {ContinuityForm::Summation, "summation"}};
};
template <> struct EnumNames<LatticeType> {
  static inline const std::vector<std::pair<LatticeType, std::string>> items = {
      {LatticeType::SimpleCubic, "sc"}, {LatticeType::BodyCentredCubic, "bcc"}};
};

template <class E> std::string name_of(E value) {
  for (const auto& [v, n] : EnumNames<E>::items)
    if (v == value) return n;
  return "?";
}

template <class E> std::vector<std::string> names_of() {
  std::vector<std::string> out;
  for (const auto& item : EnumNames<E>::items)
    out.push_back(item.second);
  return out;
}

template <class E> E parse_enum(const YamlValue& value) {
  const std::string text = value.as_choice(names_of<E>());
  for (const auto& [v, n] : EnumNames<E>::items)
    if (n == text) return v;
  return EnumNames<E>::items.front().first;
}

YAML::Emitter& emit_vector(YAML::Emitter& out, const std::array<double, 3>& v, int dimension) {
  out << YAML::Flow << YAML::BeginSeq;
  if (dimension == 2)
    out << v[0] << v[2];
  else
    out << v[0] << v[1] << v[2];
  return out << YAML::EndSeq;
}

std::array<double, 3> read_vector(const YamlValue& value, int dimension) {
  const auto values = value.as_doubles(static_cast<std::size_t>(dimension));
  if (dimension == 2) return {values[0], 0.0, values[1]};
  return {values[0], values[1], values[2]};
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

int Params::phase_id(const std::string& name) const {
  for (std::size_t i = 0; i < phases.size(); ++i)
    if (phases[i].name == name) return static_cast<int>(i);
  return -1;
}

void write_params(const Params& prm, const std::string& file) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::Comment("intusph run parameters (the SPHysics INDAT analogue), written by "
                       "intusph-gen; every value is explicit");
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << "intusph-params-1";
  out << YAML::Key << "case" << YAML::Value << prm.case_name;
  out << YAML::Key << "dimension" << YAML::Value << prm.dimension;
  out << YAML::Key << "kernel" << YAML::Value << to_string(prm.kernel);
  out << YAML::Key << "smoothing_length" << YAML::Value << prm.h;
  out << YAML::Key << "h_coefficient" << YAML::Value << prm.h_coefficient;
  out << YAML::Key << "spacing" << YAML::Value << prm.spacing;
  out << YAML::Key << "lattice" << YAML::Value << to_string(prm.lattice);
  out << YAML::Key << "cell_size" << YAML::Value << prm.cell_size;
  out << YAML::Key << "domain" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "min" << YAML::Value;
  emit_vector(out, prm.domain_min, prm.dimension);
  out << YAML::Key << "max" << YAML::Value;
  emit_vector(out, prm.domain_max, prm.dimension);
  out << YAML::EndMap;
  out << YAML::Key << "periodic" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  const char* axis_names = "xyz";
  for (int a = 0; a < 3; ++a)
    if (prm.periodic[a]) out << std::string(1, axis_names[a]);
  out << YAML::EndSeq;
  out << YAML::Key << "gravity" << YAML::Value;
  emit_vector(out, prm.gravity, prm.dimension);

  out << YAML::Key << "phases" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < prm.phases.size(); ++i) {
    const Phase& ph = prm.phases[i];
    out << YAML::BeginMap;
    out << YAML::Key << "name" << YAML::Value << ph.name;
    out << YAML::Key << "id" << YAML::Value << i;
    out << YAML::Key << "eos" << YAML::Value << to_string(ph.eos);
    out << YAML::Key << "rho0" << YAML::Value << ph.rho0;
    out << YAML::Key << "sound_speed" << YAML::Value << ph.sound_speed;
    out << YAML::Key << "gamma" << YAML::Value << ph.gamma;
    out << YAML::Key << "B" << YAML::Value << ph.B;
    out << YAML::Key << "background_pressure" << YAML::Value << ph.background_pressure;
    if (ph.reservoir)
      out << YAML::Key << "reservoir_pressure" << YAML::Value << ph.reservoir_pressure;
    out << YAML::Key << "viscosity" << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "model" << YAML::Value << to_string(ph.viscosity_model);
    out << YAML::Key << (ph.viscosity_model == ViscosityModel::Artificial ? "alpha" : "nu")
        << YAML::Value << ph.viscosity;
    out << YAML::EndMap;
    out << YAML::Key << "particle_mass" << YAML::Value << ph.particle_mass;
    out << YAML::Key << "fluid_particles" << YAML::Value << ph.fluid_particles;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;

  out << YAML::Key << "surface_tension" << YAML::Value << YAML::BeginSeq;
  for (const auto& pair : prm.surface_tension) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "phases" << YAML::Value << YAML::Flow << YAML::BeginSeq
        << prm.phases[pair.phase_a].name << prm.phases[pair.phase_b].name << YAML::EndSeq;
    out << YAML::Key << "sigma" << YAML::Value << pair.sigma;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;

  out << YAML::Key << "no_penetration_xi" << YAML::Value << prm.no_penetration_xi;
  out << YAML::Key << "free_surface_threshold" << YAML::Value << prm.free_surface_threshold;
  out << YAML::Key << "breakdown_checks" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "density_min" << YAML::Value << prm.breakdown.density_min << YAML::Key << "density_max"
      << YAML::Value << prm.breakdown.density_max << YAML::Key << "speed" << YAML::Value
      << prm.breakdown.speed << YAML::EndMap;
  out << YAML::Key << "track_bubble" << YAML::Value
      << (prm.bubble_phase >= 0 ? prm.phases[static_cast<std::size_t>(prm.bubble_phase)].name
                                : std::string("none"));
  out << YAML::Key << "surface_tension_model" << YAML::Value
      << (prm.surface_tension_wu ? "wu" : "hu_adams");
  out << YAML::Key << "boundary" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << "dynamic";
  out << YAML::Key << "phase" << YAML::Value
      << (prm.phases.empty() ? std::string("none") : prm.phases[prm.boundary.phase].name);
  out << YAML::Key << "density_update_interval" << YAML::Value
      << prm.boundary.density_update_interval;
  out << YAML::EndMap;

  out << YAML::Key << "time" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "scheme" << YAML::Value << to_string(prm.time.scheme);
  out << YAML::Key << "dt_initial" << YAML::Value << prm.time.dt_initial;
  out << YAML::Key << "variable_dt" << YAML::Value << prm.time.variable_dt;
  out << YAML::Key << "cfl" << YAML::Value << prm.time.cfl;
  out << YAML::Key << "end" << YAML::Value << prm.time.end;
  out << YAML::Key << "output_interval" << YAML::Value << prm.time.output_interval;
  out << YAML::Key << "first_output" << YAML::Value << prm.time.first_output;
  out << YAML::EndMap;

  out << YAML::Key << "density_filter" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "type" << YAML::Value << to_string(prm.density_filter.type);
  out << YAML::Key << "interval" << YAML::Value << prm.density_filter.interval;
  out << YAML::EndMap;
  out << YAML::Key << "continuity" << YAML::Value << to_string(prm.continuity);
  out << YAML::Key << "kernel_correction" << YAML::Value
      << (prm.kernel_gradient_correction ? "gradient" : "none");
  out << YAML::Key << "shifting" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "enabled" << YAML::Value << prm.shifting.enabled;
  out << YAML::Key << "coefficient" << YAML::Value << prm.shifting.coefficient;
  out << YAML::Key << "low_velocity_floor" << YAML::Value << prm.shifting.low_velocity_floor;
  out << YAML::Key << "taylor_correction" << YAML::Value << prm.shifting.taylor_correction;
  out << YAML::Key << "concentration_gradient" << YAML::Value
      << (prm.shifting.gradient_sum ? "sum" : "difference");
  out << YAML::Key << "surface_alpha" << YAML::Value << prm.shifting.surface_alpha;
  out << YAML::EndMap;
  if (!prm.insertions.empty()) write_insertion(out, prm);
  out << YAML::Key << "xsph_epsilon" << YAML::Value << prm.xsph_epsilon;
  out << YAML::Key << "seed" << YAML::Value << prm.seed;

  out << YAML::Key << "particles" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "file" << YAML::Value << prm.particle_file;
  out << YAML::Key << "total" << YAML::Value << prm.total_particles;
  out << YAML::Key << "fluid" << YAML::Value << prm.fluid_particles;
  out << YAML::Key << "fixed_boundary" << YAML::Value << prm.fixed_boundary_particles;
  out << YAML::Key << "moving_boundary" << YAML::Value << prm.moving_boundary_particles;
  out << YAML::EndMap;

  if (prm.sphysics.present) {
    const SphysicsExtras& s = prm.sphysics;
    out << YAML::Key << "sphysics" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "h_swl" << YAML::Value << s.h_swl;
    out << YAML::Key << "coef" << YAML::Value << s.coef;
    out << YAML::Key << "restart" << YAML::Value << s.restart;
    out << YAML::Key << "kernel_correction" << YAML::Value << s.kernel_correction;
    out << YAML::Key << "riemann_solver" << YAML::Value << s.riemann_solver;
    out << YAML::Key << "tvd" << YAML::Value << s.tvd;
    out << YAML::Key << "beta_lim" << YAML::Value << s.beta_lim;
    out << YAML::Key << "vorticity" << YAML::Value << s.vorticity;
    out << YAML::Key << "verlet_interval" << YAML::Value << s.verlet_interval;
    out << YAML::Key << "te0" << YAML::Value << s.te0;
    out << YAML::Key << "detail_interval" << YAML::Value << s.detail_interval;
    out << YAML::Key << "detail_start" << YAML::Value << s.detail_start;
    out << YAML::Key << "detail_end" << YAML::Value << s.detail_end;
    out << YAML::Key << "visc_wall" << YAML::Value << s.visc_wall;
    out << YAML::Key << "boundary_type" << YAML::Value << s.boundary_type;
    out << YAML::EndMap;
  }
  out << YAML::EndMap;

  std::ofstream stream(file);
  if (!stream) throw OutputError(file + ": cannot write");
  stream << out.c_str() << "\n";
  if (!stream) throw OutputError(file + ": write failed");
}

void read_shifting(const YamlMap& m, bool allow_enabled_key, Params::Shifting& shifting) {
  shifting.enabled = allow_enabled_key ? m.get_bool("enabled", false) : true;
  shifting.coefficient = m.get_double("coefficient", 2.0);
  shifting.taylor_correction = m.get_bool("taylor_correction", true);
  shifting.low_velocity_floor = m.get_double("low_velocity_floor", 0.01);
  shifting.gradient_sum =
      m.get_choice("concentration_gradient", {"difference", "sum"}, "difference") == "sum";
  shifting.surface_alpha = m.get_double("surface_alpha", 0.1);
  if (shifting.surface_alpha < 0 || shifting.surface_alpha > 1)
    m.required("surface_alpha").fail("expected alpha_n between 0 and 1 (5.70)");
  if (shifting.low_velocity_floor < 0.001 || shifting.low_velocity_floor > 0.5)
    m.required("low_velocity_floor")
        .fail(
            "expected D0 / h^2 between 0.001 (the thesis's Dmin, 6.7) and 0.5 (Lind et al. 2012)");
  if (shifting.coefficient < 1.0 || shifting.coefficient > 6.0)
    m.required("coefficient")
        .fail("expected a shifting coefficient A between 1 and 6 (thesis 5.67)");
}

const std::vector<std::string> kInsertionKeys = {"phase", "mass_rate",    "total_mass",
                                                 "start", "end",          "interval",
                                                 "mode",  "min_distance", "spread"};

namespace {
void read_insertion(const YamlMap& m, const Params& prm, Params::Insertion& ins) {
  const YamlValue phase = m.required("phase");
  ins.phase = prm.phase_id(phase.as_string());
  if (ins.phase < 0) phase.fail("unknown phase '" + phase.as_string() + "' for gas insertion");
  ins.start = m.get_double("start", 0.0);
  if (m.has("mass_rate") == m.has("total_mass"))
    m.self().fail("expected exactly one of mass_rate (kg/s) and total_mass (kg, over start-end)");
  if (m.has("total_mass")) {
    ins.end = m.required("end").as_double();
    if (!(ins.end > ins.start)) m.required("end").fail("expected end > start");
    ins.mass_rate = m.required("total_mass").as_positive() / (ins.end - ins.start);
  } else {
    ins.mass_rate = m.required("mass_rate").as_positive();
    ins.end = m.get_double("end", 1e300);
    if (!(ins.end > ins.start)) m.required("end").fail("expected end > start");
  }
  ins.interval = m.get_double("interval", 1e-3);
  if (!(ins.interval > 0))
    m.required("interval").fail("expected a positive insertion interval (s)");
  if (ins.interval < prm.time.dt_initial)
    m.required("interval")
        .fail("an insertion interval of " + std::to_string(ins.interval) +
              " s is shorter than the time step (time.dt_initial " +
              std::to_string(prm.time.dt_initial) + " s)");
  ins.at_interface = m.get_choice("mode", {"centre", "interface"}, "centre") == "interface";
  ins.min_distance = m.get_double("min_distance", 0.5);
  if (!(ins.min_distance > 0) || ins.min_distance > 1.0)
    m.required("min_distance").fail("expected a minimum distance between 0 and 1 (fraction of dx)");
  ins.spread = m.get_double("spread", 0.5);
  if (!(ins.spread > 0) || ins.spread > 1.0)
    m.required("spread").fail(
        "expected a sampling radius between 0 and 1 (fraction of the bubble radius)");
}

} // namespace

void read_insertions(const YamlValue& value, Params& prm) {
  std::vector<YamlValue> entries =
      value.is_list() ? value.as_list() : std::vector<YamlValue>{value};
  for (const auto& entry : entries) {
    Params::Insertion ins;
    read_insertion(entry.as_map(kInsertionKeys), prm, ins);
    for (const auto& other : prm.insertions)
      if (other.phase == ins.phase) entry.fail("a second insertion into the same phase");
    prm.insertions.push_back(ins);
  }
}

void write_insertion(YAML::Emitter& out, const Params& prm) {
  out << YAML::Key << "insertion" << YAML::Value << YAML::BeginSeq;
  for (const auto& ins : prm.insertions) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "phase" << YAML::Value
        << prm.phases[static_cast<std::size_t>(ins.phase)].name;
    out << YAML::Key << "mass_rate" << YAML::Value << ins.mass_rate;
    out << YAML::Key << "start" << YAML::Value << ins.start;
    out << YAML::Key << "end" << YAML::Value << ins.end;
    out << YAML::Key << "interval" << YAML::Value << ins.interval;
    out << YAML::Key << "mode" << YAML::Value << (ins.at_interface ? "interface" : "centre");
    out << YAML::Key << "min_distance" << YAML::Value << ins.min_distance;
    out << YAML::Key << "spread" << YAML::Value << ins.spread;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

void read_breakdown_checks(const YamlValue& value, Params::BreakdownChecks& checks) {
  const YamlMap m = value.as_map({"density_min", "density_max", "speed"});
  if (auto v = m.optional("density_min")) {
    checks.density_min = v->as_positive();
    if (checks.density_min >= 1.0) v->fail("expected a fraction of rho0 below 1");
  }
  if (auto v = m.optional("density_max")) {
    checks.density_max = v->as_positive();
    if (checks.density_max <= 1.0) v->fail("expected a multiple of rho0 above 1");
  }
  if (auto v = m.optional("speed")) checks.speed = v->as_positive();
}

Params read_params(const std::string& file) {
  const YamlValue root = load_yaml_file(file);
  const YamlMap top = root.as_map({"format",
                                   "case",
                                   "dimension",
                                   "kernel",
                                   "smoothing_length",
                                   "h_coefficient",
                                   "spacing",
                                   "lattice",
                                   "cell_size",
                                   "domain",
                                   "periodic",
                                   "gravity",
                                   "phases",
                                   "surface_tension",
                                   "surface_tension_model",
                                   "no_penetration_xi",
                                   "track_bubble",
                                   "free_surface_threshold",
                                   "breakdown_checks",
                                   "boundary",
                                   "time",
                                   "density_filter",
                                   "continuity",
                                   "kernel_correction",
                                   "shifting",
                                   "insertion",
                                   "xsph_epsilon",
                                   "seed",
                                   "particles",
                                   "sphysics"});
  Params prm;
  const std::string format = top.required("format").as_string();
  if (format != "intusph-params-1")
    top.required("format").fail("expected 'intusph-params-1', got '" + format + "'");
  prm.case_name = top.get_string("case", "unnamed");
  {
    const YamlValue dim = top.required("dimension");
    prm.dimension = static_cast<int>(dim.as_int());
    if (prm.dimension != 2 && prm.dimension != 3) dim.fail("expected 2 or 3");
  }
  prm.kernel = parse_enum<KernelType>(top.required("kernel"));
  prm.h = top.required("smoothing_length").as_positive();
  prm.h_coefficient = top.get_double("h_coefficient", 0.0);
  prm.spacing = top.required("spacing").as_positive();
  // h is derived from the spacing (h_coefficient dx, or SPHysics's coefficient times the
  // lattice diagonal); a ratio far outside that is an edited or corrupt file, and would give
  // one cell holding every particle or no neighbours at all.
  if (!(prm.h >= 0.5 * prm.spacing && prm.h <= 5.0 * prm.spacing))
    top.required("smoothing_length")
        .fail("expected between 0.5 and 5 times the spacing (" + format_number(prm.spacing) +
              " m), got " + format_number(prm.h) + " m");
  prm.lattice = parse_enum<LatticeType>(top.required("lattice"));
  prm.cell_size = top.required("cell_size").as_positive();
  {
    const YamlMap domain = top.required("domain").as_map({"min", "max"});
    prm.domain_min = read_vector(domain.required("min"), prm.dimension);
    prm.domain_max = read_vector(domain.required("max"), prm.dimension);
  }
  for (const auto& axis : top.required("periodic").as_list()) {
    const std::string name =
        axis.as_choice(prm.dimension == 2 ? std::vector<std::string>{"x", "z"}
                                          : std::vector<std::string>{"x", "y", "z"});
    prm.periodic[name == "x" ? 0 : name == "y" ? 1 : 2] = true;
  }
  prm.gravity = read_vector(top.required("gravity"), prm.dimension);

  for (const auto& item : top.required("phases").as_list()) {
    const YamlMap m = item.as_map({"name", "id", "eos", "rho0", "sound_speed", "gamma", "B",
                                   "background_pressure", "reservoir_pressure", "viscosity",
                                   "particle_mass", "fluid_particles"});
    Phase ph;
    ph.name = m.required("name").as_string();
    const YamlValue id = m.required("id");
    if (id.as_int() != static_cast<long long>(prm.phases.size()))
      id.fail("expected phase ids 0, 1, ... in order, got " + id.node().Scalar());
    ph.eos = parse_enum<EosType>(m.required("eos"));
    ph.rho0 = m.required("rho0").as_positive();
    ph.sound_speed = m.required("sound_speed").as_positive();
    ph.gamma = m.required("gamma").as_positive();
    ph.B = m.required("B").as_non_negative();
    ph.background_pressure = m.required("background_pressure").as_double();
    if (auto reservoir = m.optional("reservoir_pressure")) {
      ph.reservoir = true;
      ph.reservoir_pressure = reservoir->as_double();
    }
    const YamlMap visc = m.required("viscosity").as_map({"model", "alpha", "nu"});
    ph.viscosity_model = parse_enum<ViscosityModel>(visc.required("model"));
    ph.viscosity = visc.required(ph.viscosity_model == ViscosityModel::Artificial ? "alpha" : "nu")
                       .as_non_negative();
    ph.particle_mass = m.required("particle_mass").as_positive();
    ph.fluid_particles = static_cast<std::size_t>(m.required("fluid_particles").as_int());
    prm.phases.push_back(ph);
  }
  if (prm.phases.empty()) top.required("phases").fail("expected at least one phase");

  for (const auto& item : top.required("surface_tension").as_list()) {
    const YamlMap m = item.as_map({"phases", "sigma"});
    const auto names = m.required("phases").as_list();
    if (names.size() != 2) m.required("phases").fail("expected two phase names");
    SurfaceTensionPair pair;
    pair.phase_a = prm.phase_id(names[0].as_string());
    pair.phase_b = prm.phase_id(names[1].as_string());
    if (pair.phase_a < 0) names[0].fail("unknown phase '" + names[0].as_string() + "'");
    if (pair.phase_b < 0) names[1].fail("unknown phase '" + names[1].as_string() + "'");
    pair.sigma = m.required("sigma").as_non_negative();
    prm.surface_tension.push_back(pair);
  }

  prm.no_penetration_xi = top.get_double("no_penetration_xi", 0.0);
  prm.free_surface_threshold = top.get_double("free_surface_threshold", 0.0);
  if (auto checks = top.optional("breakdown_checks")) read_breakdown_checks(*checks, prm.breakdown);
  if (auto tb = top.optional("track_bubble")) {
    const std::string name = tb->as_string();
    if (name != "none") {
      prm.bubble_phase = prm.phase_id(name);
      if (prm.bubble_phase < 0) tb->fail("unknown phase '" + name + "'");
    }
  }
  prm.surface_tension_wu =
      top.get_choice("surface_tension_model", {"hu_adams", "wu"}, "hu_adams") == "wu";
  {
    const YamlMap b = top.required("boundary").as_map({"type", "phase", "density_update_interval"});
    b.required("type").as_choice({"dynamic"});
    const YamlValue phase = b.required("phase");
    prm.boundary.phase = prm.phase_id(phase.as_string());
    if (prm.boundary.phase < 0) phase.fail("unknown phase '" + phase.as_string() + "'");
    prm.boundary.density_update_interval =
        static_cast<int>(b.get_int("density_update_interval", 1));
  }
  {
    const YamlMap t = top.required("time").as_map(
        {"scheme", "dt_initial", "variable_dt", "cfl", "end", "output_interval", "first_output"});
    prm.time.scheme = parse_enum<TimeScheme>(t.required("scheme"));
    prm.time.dt_initial = t.required("dt_initial").as_positive();
    prm.time.variable_dt = t.required("variable_dt").as_bool();
    prm.time.cfl = t.required("cfl").as_positive();
    if (prm.time.cfl > 1.0) t.required("cfl").fail("expected a CFL number in (0, 1]");
    prm.time.end = t.required("end").as_positive();
    prm.time.output_interval = t.required("output_interval").as_positive();
    prm.time.first_output = t.get_double("first_output", 0.0);
  }
  {
    const YamlMap f = top.required("density_filter").as_map({"type", "interval"});
    prm.density_filter.type = parse_enum<DensityFilterType>(f.required("type"));
    prm.density_filter.interval = static_cast<int>(f.get_int("interval", 0));
  }
  prm.continuity = parse_enum<ContinuityForm>(top.required("continuity"));
  prm.kernel_gradient_correction =
      top.get_choice("kernel_correction", {"none", "gradient"}, "none") == "gradient";
  if (auto sh = top.optional("shifting"))
    read_shifting(sh->as_map({"enabled", "coefficient", "low_velocity_floor", "taylor_correction",
                              "concentration_gradient", "surface_alpha"}),
                  true, prm.shifting);
  if (auto ins = top.optional("insertion")) read_insertions(*ins, prm);
  prm.xsph_epsilon = top.get_double("xsph_epsilon", 0.0);
  prm.seed = static_cast<std::uint64_t>(top.get_int("seed", 1));
  {
    const YamlMap p = top.required("particles")
                          .as_map({"file", "total", "fluid", "fixed_boundary", "moving_boundary"});
    prm.particle_file = p.required("file").as_string();
    prm.total_particles = static_cast<std::size_t>(p.required("total").as_int());
    prm.fluid_particles = static_cast<std::size_t>(p.required("fluid").as_int());
    prm.fixed_boundary_particles = static_cast<std::size_t>(p.required("fixed_boundary").as_int());
    prm.moving_boundary_particles = static_cast<std::size_t>(p.get_int("moving_boundary", 0));
  }
  if (auto s = top.optional("sphysics")) {
    const YamlMap m =
        s->as_map({"h_swl", "coef", "restart", "kernel_correction", "riemann_solver", "tvd",
                   "beta_lim", "vorticity", "verlet_interval", "te0", "detail_interval",
                   "detail_start", "detail_end", "visc_wall", "boundary_type"});
    SphysicsExtras& x = prm.sphysics;
    x.present = true;
    x.h_swl = m.get_double("h_swl", 0);
    x.coef = m.get_double("coef", 0);
    x.restart = static_cast<int>(m.get_int("restart", 0));
    x.kernel_correction = static_cast<int>(m.get_int("kernel_correction", 0));
    x.riemann_solver = static_cast<int>(m.get_int("riemann_solver", 0));
    x.tvd = static_cast<int>(m.get_int("tvd", 0));
    x.beta_lim = m.get_double("beta_lim", 0);
    x.vorticity = static_cast<int>(m.get_int("vorticity", 0));
    x.verlet_interval = static_cast<int>(m.get_int("verlet_interval", 0));
    x.te0 = m.get_double("te0", 0);
    x.detail_interval = m.get_double("detail_interval", 0);
    x.detail_start = m.get_double("detail_start", 0);
    x.detail_end = m.get_double("detail_end", 0);
    x.visc_wall = m.get_double("visc_wall", 0);
    x.boundary_type = static_cast<int>(m.get_int("boundary_type", 2));
  }
  return prm;
}

} // namespace intusph
