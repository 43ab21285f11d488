#include "sph/io/params.hpp"

#include "sph/io/error.hpp"
#include "sph/io/parameter_schema.hpp"
#include "sph/io/yaml_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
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

TemperatureHistorySpec read_temperature_history(const YamlValue& value, const PathOf& path_of) {
  const YamlMap m = value.as_map({"type", "value", "start", "rate", "curve", "hold_last"});
  TemperatureHistorySpec h;
  const std::string type = m.required("type").as_choice({"constant", "rate", "fire"});
  const auto refuse = [&](const char* key, const char* belongs) {
    if (m.has(key)) m.required(key).fail(std::string("'") + key + "' belongs to type " + belongs);
  };
  const auto temperature = [&](const char* key) {
    const double t = m.required(key).as_double();
    if (!(t > -273.15 && t < 5000.0))
      m.required(key).fail("expected a temperature in (-273.15, 5000) C");
    return t;
  };
  if (type == "constant") {
    h.type = TemperatureHistorySpec::Type::Constant;
    h.value = temperature("value");
    refuse("start", "rate"), refuse("rate", "rate"), refuse("curve", "fire");
    refuse("hold_last", "fire");
  } else if (type == "rate") {
    h.type = TemperatureHistorySpec::Type::Rate;
    h.value = temperature("start");
    h.rate = m.required("rate").as_double();
    if (!(std::fabs(h.rate) <= 1e8))
      m.required("rate").fail("expected a heating rate within +-1e8 C/min");
    refuse("value", "constant"), refuse("curve", "fire"), refuse("hold_last", "fire");
  } else {
    h.type = TemperatureHistorySpec::Type::Fire;
    const YamlValue curve = m.required("curve");
    const std::string name = curve.as_string();
    if (name == "iso834" || name == "hydrocarbon" || name == "smouldering" || name == "slow" ||
        name == "fast")
      h.curve = name;
    else if (name.find('.') != std::string::npos || name.find('/') != std::string::npos)
      h.curve = path_of(curve);
    else
      curve.fail("unknown fire curve '" + name +
                 "' (expected iso834, hydrocarbon, smouldering, slow, fast or a CSV file)");
    refuse("value", "constant"), refuse("start", "rate"), refuse("rate", "rate");
    h.hold_last = m.has("hold_last") && m.required("hold_last").as_bool();
  }
  return h;
}

void read_thermal_structure(const YamlMap& thermal, Params& prm, const PathOf& path_of) {
  ThermalOptions& t = prm.thermal;
  if (auto walls = thermal.optional("walls")) {
    // A history for every wall, or a list of them, each naming its faces.
    const std::vector<YamlValue> entries =
        walls->is_list() ? walls->as_list() : std::vector<YamlValue>{*walls};
    for (const auto& entry : entries) {
      WallTemperature w;
      if (walls->is_list()) {
        if (!entry.is_map()) entry.fail("expected a map {faces, type, ...}");
        YAML::Node history = YAML::Clone(entry.node());
        const YamlMap m =
            entry.as_map({"faces", "type", "value", "start", "rate", "curve", "hold_last"});
        w.faces = 0;
        for (const auto& face : m.required("faces").as_list()) {
          const std::string f = face.as_choice({"x-", "x+", "y-", "y+", "z-", "z+", "plates"});
          w.faces |= f == "plates" ? kPlateWalls
                                   : kWallFace(f[0] == 'x'   ? 0
                                               : f[0] == 'y' ? 1
                                                             : 2,
                                               f[1] == '+');
        }
        history.remove("faces");
        w.history =
            read_temperature_history(YamlValue(history, entry.file(), entry.path()), path_of);
      } else {
        w.history = read_temperature_history(entry, path_of);
      }
      t.walls.push_back(w);
    }
    if (t.walls.empty()) walls->fail("expected a temperature history, or a list of them");
  }
  if (auto surface = thermal.optional("surface")) {
    const YamlMap m = surface->as_map({"h_c", "emissivity", "gas"});
    t.surface.enabled = true;
    t.surface.h_c = m.get_double("h_c", 0.0);
    if (!(t.surface.h_c >= 0 && t.surface.h_c < 1e6))
      m.required("h_c").fail("expected a convective coefficient in [0, 1e6) W/(m^2 K)");
    t.surface.emissivity = m.get_double("emissivity", 0.0);
    if (!(t.surface.emissivity >= 0 && t.surface.emissivity <= 1))
      m.required("emissivity").fail("expected an emissivity in [0, 1]");
    t.surface.gas = read_temperature_history(m.required("gas"), path_of);
  }
  if (auto qs = thermal.optional("quasi_steady")) {
    const YamlMap m = qs->as_map({"profile", "top", "bottom"});
    const std::string profile = m.get_choice("profile", {"linear", "realistic", "lower"}, "linear");
    t.quasi_steady.exponent = profile == "linear" ? 1 : profile == "realistic" ? 2 : 4;
    t.quasi_steady.top = read_temperature_history(m.required("top"), path_of);
    if (auto bottom = m.optional("bottom"))
      t.quasi_steady.bottom = read_temperature_history(*bottom, path_of);
  }
  if (t.solver == ThermalOptions::Solver::QuasiSteady) {
    if (!thermal.has("quasi_steady"))
      thermal.self().fail("thermal.solver quasi_steady needs a 'quasi_steady' map {profile, top}");
    if (t.walls.empty() && !t.quasi_steady.bottom)
      thermal.self().fail("thermal.solver quasi_steady needs quasi_steady.bottom or 'walls' (the "
                          "layer's bottom temperature)");
  }
}

void check_thermal_keys(const Params& prm, const std::string& where) {
  const bool conduction =
      prm.thermal.enabled && prm.thermal.solver != ThermalOptions::Solver::QuasiSteady;
  for (const auto& ph : prm.phases) {
    if (!prm.thermal.enabled) {
      if (ph.conductivity > 0 || ph.heat_capacity > 0 || !ph.viscosity_table.empty())
        throw InputError(where + ": phase '" + ph.name + "': " +
                         (!ph.viscosity_table.empty() ? "eta_table"
                          : ph.conductivity > 0       ? "conductivity"
                                                      : "heat_capacity") +
                         " needs a thermal run (add a 'thermal' map)");
      continue;
    }
    if (conduction && !(ph.conductivity > 0))
      throw InputError(where + ": phase '" + ph.name +
                       "': a thermal run needs 'conductivity' > 0 W/(m K) for every phase");
    if (conduction && !(ph.heat_capacity > 0))
      throw InputError(where + ": phase '" + ph.name +
                       "': a thermal run needs 'heat_capacity' > 0 J/(kg K) for every phase");
  }
  if (!prm.thermal.enabled)
    for (const auto& pair : prm.surface_tension)
      if (!pair.table.empty())
        throw InputError(
            where + ": surface_tension: sigma_table needs a thermal run (add a 'thermal' map)");
}

std::vector<std::pair<std::string, std::string*>> table_files(Params& prm) {
  std::vector<std::pair<std::string, std::string*>> out;
  for (auto& ph : prm.phases)
    if (!ph.viscosity_table.empty())
      out.push_back({"phase " + ph.name + " eta_table", &ph.viscosity_table});
  for (auto& pair : prm.surface_tension)
    if (!pair.table.empty()) out.push_back({"surface_tension sigma_table", &pair.table});
  const auto curve = [&](const char* what, std::optional<TemperatureHistorySpec>* h,
                         TemperatureHistorySpec* plain) {
    TemperatureHistorySpec* spec = h ? (h->has_value() ? &**h : nullptr) : plain;
    if (spec && spec->type == TemperatureHistorySpec::Type::Fire &&
        (spec->curve.find('.') != std::string::npos || spec->curve.find('/') != std::string::npos))
      out.push_back({what, &spec->curve});
  };
  if (!prm.bubble_gas.tga_table.empty())
    out.push_back({"bubble_gas tga_table", &prm.bubble_gas.tga_table});
  for (auto& wall : prm.thermal.walls)
    curve("thermal.walls curve", nullptr, &wall.history);
  if (prm.thermal.surface.enabled)
    curve("thermal.surface.gas curve", nullptr, &prm.thermal.surface.gas);
  if (prm.thermal.solver == ThermalOptions::Solver::QuasiSteady) {
    curve("thermal.quasi_steady.top curve", nullptr, &prm.thermal.quasi_steady.top);
    if (prm.thermal.quasi_steady.bottom)
      curve("thermal.quasi_steady.bottom curve", nullptr, &*prm.thermal.quasi_steady.bottom);
  }
  return out;
}

int Params::phase_id(const std::string& name) const {
  for (std::size_t i = 0; i < phases.size(); ++i)
    if (phases[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {
// The keys of a history, into an open map.
void write_history_entries(YAML::Emitter& out, const TemperatureHistorySpec& h) {
  switch (h.type) {
  case TemperatureHistorySpec::Type::Constant:
    out << YAML::Key << "type" << YAML::Value << "constant" << YAML::Key << "value" << YAML::Value
        << h.value;
    break;
  case TemperatureHistorySpec::Type::Rate:
    out << YAML::Key << "type" << YAML::Value << "rate" << YAML::Key << "start" << YAML::Value
        << h.value << YAML::Key << "rate" << YAML::Value << h.rate;
    break;
  case TemperatureHistorySpec::Type::Fire:
    out << YAML::Key << "type" << YAML::Value << "fire" << YAML::Key << "curve" << YAML::Value
        << h.curve;
    if (h.hold_last) out << YAML::Key << "hold_last" << YAML::Value << true;
    break;
  }
}

void write_history(YAML::Emitter& out, const char* key, const TemperatureHistorySpec& h) {
  out << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  write_history_entries(out, h);
  out << YAML::EndMap;
}

// The structured keys of params.yaml (those the schema describes but does not write itself).
void write_structured(YAML::Emitter& out, const SchemaKey& key, const Params& prm) {
  const std::string& k = key.path;
  if (k == "format") {
    out << YAML::Key << "format" << YAML::Value << "intusph-params-1";
  } else if (k == "case") {
    out << YAML::Key << "case" << YAML::Value << prm.case_name;
  } else if (k == "domain") {
    out << YAML::Key << "domain" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "min" << YAML::Value;
    emit_vector(out, prm.domain_min, prm.dimension);
    out << YAML::Key << "max" << YAML::Value;
    emit_vector(out, prm.domain_max, prm.dimension);
    out << YAML::EndMap;
  } else if (k == "periodic") {
    out << YAML::Key << "periodic" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    const char* axis_names = "xyz";
    for (int a = 0; a < 3; ++a)
      if (prm.periodic[a]) out << std::string(1, axis_names[a]);
    out << YAML::EndSeq;
  } else if (k == "gravity") {
    out << YAML::Key << "gravity" << YAML::Value;
    emit_vector(out, prm.gravity, prm.dimension);
  } else if (k == "phases") {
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
      if (!ph.viscosity_table.empty())
        out << YAML::Key << "eta_table" << YAML::Value << ph.viscosity_table;
      out << YAML::EndMap;
      if (prm.thermal.enabled) {
        out << YAML::Key << "conductivity" << YAML::Value << ph.conductivity;
        out << YAML::Key << "heat_capacity" << YAML::Value << ph.heat_capacity;
      }
      out << YAML::Key << "particle_mass" << YAML::Value << ph.particle_mass;
      out << YAML::Key << "fluid_particles" << YAML::Value << ph.fluid_particles;
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  } else if (k == "surface_tension") {
    out << YAML::Key << "surface_tension" << YAML::Value << YAML::BeginSeq;
    for (const auto& pair : prm.surface_tension) {
      out << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "phases" << YAML::Value << YAML::Flow << YAML::BeginSeq
          << prm.phases[pair.phase_a].name << prm.phases[pair.phase_b].name << YAML::EndSeq;
      out << YAML::Key << "sigma" << YAML::Value << pair.sigma;
      if (!pair.table.empty()) out << YAML::Key << "sigma_table" << YAML::Value << pair.table;
      out << YAML::EndMap;
    }
    out << YAML::EndSeq;
  } else if (k == "track_bubble") {
    if (prm.bubble_phase >= 0)
      out << YAML::Key << "track_bubble" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
          << "phase" << YAML::Value << prm.phases[static_cast<std::size_t>(prm.bubble_phase)].name
          << YAML::EndMap;
  } else if (k == "boundary.type") {
    out << YAML::Key << "type" << YAML::Value << "dynamic";
  } else if (k == "boundary.phase") {
    out << YAML::Key << "phase" << YAML::Value
        << (prm.phases.empty() ? std::string("none") : prm.phases[prm.boundary.phase].name);
  } else if (k == "insertion") {
    if (!prm.insertions.empty()) write_insertion(out, prm);
  } else if (k == "bubble_gas.tga_table") {
    if (!prm.bubble_gas.tga_table.empty())
      out << YAML::Key << "tga_table" << YAML::Value << prm.bubble_gas.tga_table;
  } else if (k == "thermal.walls") {
    if (!prm.thermal.walls.empty()) {
      out << YAML::Key << "walls" << YAML::Value << YAML::BeginSeq;
      for (const auto& wall : prm.thermal.walls) {
        out << YAML::Flow << YAML::BeginMap << YAML::Key << "faces" << YAML::Value << YAML::Flow
            << YAML::BeginSeq;
        for (int a = 0; a < 3; ++a)
          for (int upper = 0; upper < 2; ++upper)
            if (wall.faces & kWallFace(a, upper))
              out << std::string(1, "xyz"[a]) + (upper ? "+" : "-");
        if (wall.faces & kPlateWalls) out << "plates";
        out << YAML::EndSeq;
        write_history_entries(out, wall.history);
        out << YAML::EndMap;
      }
      out << YAML::EndSeq;
    }
  } else if (k == "thermal.surface") {
    if (prm.thermal.surface.enabled) {
      out << YAML::Key << "surface" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "h_c" << YAML::Value << prm.thermal.surface.h_c;
      out << YAML::Key << "emissivity" << YAML::Value << prm.thermal.surface.emissivity;
      write_history(out, "gas", prm.thermal.surface.gas);
      out << YAML::EndMap;
    }
  } else if (k == "thermal.quasi_steady") {
    if (prm.thermal.solver == ThermalOptions::Solver::QuasiSteady) {
      const int n = prm.thermal.quasi_steady.exponent;
      out << YAML::Key << "quasi_steady" << YAML::Value << YAML::BeginMap;
      out << YAML::Key << "profile" << YAML::Value
          << (n == 1   ? "linear"
              : n == 2 ? "realistic"
                       : "lower");
      write_history(out, "top", prm.thermal.quasi_steady.top);
      if (prm.thermal.quasi_steady.bottom)
        write_history(out, "bottom", *prm.thermal.quasi_steady.bottom);
      out << YAML::EndMap;
    }
  } else if (k == "particles") {
    out << YAML::Key << "particles" << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "file" << YAML::Value << prm.particle_file;
    out << YAML::Key << "total" << YAML::Value << prm.total_particles;
    out << YAML::Key << "fluid" << YAML::Value << prm.fluid_particles;
    out << YAML::Key << "fixed_boundary" << YAML::Value << prm.fixed_boundary_particles;
    out << YAML::Key << "moving_boundary" << YAML::Value << prm.moving_boundary_particles;
    out << YAML::EndMap;
  } else if (k == "sphysics" && prm.sphysics.present) {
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
}
} // namespace

// The schema writes every scalar key in its order; the structured ones are written above.
void write_params(const Params& prm, const std::string& file) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::Comment("intusph run parameters (the SPHysics INDAT analogue), written by "
                       "intusph-gen; every value is explicit");
  out << YAML::BeginMap;
  write_schema_keys(out, "", prm,
                    [&](YAML::Emitter& o, const SchemaKey& key) { write_structured(o, key, prm); });
  out << YAML::EndMap;

  std::ofstream stream(file);
  if (!stream) throw OutputError(file + ": cannot write");
  stream << out.c_str() << "\n";
  if (!stream) throw OutputError(file + ": write failed");
}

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
    read_insertion(entry.as_map(schema_keys_of("insertion[]", kCaseFile)), prm, ins);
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

Params read_params(const std::string& file) {
  const YamlValue root = load_yaml_file(file);
  const YamlMap top = root.as_map(schema_keys_of("", kParamsFile));
  Params prm;
  const std::string format = top.required("format").as_string();
  if (format != "intusph-params-1")
    top.required("format").fail("expected 'intusph-params-1', got '" + format + "'");
  // Every scalar key, read and range-checked by the schema; the structured ones below.
  read_schema_keys(top, "", kParamsFile, prm);
  prm.case_name = top.get_string("case", "unnamed");
  // Files named in params.yaml (tables, fire curves) are relative to the run directory.
  const std::filesystem::path run_dir = std::filesystem::path(file).parent_path();
  const PathOf run_path = [&](const YamlValue& v) {
    const std::filesystem::path p = v.as_string();
    return p.is_absolute() ? p.string() : (run_dir / p).string();
  };
  // h is derived from the spacing (h_coefficient dx, or SPHysics's coefficient times the
  // lattice diagonal); a ratio far outside that is an edited or corrupt file, and would give
  // one cell holding every particle or no neighbours at all.
  if (!(prm.h >= 0.5 * prm.spacing && prm.h <= 5.0 * prm.spacing))
    top.required("smoothing_length")
        .fail("expected between 0.5 and 5 times the spacing (" + format_number(prm.spacing) +
              " m), got " + format_number(prm.h) + " m");
  {
    const YamlMap domain = top.required("domain").as_map(schema_keys_of("domain", kParamsFile));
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
    const YamlMap m = item.as_map(schema_keys_of("phases[]", kParamsFile));
    Phase ph;
    ph.name = m.required("name").as_string();
    const YamlValue id = m.required("id");
    if (id.as_int() != static_cast<long long>(prm.phases.size()))
      id.fail("expected phase ids 0, 1, ... in order, got " + id.node().Scalar());
    ph.eos = read_enum<EosType>(m.required("eos"));
    ph.rho0 = m.required("rho0").as_positive();
    ph.sound_speed = m.required("sound_speed").as_positive();
    ph.gamma = m.required("gamma").as_positive();
    ph.B = m.required("B").as_non_negative();
    ph.background_pressure = m.required("background_pressure").as_double();
    if (auto reservoir = m.optional("reservoir_pressure")) {
      ph.reservoir = true;
      ph.reservoir_pressure = reservoir->as_double();
    }
    const YamlMap visc = m.required("viscosity").as_map({"model", "alpha", "nu", "eta_table"});
    ph.viscosity_model = read_enum<ViscosityModel>(visc.required("model"));
    ph.viscosity = visc.required(ph.viscosity_model == ViscosityModel::Artificial ? "alpha" : "nu")
                       .as_non_negative();
    if (auto table = visc.optional("eta_table")) ph.viscosity_table = run_path(*table);
    if (auto k = m.optional("conductivity")) ph.conductivity = k->as_non_negative();
    if (auto c = m.optional("heat_capacity")) ph.heat_capacity = c->as_non_negative();
    ph.particle_mass = m.required("particle_mass").as_positive();
    ph.fluid_particles = static_cast<std::size_t>(m.required("fluid_particles").as_int());
    prm.phases.push_back(ph);
  }
  if (prm.phases.empty()) top.required("phases").fail("expected at least one phase");

  for (const auto& item : top.required("surface_tension").as_list()) {
    const YamlMap m = item.as_map(schema_keys_of("surface_tension[]", kBothFiles));
    const auto names = m.required("phases").as_list();
    if (names.size() != 2) m.required("phases").fail("expected two phase names");
    SurfaceTensionPair pair;
    pair.phase_a = prm.phase_id(names[0].as_string());
    pair.phase_b = prm.phase_id(names[1].as_string());
    if (pair.phase_a < 0) names[0].fail("unknown phase '" + names[0].as_string() + "'");
    if (pair.phase_b < 0) names[1].fail("unknown phase '" + names[1].as_string() + "'");
    pair.sigma = m.required("sigma").as_non_negative();
    if (auto table = m.optional("sigma_table")) pair.table = run_path(*table);
    prm.surface_tension.push_back(pair);
  }
  if (prm.thermal.enabled)
    read_thermal_structure(top.required("thermal").as_map(schema_keys_of("thermal", kParamsFile)),
                           prm, run_path);
  check_thermal_keys(prm, file);
  if (auto gas = top.optional("bubble_gas"))
    if (auto table = gas->as_map(schema_keys_of("bubble_gas", kParamsFile)).optional("tga_table"))
      prm.bubble_gas.tga_table = run_path(*table);

  if (auto legacy = top.optional("no_penetration_xi")) { // params.yaml before the schema
    if (top.has("no_penetration")) legacy->fail("give no_penetration.xi only once");
    prm.no_penetration_xi = legacy->as_non_negative();
  }
  if (auto tb = top.optional("track_bubble")) {
    // {phase: NAME}; params.yaml before the schema wrote the name, or none.
    const YamlValue phase =
        tb->is_map() ? tb->as_map(schema_keys_of("track_bubble", kParamsFile)).required("phase")
                     : *tb;
    const std::string name = phase.as_string();
    if (name != "none") {
      prm.bubble_phase = prm.phase_id(name);
      if (prm.bubble_phase < 0) phase.fail("unknown phase '" + name + "'");
    }
  }
  {
    const YamlMap b = top.required("boundary").as_map(schema_keys_of("boundary", kParamsFile));
    b.required("type").as_choice({"dynamic"});
    const YamlValue phase = b.required("phase");
    prm.boundary.phase = prm.phase_id(phase.as_string());
    if (prm.boundary.phase < 0) phase.fail("unknown phase '" + phase.as_string() + "'");
  }
  if (prm.density_filter.type != DensityFilterType::None && prm.density_filter.interval < 1)
    top.required("density_filter")
        .as_map({"type", "interval"})
        .required("interval")
        .fail("expected an integer >= 1 (steps between filter passes)");
  if (auto ins = top.optional("insertion")) read_insertions(*ins, prm);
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
