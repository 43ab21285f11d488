#include "sph/io/sphysics_format.hpp"

#include "sph/io/error.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace intusph::sphysics {

std::string list_int(long long value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%12lld", value);
  return buffer;
}

std::string list_real4(float value) {
  // gfortran prints REAL*4 list-directed as 1PG with 9 significant digits: fixed notation
  // when the rounded value lies in [0.1, 1e9), followed by four blanks where the exponent
  // would stand; scientific E notation otherwise. One leading blank separates records.
  char field[64];
  if (value == 0.0f) {
    std::snprintf(field, sizeof field, "%.8f    ", 0.0);
  } else {
    char sci[64];
    std::snprintf(sci, sizeof sci, "%.8e", static_cast<double>(value));
    const int exponent = std::atoi(std::strchr(sci, 'e') + 1);
    if (exponent >= -1 && exponent < 9)
      std::snprintf(field, sizeof field, "%.*f    ", 8 - exponent, static_cast<double>(value));
    else
      std::snprintf(field, sizeof field, "%.8E", static_cast<double>(value));
  }
  char out[80];
  std::snprintf(out, sizeof out, " %16s", field);
  return out;
}

namespace {
// Mantissa digits and decimal exponent of |value| rounded to `digits` significant digits.
void decimal_digits(double value, int digits, std::string& mantissa, int& exponent) {
  char sci[64];
  std::snprintf(sci, sizeof sci, "%.*e", digits - 1, std::fabs(value));
  mantissa.clear();
  for (const char* c = sci; *c && *c != 'e'; ++c)
    if (*c >= '0' && *c <= '9') mantissa += *c;
  exponent = std::atoi(std::strchr(sci, 'e') + 1);
}

std::string exponent_text(int exponent) {
  char buffer[16];
  if (std::abs(exponent) <= 99)
    std::snprintf(buffer, sizeof buffer, "E%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
  else
    std::snprintf(buffer, sizeof buffer, "%c%03d", exponent < 0 ? '-' : '+', std::abs(exponent));
  return buffer;
}
} // namespace

std::string es13_7(double value) {
  std::string mantissa;
  int exponent = 0;
  if (value == 0.0) {
    mantissa = "00000000";
  } else {
    decimal_digits(value, 8, mantissa, exponent);
  }
  std::string text(value < 0 ? 1 : 0, '-');
  text += mantissa.substr(0, 1);
  text += '.';
  text += mantissa.substr(1);
  text += exponent_text(exponent);
  if (text.size() < 13) text = std::string(13 - text.size(), ' ') + text;
  return text;
}

std::string e16_8(double value) {
  std::string mantissa;
  int exponent = 0;
  if (value == 0.0) {
    mantissa = "00000000";
    exponent = 0;
  } else {
    decimal_digits(value, 8, mantissa, exponent);
    exponent += 1; // 0.dddddddd form
  }
  std::string text = std::string(value < 0 ? "-" : "") + "0." + mantissa + exponent_text(exponent);
  if (text.size() < 16) text = std::string(16 - text.size(), ' ') + text;
  return text;
}

namespace indat {
bool is_integer_entry(int k) {
  return (k >= 1 && k <= 10) || k == 26 || k == 27 || k == 28 || k == 29 || k == 37 || k == 40 ||
         k == 41 || k == 42 || k == 44 || k == 45 || k == 46 || k == 47;
}
} // namespace indat

std::string format_indat(const Indat& data) {
  std::string out;
  for (int k = 1; k <= Indat::entries; ++k) {
    if (indat::is_integer_entry(k))
      out += list_int(std::llround(data[k]));
    else if (k == indat::dx || k == indat::dy || k == indat::dz)
      out += es13_7(data[k]);
    else
      out += list_real4(static_cast<float>(data[k]));
    out += "\n";
  }
  for (double extra : data.extra_3d) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "   %.16f     \n", extra);
    out += buffer;
  }
  return out;
}

namespace {
void write_text_atomically(const std::string& file, const std::string& text) {
  const std::string temporary = file + ".part";
  {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) throw OutputError(file + ": cannot write");
    out << text;
    if (!out) throw OutputError(file + ": write failed");
  }
  std::filesystem::rename(temporary, file);
}

bool parse_number(const std::string& token, double& value) {
  // Fortran accepts D exponents; C++ does not.
  std::string t = token;
  for (char& c : t)
    if (c == 'D' || c == 'd') c = 'E';
  char* end = nullptr;
  value = std::strtod(t.c_str(), &end);
  return end && *end == '\0' && !t.empty() && std::isfinite(value);
}
} // namespace

void write_indat(const Indat& data, const std::string& file) {
  write_text_atomically(file, format_indat(data));
}

Indat read_indat(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open INDAT");
  Indat data;
  std::string line;
  int k = 0;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string token;
    if (!(fields >> token)) continue;
    double value = 0;
    if (!parse_number(token, value))
      throw InputError(file + ":" + std::to_string(k + 1) + ": expected a number, got '" + token +
                       "'");
    ++k;
    // Integer entries (flags, counts, intervals) must be whole numbers an int holds.
    if (k <= Indat::entries && indat::is_integer_entry(k) &&
        (!std::isfinite(value) || value != std::floor(value) || std::fabs(value) > 1e9))
      throw InputError(file + ":" + std::to_string(k) + ": expected an integer, got '" + token +
                       "'");
    if (k <= Indat::entries)
      data[k] = value;
    else
      data.extra_3d.push_back(value);
  }
  if (k < Indat::entries)
    throw InputError(file + ": INDAT ends after " + std::to_string(k) + " values, expected " +
                     std::to_string(Indat::entries));
  return data;
}

void write_part(const ParticleSet& particles, int dimension, const std::string& file) {
  std::string text;
  text.reserve(particles.size() * (dimension == 2 ? 113 : 145));
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (dimension == 2) {
      for (double value : {particles.x[i], particles.z[i], particles.u[i], particles.w[i],
                           particles.rho[i], particles.p[i], particles.mass[i]})
        text += e16_8(value);
    } else {
      for (double value :
           {particles.x[i], particles.y[i], particles.z[i], particles.u[i], particles.v[i],
            particles.w[i], particles.rho[i], particles.p[i], particles.mass[i]})
        text += e16_8(value);
    }
    text += "\n";
  }
  write_text_atomically(file, text);
}

ParticleSet read_part(const std::string& file, int dimension, std::size_t np, std::size_t nb,
                      std::size_t nbf) {
  std::ifstream in(file);
  if (!in) throw InputError(file + ": cannot open particle file");
  const std::size_t columns = dimension == 2 ? 7 : 9;
  ParticleSet out;
  out.dimension = dimension;
  out.reserve(np);
  std::string line;
  std::size_t row = 0;
  double v[9];
  while (row < np && std::getline(in, line)) {
    std::istringstream fields(line);
    std::string token;
    std::size_t c = 0;
    while (c < columns && fields >> token) {
      if (!parse_number(token, v[c]))
        throw InputError(file + ":" + std::to_string(row + 1) + ": column " +
                         std::to_string(c + 1) + ": expected a number, got '" + token + "'");
      ++c;
    }
    if (c == 0) continue;
    if (c < columns || (fields >> token))
      throw InputError(file + ":" + std::to_string(row + 1) + ": expected " +
                       std::to_string(columns) + " columns (" +
                       (dimension == 2 ? "xp zp up wp rhop p pm" : "xp yp zp up vp wp rhop p pm") +
                       ")");
    const ParticleKind kind = row < nbf  ? ParticleKind::FixedBoundary
                              : row < nb ? ParticleKind::MovingBoundary
                                         : ParticleKind::Fluid;
    if (dimension == 2)
      out.push_back(v[0], 0.0, v[1], v[2], 0.0, v[3], v[4], v[5], v[6], 0, kind);
    else
      out.push_back(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8], 0, kind);
    ++row;
  }
  if (row < np)
    throw InputError(file + ": ends after " + std::to_string(row) +
                     " particle rows, INDAT says np = " + std::to_string(np));
  return out;
}

void write_matlabin(const Indat& data, const std::string& file) {
  std::string text;
  text += list_int(data.integer(indat::np)) + "\n";
  text += list_real4(static_cast<float>(data[indat::vlx])) + "\n";
  text += list_real4(static_cast<float>(data[indat::vly])) + "\n";
  text += list_real4(static_cast<float>(data[indat::vlz])) + "\n";
  text += list_real4(static_cast<float>(data[indat::out])) + "\n";
  text += list_int(data.integer(indat::nb)) + "\n";
  text += list_int(data.integer(indat::nbf)) + "\n";
  write_text_atomically(file, text);
}

int indat_dimension(const Indat& data) {
  return (data[indat::vly] == 0.0 && data[indat::dy] == 0.0) ? 2 : 3;
}

Params params_from_indat(const Indat& d, int dimension, const std::string& source) {
  auto unsupported = [&](int entry, const std::string& what) {
    throw InputError(source + ":" + std::to_string(d.line_of(entry)) + ": " + what +
                     " is not supported by intusph (see README, SPHysics input)");
  };
  Params prm;
  prm.case_name = "sphysics";
  prm.dimension = dimension;
  switch (d.integer(indat::kernel)) {
  case 1:
    prm.kernel = KernelType::Gaussian;
    break;
  case 2:
    prm.kernel = KernelType::Quadratic;
    break;
  case 3:
    prm.kernel = KernelType::CubicSpline;
    break;
  case 5:
    prm.kernel = KernelType::Wendland;
    break;
  default:
    unsupported(indat::kernel, "kernel " + std::to_string(d.integer(indat::kernel)));
  }
  switch (d.integer(indat::algorithm)) {
  case 1:
    prm.time.scheme = TimeScheme::PredictorCorrector;
    break;
  case 3:
    prm.time.scheme = TimeScheme::Symplectic;
    break;
  default:
    unsupported(indat::algorithm,
                "time-stepping algorithm " + std::to_string(d.integer(indat::algorithm)));
  }
  switch (d.integer(indat::density_filter)) {
  case 0:
    prm.density_filter.type = DensityFilterType::None;
    break;
  case 1:
    prm.density_filter.type = DensityFilterType::Shepard;
    break;
  case 2:
    prm.density_filter.type = DensityFilterType::Mls;
    break;
  default:
    unsupported(indat::density_filter,
                "density filter " + std::to_string(d.integer(indat::density_filter)));
  }
  prm.density_filter.interval = d.integer(indat::filter_interval);
  Phase water;
  water.name = "water";
  switch (d.integer(indat::viscosity)) {
  case 1:
    water.viscosity_model = ViscosityModel::Artificial;
    break;
  case 2:
    water.viscosity_model = ViscosityModel::Laminar;
    break;
  default:
    unsupported(indat::viscosity,
                "viscosity treatment " + std::to_string(d.integer(indat::viscosity)));
  }
  water.viscosity = d[indat::viscosity_value];
  if (d.integer(indat::boundary_type) != 2)
    unsupported(indat::boundary_type, "boundary type " +
                                          std::to_string(d.integer(indat::boundary_type)) +
                                          " (only 2, dynamic boundary particles)");
  prm.periodic = {d.integer(indat::periodic_x) == 1, d.integer(indat::periodic_y) == 1,
                  d.integer(indat::periodic_z) == 1};
  prm.lattice =
      d.integer(indat::lattice) == 2 ? LatticeType::BodyCentredCubic : LatticeType::SimpleCubic;
  switch (d.integer(indat::eos)) {
  case 1:
    water.eos = EosType::Tait;
    break;
  case 2:
    water.eos = EosType::IdealGas;
    break;
  case 3:
    water.eos = EosType::Morris;
    break;
  default:
    unsupported(indat::eos, "equation of state " + std::to_string(d.integer(indat::eos)));
  }
  water.rho0 = d[indat::rho0];
  water.gamma = d[indat::gamma];
  water.B = d[indat::B];
  water.sound_speed = std::sqrt(water.gamma * water.B / water.rho0);
  const double cell_volume =
      dimension == 2 ? d[indat::dx] * d[indat::dz] : d[indat::dx] * d[indat::dy] * d[indat::dz];
  water.particle_mass =
      water.rho0 * cell_volume * (prm.lattice == LatticeType::BodyCentredCubic ? 0.5 : 1.0);
  if (!(d.integer(indat::np) > 0 && d.integer(indat::nb) >= 0 &&
        d.integer(indat::nb) <= d.integer(indat::np) && d.integer(indat::nbf) >= 0 &&
        d.integer(indat::nbf) <= d.integer(indat::nb)))
    throw InputError(source + ":" + std::to_string(d.line_of(indat::np)) +
                     ": expected particle counts 0 <= nbf <= nb <= np and np > 0");
  const auto np = static_cast<std::size_t>(d.integer(indat::np));
  const auto nb = static_cast<std::size_t>(d.integer(indat::nb));
  const auto nbf = static_cast<std::size_t>(d.integer(indat::nbf));
  water.fluid_particles = np - nb;
  prm.phases.push_back(water);
  prm.xsph_epsilon = d[indat::eps];
  prm.domain_min = {0, 0, 0};
  prm.domain_max = {d[indat::vlx], d[indat::vly], d[indat::vlz]};
  prm.spacing = d[indat::dx];
  prm.h = d[indat::h];
  prm.h_coefficient = prm.h / std::sqrt(dimension == 2 ? 2 * prm.spacing * prm.spacing
                                                       : 3 * prm.spacing * prm.spacing);
  prm.cell_size = 2 * prm.h;
  prm.total_particles = np;
  prm.fluid_particles = np - nb;
  prm.fixed_boundary_particles = nbf;
  prm.moving_boundary_particles = nb - nbf;
  prm.time.variable_dt = d.integer(indat::variable_dt) == 1;
  prm.time.dt_initial = d[indat::dt];
  prm.time.end = d[indat::tmax];
  prm.time.output_interval = d[indat::out];
  prm.time.first_output = d[indat::trec_ini];
  prm.time.cfl = d[indat::cfl];
  prm.gravity = {0, 0, -9.81};
  prm.boundary.phase = 0;
  prm.boundary.density_update_interval = std::max(1, d.integer(indat::dbc_interval));
  prm.continuity = ContinuityForm::Standard;
  SphysicsExtras& x = prm.sphysics;
  x.present = true;
  x.h_swl = d[indat::h_swl];
  x.coef = d[indat::coef];
  x.restart = d.integer(indat::restart);
  x.kernel_correction = d.integer(indat::kernel_correction);
  x.riemann_solver = d.integer(indat::riemann);
  x.tvd = d.integer(indat::tvd);
  x.beta_lim = d[indat::beta_lim];
  x.vorticity = d.integer(indat::vorticity);
  x.verlet_interval = d.integer(indat::verlet_interval);
  x.te0 = d[indat::te0];
  x.detail_interval = d[indat::dtrec_det];
  x.detail_start = d[indat::t_sta_det];
  x.detail_end = d[indat::t_end_det];
  x.visc_wall = d[indat::visc_wall];
  x.boundary_type = d.integer(indat::boundary_type);
  if (x.kernel_correction == 1)
    unsupported(indat::kernel_correction, "kernel correction 1 (kernel, not gradient, correction)");
  prm.kernel_gradient_correction = x.kernel_correction == 2;
  if (x.riemann_solver != 0) unsupported(indat::riemann, "Riemann solver");
  return prm;
}

Indat indat_from_params(const Params& prm) {
  Indat d;
  const Phase& water = prm.phases.at(static_cast<std::size_t>(prm.boundary.phase));
  const int kernel_codes[] = {1, 2, 3, 5};
  d[indat::kernel] = kernel_codes[static_cast<int>(prm.kernel)];
  d[indat::algorithm] = prm.time.scheme == TimeScheme::PredictorCorrector ? 1 : 3;
  d[indat::density_filter] = static_cast<int>(prm.density_filter.type);
  d[indat::viscosity] = water.viscosity_model == ViscosityModel::Artificial ? 1 : 2;
  d[indat::boundary_type] = 2;
  d[indat::periodic_x] = prm.periodic[0];
  d[indat::periodic_y] = prm.periodic[1];
  d[indat::periodic_z] = prm.periodic[2];
  d[indat::lattice] = prm.lattice == LatticeType::BodyCentredCubic ? 2 : 1;
  d[indat::eos] = water.eos == EosType::Tait ? 1 : water.eos == EosType::IdealGas ? 2 : 3;
  const double g = 9.81;
  const double h_swl = prm.sphysics.present ? prm.sphysics.h_swl
                                            : water.sound_speed * water.sound_speed / (100.0 * g);
  d[indat::h_swl] = h_swl;
  d[indat::B] = water.B;
  d[indat::gamma] = water.gamma;
  d[indat::coef] =
      prm.sphysics.present ? prm.sphysics.coef : water.sound_speed / std::sqrt(g * h_swl);
  d[indat::eps] = prm.xsph_epsilon;
  d[indat::rho0] = water.rho0;
  d[indat::viscosity_value] = water.viscosity;
  d[indat::visc_wall] = prm.sphysics.visc_wall;
  d[indat::vlx] = prm.domain_max[0] - prm.domain_min[0];
  d[indat::vly] = prm.dimension == 3 ? prm.domain_max[1] - prm.domain_min[1] : 0.0;
  d[indat::vlz] = prm.domain_max[2] - prm.domain_min[2];
  d[indat::dx] = prm.spacing;
  d[indat::dy] = prm.dimension == 3 ? prm.spacing : 0.0;
  d[indat::dz] = prm.spacing;
  d[indat::h] = prm.h;
  d[indat::np] = static_cast<double>(prm.total_particles);
  d[indat::nb] = static_cast<double>(prm.fixed_boundary_particles + prm.moving_boundary_particles);
  d[indat::nbf] = static_cast<double>(prm.fixed_boundary_particles);
  d[indat::variable_dt] = prm.time.variable_dt ? 1 : 0;
  d[indat::dt] = prm.time.dt_initial;
  d[indat::tmax] = prm.time.end;
  d[indat::out] = prm.time.output_interval;
  d[indat::trec_ini] = prm.time.first_output;
  d[indat::dtrec_det] = prm.sphysics.detail_interval;
  d[indat::t_sta_det] = prm.sphysics.present ? prm.sphysics.detail_start : 1.0;
  d[indat::t_end_det] = prm.sphysics.present ? prm.sphysics.detail_end : -1.0;
  d[indat::restart] = prm.sphysics.restart;
  d[indat::cfl] = prm.time.cfl;
  d[indat::te0] = prm.sphysics.te0;
  d[indat::kernel_correction] = prm.kernel_gradient_correction ? 2 : 0;
  d[indat::riemann] = prm.sphysics.riemann_solver;
  d[indat::tvd] = prm.sphysics.tvd;
  d[indat::beta_lim] = prm.sphysics.beta_lim;
  d[indat::vorticity] = prm.sphysics.vorticity;
  d[indat::verlet_interval] = prm.sphysics.verlet_interval;
  d[indat::filter_interval] = prm.density_filter.interval;
  d[indat::dbc_interval] = prm.boundary.density_update_interval;
  return d;
}

} // namespace intusph::sphysics
