#include "gen/case_spec.hpp"

#include "materials/data_dir.hpp"
#include "sph/io/error.hpp"
#include "sph/io/parameter_schema.hpp"
#include "sph/io/yaml_reader.hpp"
#include "sph/physics/equation_of_state.hpp"

#include <cmath>
#include <filesystem>

namespace intusph::gen {

namespace fs = std::filesystem;

namespace {

std::array<double, 3> read_point(const YamlValue& value, int dimension) {
  const auto v = value.as_doubles(static_cast<std::size_t>(dimension));
  if (dimension == 2) return {v[0], 0.0, v[1]};
  return {v[0], v[1], v[2]};
}

int axis_index(const YamlValue& value, int dimension) {
  const std::string name =
      value.as_choice(dimension == 2 ? std::vector<std::string>{"x", "z"}
                                     : std::vector<std::string>{"x", "y", "z"});
  return name == "x" ? 0 : name == "y" ? 1 : 2;
}

Phase read_phase(const YamlValue& item, const PathOf& path_of) {
  const YamlMap m = item.as_map(schema_keys_of("phases[]", kCaseFile));
  Phase ph;
  ph.name = m.required("name").as_string();
  ph.eos = m.has("eos") ? read_enum<EosType>(m.required("eos")) : EosType::Tait;
  ph.rho0 = m.required("rho0").as_positive();
  const YamlValue c = m.required("sound_speed");
  if (c.is_map()) {
    // SPHysics style: c0 = coefficient * sqrt(g * depth)
    const YamlMap cm = c.as_map({"coefficient", "depth"});
    ph.sound_speed = cm.required("coefficient").as_positive() *
                     std::sqrt(9.81 * cm.required("depth").as_positive());
  } else {
    ph.sound_speed = c.as_positive();
  }
  const double default_gamma = ph.eos == EosType::Tait     ? 7.0
                               : ph.eos == EosType::Morris ? 1.0
                                                           : 1.4;
  ph.gamma = m.optional("gamma") ? m.required("gamma").as_positive() : default_gamma;
  ph.background_pressure = m.get_double("background_pressure", 0.0);
  if (auto reservoir = m.optional("reservoir_pressure")) {
    // A reservoir phase (the orifice case's air chamber) keeps this pressure while its
    // particles move under the momentum equation.
    ph.reservoir = true;
    ph.reservoir_pressure = reservoir->as_positive();
  }
  ph.B = phase_B(ph.eos, ph.rho0, ph.sound_speed, ph.gamma);
  const YamlMap visc = m.required("viscosity").as_map({"model", "alpha", "nu", "eta", "eta_table"});
  if (read_enum<ViscosityModel>(visc.required("model")) == ViscosityModel::Artificial) {
    ph.viscosity_model = ViscosityModel::Artificial;
    ph.viscosity = visc.required("alpha").as_non_negative();
    for (const char* key : {"nu", "eta", "eta_table"})
      if (visc.has(key))
        visc.required(key).fail(std::string("'") + key + "' belongs to model: laminar");
  } else {
    ph.viscosity_model = ViscosityModel::Laminar;
    const int given = int(visc.has("nu")) + int(visc.has("eta")) + int(visc.has("eta_table"));
    if (given != 1)
      visc.self().fail("expected exactly one of nu (m^2/s), eta (Pa s) and eta_table (CSV)");
    if (visc.has("nu")) ph.viscosity = visc.required("nu").as_non_negative();
    if (visc.has("eta")) ph.viscosity = visc.required("eta").as_non_negative() / ph.rho0;
    if (auto table = visc.optional("eta_table")) ph.viscosity_table = path_of(*table);
    if (visc.has("alpha")) visc.required("alpha").fail("'alpha' belongs to model: artificial");
  }
  if (auto k = m.optional("conductivity")) ph.conductivity = k->as_positive();
  if (auto c = m.optional("heat_capacity")) ph.heat_capacity = c->as_positive();
  return ph;
}

} // namespace

CaseSpec read_case(const std::string& file, const std::vector<std::string>& overrides) {
  std::vector<std::pair<std::string, std::string>> sets;
  for (const auto& text : overrides)
    sets.push_back(parse_override(text, kCaseFile));
  const YamlValue root = load_yaml_file(file, sets);
  if (!root.is_map()) root.fail("expected a case description (a YAML map)");
  const YamlMap top = root.as_map(schema_keys_of("", kCaseFile));
  CaseSpec spec;
  spec.source = file;
  spec.document = root.node();
  Params& prm = spec.params;
  prm.case_name = top.required("name").as_string();
  spec.description = top.get_string("description", "");
  // Every scalar option, read and range-checked by the schema; the structured keys below.
  read_schema_keys(top, "", kCaseFile, prm);
  const int d = prm.dimension;
  const std::string reference = top.get_choice("h_reference", {"spacing", "diagonal"}, "spacing");
  prm.h = prm.h_coefficient * prm.spacing * (reference == "diagonal" ? std::sqrt(double(d)) : 1.0);
  prm.cell_size = 2.0 * prm.h;

  {
    const YamlMap domain = top.required("domain").as_map(schema_keys_of("domain", kCaseFile));
    prm.domain_min = read_point(domain.required("min"), d);
    prm.domain_max = read_point(domain.required("max"), d);
    for (int a = 0; a < 3; ++a) {
      if (d == 2 && a == 1) continue;
      if (!(prm.domain_max[a] > prm.domain_min[a]))
        domain.required("max").fail("expected max > min on every axis");
    }
  }
  if (auto periodic = top.optional("periodic"))
    for (const auto& axis : periodic->as_list())
      prm.periodic[axis_index(axis, d)] = true;
  if (auto gravity = top.optional("gravity")) prm.gravity = read_point(*gravity, d);

  // A file named in the case (a table, a fire curve): relative to the case's folder, or
  // "data:NAME" for the shipped material data (analytic/data, the files intusph-analytic reads).
  const fs::path case_dir = fs::path(file).parent_path();
  const PathOf path_of = [&](const YamlValue& value) {
    const std::string text = value.as_string();
    fs::path p = text.rfind("data:", 0) == 0
                     ? fs::path(materials::default_data_dir()) / text.substr(5)
                     : fs::path(text);
    if (p.is_relative() && text.rfind("data:", 0) != 0) p = case_dir / p;
    if (!fs::is_regular_file(p)) value.fail("file not found: " + p.string());
    return p.string();
  };
  for (const auto& item : top.required("phases").as_list()) {
    Phase ph = read_phase(item, path_of);
    if (prm.phase_id(ph.name) >= 0) item.fail("phase '" + ph.name + "' is defined twice");
    prm.phases.push_back(ph);
  }
  if (prm.phases.empty()) top.required("phases").fail("expected at least one phase");

  auto phase_of = [&](const YamlValue& value) {
    const std::string name = value.as_string();
    const int id = prm.phase_id(name);
    if (id < 0) value.fail("unknown phase '" + name + "'");
    return id;
  };

  if (auto st = top.optional("surface_tension")) {
    for (const auto& item : st->as_list()) {
      const YamlMap m = item.as_map(schema_keys_of("surface_tension[]", kBothFiles));
      const auto names = m.required("phases").as_list();
      if (names.size() != 2) m.required("phases").fail("expected two phase names");
      SurfaceTensionPair pair{phase_of(names[0]), phase_of(names[1]), 0.0, ""};
      if (m.has("sigma") == m.has("sigma_table"))
        item.fail("expected exactly one of sigma (N/m) and sigma_table (CSV)");
      if (auto sigma = m.optional("sigma")) pair.sigma = sigma->as_non_negative();
      if (auto table = m.optional("sigma_table")) pair.table = path_of(*table);
      if (pair.phase_a == pair.phase_b) m.required("phases").fail("expected two different phases");
      prm.surface_tension.push_back(pair);
    }
  }

  if (auto tb = top.optional("track_bubble")) {
    const YamlMap m = tb->as_map(schema_keys_of("track_bubble", kCaseFile));
    prm.bubble_phase = phase_of(m.required("phase"));
  }
  if (auto b = top.optional("boundary")) {
    const YamlMap m = b->as_map(schema_keys_of("boundary", kCaseFile));
    if (auto phase = m.optional("phase")) prm.boundary.phase = phase_of(*phase);
  }
  if (prm.density_filter.type != DensityFilterType::None && prm.density_filter.interval < 1)
    top.required("density_filter")
        .as_map({"type", "interval"})
        .required("interval")
        .fail("expected an integer >= 1 (steps between filter passes)");
  prm.shifting.enabled = top.has("shifting"); // a case switches shifting on by its map
  prm.implicit_viscosity.enabled = top.has("implicit_viscosity");
  prm.bubble_gas.enabled = top.has("bubble_gas");
  if (auto gas = top.optional("bubble_gas"))
    if (auto table = gas->as_map(schema_keys_of("bubble_gas", kCaseFile)).optional("tga_table"))
      prm.bubble_gas.tga_table = path_of(*table);
  prm.thermal.enabled = top.has("thermal");
  if (auto thermal = top.optional("thermal"))
    read_thermal_structure(thermal->as_map(schema_keys_of("thermal", kCaseFile)), prm, path_of);
  check_thermal_keys(prm, file);
  if (prm.implicit_viscosity.enabled &&
      prm.phases.front().viscosity_model != ViscosityModel::Laminar)
    top.required("implicit_viscosity")
        .fail("the implicit viscous step needs model: laminar viscosity");
  if (auto ins = top.optional("insertion")) read_insertions(*ins, prm);

  if (auto coating = top.optional("coating")) {
    const YamlMap m = coating->as_map(schema_keys_of("coating", kCaseFile));
    CoatingSpec& c = spec.coating;
    c.present = true;
    c.where = coating->where();
    c.dft = m.required("dft").as_positive();
    c.phase = phase_of(m.required("phase"));
    const YamlMap n =
        m.required("nucleation").as_map(schema_keys_of("coating.nucleation", kCaseFile));
    c.density = n.required("density").as_positive();
    c.radius = n.required("radius").as_positive();
    c.random = n.get_choice("placement", {"lattice", "random"}, "lattice") == "random";
    if (auto seed = n.optional("seed")) c.seed = static_cast<std::uint64_t>(seed->as_int());
    // The layer is a fluid region over the domain's width; the nuclei are cut from it.
    FluidRegion layer;
    layer.where = c.where;
    layer.phase = c.phase;
    layer.min = prm.domain_min;
    layer.max = prm.domain_max;
    layer.max[2] = prm.domain_min[2] + c.dft;
    spec.fluid.push_back(layer);
  }
  const std::vector<YamlValue> regions = spec.coating.present && !top.has("fluid")
                                             ? std::vector<YamlValue>{}
                                             : top.required("fluid").as_list();
  for (const auto& item : regions) {
    const YamlMap m = item.as_map(schema_keys_of("fluid[]", kCaseFile));
    FluidRegion region;
    region.where = item.where();
    // "void": a region left empty (a bubble of the bubble-gas model, cut from the melt).
    const YamlValue phase = m.required("phase");
    region.phase = phase.as_string() == "void" && prm.phase_id("void") < 0 ? -1 : phase_of(phase);
    const int shapes = int(m.has("box")) + int(m.has("sphere")) + int(m.has("circle")) +
                       int(m.has("ellipse")) + int(m.has("ellipsoid"));
    if (shapes != 1) item.fail("expected exactly one of box, sphere, circle, ellipse, ellipsoid");
    if (auto box = m.optional("box")) {
      const YamlMap bm = box->as_map({"min", "max"});
      region.shape = FluidRegion::Shape::Box;
      region.min = read_point(bm.required("min"), d);
      region.max = read_point(bm.required("max"), d);
      for (int a = 0; a < 3; ++a)
        if (!(d == 2 && a == 1) && !(region.max[a] > region.min[a]))
          bm.required("max").fail("expected max > min on every axis");
    } else if (m.has("ellipse") || m.has("ellipsoid")) {
      // An ellipse (2-D) or ellipsoid (3-D), axes along x, (y,) z: a deformed drop.
      const auto shape = m.optional("ellipse") ? m.required("ellipse") : m.required("ellipsoid");
      const YamlMap em = shape.as_map({"centre", "semi_axes"});
      region.shape = FluidRegion::Shape::Sphere;
      region.centre = read_point(em.required("centre"), d);
      region.semi_axes = read_point(em.required("semi_axes"), d);
      for (int a = 0; a < 3; ++a)
        if (!(d == 2 && a == 1) && !(region.semi_axes[a] > 0))
          em.required("semi_axes").fail("expected positive semi-axes");
      region.radius = std::max({region.semi_axes[0], region.semi_axes[1], region.semi_axes[2]});
    } else {
      const auto shape = m.optional("sphere") ? m.required("sphere") : m.required("circle");
      const YamlMap sm = shape.as_map({"centre", "radius"});
      region.shape = FluidRegion::Shape::Sphere;
      region.centre = read_point(sm.required("centre"), d);
      region.radius = sm.required("radius").as_positive();
      region.semi_axes = {region.radius, region.radius, region.radius};
    }
    if (auto surface = m.optional("hydrostatic_surface"))
      region.hydrostatic_surface = surface->as_double();
    spec.fluid.push_back(region);
  }
  if (spec.fluid.empty()) top.required("fluid").fail("expected at least one fluid region");

  if (auto walls = top.optional("walls")) {
    const YamlMap m = walls->as_map(schema_keys_of("walls", kCaseFile));
    if (auto container = m.optional("container")) {
      for (const auto& side : container->as_list()) {
        const std::vector<std::string> sides =
            d == 2 ? std::vector<std::string>{"x-", "x+", "z-", "z+"}
                   : std::vector<std::string>{"x-", "x+", "y-", "y+", "z-", "z+"};
        const std::string text = side.as_choice(sides);
        const int axis = text[0] == 'x' ? 0 : text[0] == 'y' ? 1 : 2;
        if (prm.periodic[axis]) side.fail("a wall on a periodic axis");
        spec.container[axis][text[1] == '+' ? 1 : 0] = true;
      }
    }
    // A wall held at a temperature conducts through its particles: SPHysics's walls (two
    // layers, the first dx/2 out) act as a wall 1.35 dx further out than the face (measured
    // on the erfc test), so thermal walls fill the kernel support (a depth of 2h / dx) and
    // take the staggered sites on the face, where the temperature then holds.
    // The same holds for the no-slip of laminar viscosity (the Poiseuille test). A depth
    // above 1 also takes the face's staggered sites.
    const bool thermal_walls = prm.thermal.enabled && !prm.thermal.walls.empty();
    const int support_depth = static_cast<int>(std::ceil(2.0 * prm.h / prm.spacing - 1e-9));
    spec.wall_depth = thermal_walls ? support_depth : 1;
    if (auto depth = m.optional("depth")) {
      const long long value = depth->as_int();
      if (value < 1 || value > 10) depth->fail("expected a wall depth of 1 to 10 spacings");
      spec.wall_depth = static_cast<int>(value);
    }
    spec.wall_face_layer = spec.wall_depth > 1;
    if (auto plates = m.optional("plates")) {
      for (const auto& item : plates->as_list()) {
        const YamlMap pm = item.as_map({"normal", "from", "to", "hole"});
        Plate plate;
        plate.where = item.where();
        plate.normal_axis = axis_index(pm.required("normal"), d);
        plate.from = pm.required("from").as_double();
        plate.to = pm.required("to").as_double();
        if (!(plate.to > plate.from)) pm.required("to").fail("expected to > from");
        if (auto hole = pm.optional("hole")) {
          const YamlMap hm = hole->as_map({"centre", "radius"});
          plate.has_hole = true;
          plate.hole_centre = read_point(hm.required("centre"), d);
          plate.hole_radius = hm.required("radius").as_positive();
        }
        spec.plates.push_back(plate);
      }
    }
  }

  if (auto iv = top.optional("initial_velocity")) {
    const YamlMap m = iv->as_map({"type", "amplitude"});
    m.required("type").as_choice({"taylor_green"});
    spec.initial_velocity.type = InitialVelocity::Type::TaylorGreen;
    spec.initial_velocity.amplitude = m.required("amplitude").as_positive();
  }
  return spec;
}

} // namespace intusph::gen
