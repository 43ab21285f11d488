#include "gen/sphysics_answers.hpp"

#include "sph/io/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace intusph::gen {

namespace {

// One answer per line, read the way Fortran's list-directed read(*,*) reads a record:
// the first values on the line, separated by blanks or commas; the rest is a comment.
class AnswerFile {
public:
  explicit AnswerFile(const std::string& file) : file_(file) {
    check_input_file(file, "an SPHysicsGen answer file");
    std::ifstream in(file);
    if (!in) throw InputError(file + ": cannot open SPHysicsGen answer file");
    std::string line;
    while (std::getline(in, line)) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines_.push_back(line);
    }
  }

  std::vector<double> next(std::size_t count, const std::string& what) {
    if (line_ >= lines_.size())
      throw InputError(file_ + ":" + std::to_string(line_ + 1) +
                       ": answer file ends early: expected " + what);
    const std::string& text = lines_[line_++];
    std::vector<double> values;
    std::size_t pos = 0;
    while (values.size() < count) {
      while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t' || text[pos] == ','))
        ++pos;
      std::size_t end = pos;
      while (end < text.size() && text[end] != ' ' && text[end] != '\t' && text[end] != ',')
        ++end;
      if (end == pos) break;
      std::string token = text.substr(pos, end - pos);
      for (char& c : token)
        if (c == 'd' || c == 'D') c = 'e';
      char* stop = nullptr;
      const double value = std::strtod(token.c_str(), &stop);
      if (stop == token.c_str() || *stop != '\0') break;
      // The original reads REAL*4: anything beyond it (or inf / nan) is no answer.
      if (!std::isfinite(value) || std::fabs(value) > 3.4e38)
        throw InputError(file_ + ":" + std::to_string(line_) + ": expected a number a REAL*4 " +
                         "holds (" + what + "), got '" + token + "'");
      values.push_back(value);
      pos = end;
    }
    if (values.size() < count)
      throw InputError(file_ + ":" + std::to_string(line_) + ": expected " + std::to_string(count) +
                       (count == 1 ? " value" : " values") + " (" + what + "), got '" + text + "'");
    return values;
  }

  int next_int(const std::string& what) {
    const double v = next(1, what)[0];
    if (!std::isfinite(v) || v != std::floor(v) || std::fabs(v) > 1e9)
      throw InputError(file_ + ":" + std::to_string(line_) + ": expected an integer (" + what +
                       ")");
    return static_cast<int>(v);
  }
  float next_real4(const std::string& what) { return static_cast<float>(next(1, what)[0]); }
  int line() const { return static_cast<int>(line_); }
  // The value just read must lie in its range; names this line otherwise.
  void require(bool ok, const std::string& what) const {
    if (!ok) throw InputError(file_ + ":" + std::to_string(line_) + ": expected " + what);
  }
  const std::string& file() const { return file_; }

  [[noreturn]] void unsupported(const std::string& what) const {
    throw InputError(file_ + ":" + std::to_string(line_) + ": " + what +
                     " is not supported by intusph-gen --from-sphysics (docs/sph-guide.md lists "
                     "every answer-file option)");
  }

private:
  std::string file_;
  std::vector<std::string> lines_;
  std::size_t line_ = 0;
};

long fortran_nint(double x) {
  return std::lround(x);
} // NINT rounds halves away from zero

// REAL*4 state of the original generator (implicitly typed variables) next to its
// DOUBLE PRECISION ones (xp, zp, dx, dz, XXmin, XXmax, ZZmin, ZZmax, x1, z1, XXmin_initial).
struct Generator {
  float g = 9.81f;
  float rho0 = 1000.0f, gamma = 7.0f, expont = 1.0f / 7.0f, B = 0.0f, coef = 0.0f, TE0 = 0.0f;
  float h_SWL = 0.0f, vnorm_mass = 1.0f;
  int iBC = 2, lattice = 1;
  double dx = 0, dz = 0;
  std::vector<double> xp, zp;
  std::vector<float> rhop, p, pm;

  void add(double x, double z) {
    xp.push_back(x), zp.push_back(z);
    rhop.push_back(0), p.push_back(0), pm.push_back(0);
  }

  // SUBROUTINE PRESSURE: hydrostatic density below ZZmax, Tait pressure, mass.
  void pressure(std::size_t n, double ZZmax) {
    const double base =
        1.0 + static_cast<double>(rho0 * g) * (ZZmax - zp[n]) / static_cast<double>(B);
    rhop[n] =
        static_cast<float>(static_cast<double>(rho0) * std::pow(base, static_cast<double>(expont)));
    p[n] = B * (::powf(rhop[n] / rho0, gamma) - 1.0f);
    pm[n] = static_cast<float>(static_cast<double>(vnorm_mass * rhop[n]) * dx * dz);
  }
};

} // namespace

SphysicsCase read_sphysics_answers(const std::string& file, std::size_t max_particles) {
  AnswerFile in(file);
  Generator gen;
  sphysics::Indat d;
  namespace ix = sphysics::indat;
  // Each INDAT entry remembers the answer line that set it, so that a refusal made from the
  // INDAT values (params_from_indat) names the line of this file.
  const auto from_this_line = [&](std::initializer_list<int> entries) {
    for (int e : entries)
      d.source_line[static_cast<std::size_t>(e - 1)] = in.line();
  };

  d[ix::restart] = in.next_int("starting option");
  from_this_line({ix::restart});
  // 1 and 3 continue an old run from its RESTART file, which intusph does not read (its own
  // continuation is intusph-sph --restart); 2 is a new run with checkpoints, as 0 here.
  if (d.integer(ix::restart) == 1 || d.integer(ix::restart) == 3)
    in.unsupported("starting option " + std::to_string(d.integer(ix::restart)) +
                   " (restarting an old run from its RESTART file; start a new run, 0, and "
                   "continue it with intusph-sph --restart)");
  in.require(d.integer(ix::restart) == 0 || d.integer(ix::restart) == 2,
             "a starting option of 0 or 2 (a new run)");
  d[ix::kernel] = in.next_int("kernel");
  from_this_line({ix::kernel});
  d[ix::algorithm] = in.next_int("time-stepping algorithm");
  from_this_line({ix::algorithm});
  if (d.integer(ix::algorithm) == 2) {
    d[ix::verlet_interval] = in.next_int("ndt_VerletPerform");
    from_this_line({ix::verlet_interval});
  }
  d[ix::density_filter] = in.next_int("density filter");
  from_this_line({ix::density_filter});
  if (d.integer(ix::density_filter) > 0) {
    d[ix::filter_interval] = in.next_int("ndt_FilterPerform");
    from_this_line({ix::filter_interval});
  }
  d[ix::kernel_correction] = in.next_int("kernel correction");
  from_this_line({ix::kernel_correction});
  d[ix::viscosity] = in.next_int("viscosity treatment");
  from_this_line({ix::viscosity});
  const float viscos_val = in.next_real4("viscosity value");
  in.require(std::isfinite(viscos_val) && viscos_val >= 0.0f,
             "a viscosity value (alpha or kinematic viscosity) of zero or more");
  d[ix::viscosity_value] = viscos_val;
  from_this_line({ix::viscosity_value});
  d[ix::vorticity] = in.next_int("vorticity printing");
  from_this_line({ix::vorticity});
  // The original writes VORT_nnnn files of its own vorticity pass; intusph writes none, so
  // the option is refused rather than silently ignored.
  if (d.integer(ix::vorticity) != 0)
    in.unsupported("vorticity printing (VORT_nnnn files; answer 0)");
  const int eos = in.next_int("equation of state");
  d[ix::eos] = eos;
  from_this_line({ix::eos, ix::rho0, ix::gamma, ix::te0});
  // The original generator sizes B only for Tait and Morris; with the ideal gas B stays 0
  // and its hydrostatic densities come out infinite (Inf/NaN in IPART).
  if (eos == 2)
    in.unsupported("equation of state 2 (ideal gas: the original generator leaves B = 0 and "
                   "writes non-finite densities)");
  // Morris: the original sets its sound speed cs0 only for Tait (getdata_2D), so under EoS 3
  // cs0 is 0, every pressure is 0 and the fluid falls freely. intusph would run a real
  // Morris fluid instead, which the original never ran: refused, as the ideal gas is.
  if (eos == 3)
    in.unsupported("equation of state 3 (Morris: the original sets no sound speed for it, so "
                   "its pressures are all 0)");
  if (eos != 1) in.unsupported("equation of state " + std::to_string(eos));
  gen.h_SWL = in.next_real4("maximum depth h_SWL");
  in.require(std::isfinite(gen.h_SWL) && gen.h_SWL > 0.0f, "a positive depth h_SWL");
  from_this_line({ix::h_swl});
  gen.coef = in.next_real4("coefficient of speed of sound");
  in.require(std::isfinite(gen.coef) && gen.coef > 0.0f, "a positive sound-speed coefficient");
  from_this_line({ix::coef, ix::B});
  const float coef2 = gen.coef * gen.coef;
  gen.rho0 = 1000.0f;
  gen.gamma = 7.0f;
  gen.expont = 1.0f / gen.gamma;
  gen.TE0 = 0.0f;
  gen.B = coef2 * gen.rho0 * gen.g * gen.h_SWL / 7.0f;
  gen.iBC = in.next_int("boundary type");
  from_this_line({ix::boundary_type});
  int dbc_interval = 0;
  if (gen.iBC == 1) in.unsupported("boundary type 1 (repulsive force)");
  if (gen.iBC != 2) in.unsupported("boundary type " + std::to_string(gen.iBC));
  dbc_interval = in.next_int("ndt_DBCPerform");
  from_this_line({ix::dbc_interval});
  if (dbc_interval == 0) dbc_interval = 1;
  if (d.integer(ix::algorithm) == 2 && dbc_interval != 1)
    in.unsupported("Hughes & Graham correction with the Verlet algorithm");
  d[ix::dbc_interval] = dbc_interval;
  d[ix::boundary_type] = gen.iBC;

  const int geometry = in.next_int("geometry of the zone");
  if (geometry != 1) in.unsupported("geometry " + std::to_string(geometry) + " (only 1, BOX)");
  gen.lattice = in.next_int("lattice structure");
  from_this_line({ix::lattice});
  if (gen.lattice != 1 && gen.lattice != 2)
    in.unsupported("lattice " + std::to_string(gen.lattice));
  gen.vnorm_mass = gen.lattice == 1 ? 1.0f : 0.5f;
  d[ix::lattice] = gen.lattice;

  // ---- SUBROUTINE BOX
  const auto box = in.next(2, "box dimension LX,LZ");
  from_this_line({ix::vlx, ix::vly, ix::vlz});
  const float vlx = static_cast<float>(box[0]), vlz = static_cast<float>(box[1]);
  in.require(std::isfinite(vlx) && std::isfinite(vlz) && vlx > 0.0f && vlz > 0.0f,
             "a positive box size LX,LZ");
  const auto spacing = in.next(2, "spacing dx,dz");
  from_this_line({ix::dx, ix::dy, ix::dz});
  const int spacing_line = in.line();
  gen.dx = spacing[0], gen.dz = spacing[1];
  if (!(gen.dx > 0) || !(gen.dz > 0))
    throw InputError(file + ":" + std::to_string(in.line()) + ": expected positive spacings dx,dz");
  const float beta_deg = in.next_real4("floor inclination beta");
  if (beta_deg != 0.0f) in.unsupported("an inclined floor");
  const long N = fortran_nint(static_cast<double>(vlx) / gen.dx);
  const long L = fortran_nint(static_cast<double>(vlz) / gen.dz);
  // An upper bound on the particle count (two per lattice cell plus the walls), before any
  // particle is made.
  if (2.0 * (static_cast<double>(N) + 5) * (static_cast<double>(L) + 5) >
      static_cast<double>(max_particles))
    throw InputError(file + ":" + std::to_string(spacing_line) + ": spacing " +
                     std::to_string(gen.dx) + " gives more particles than the limit of " +
                     std::to_string(max_particles) + " (raise it with --max-particles)");
  const auto periodic = in.next(3, "periodic boundaries in X, Y, Z");
  from_this_line({ix::periodic_x, ix::periodic_y, ix::periodic_z});
  int periodic_flags[3];
  for (int a = 0; a < 3; ++a) {
    if (periodic[a] != 0 && periodic[a] != 1)
      throw InputError(file + ":" + std::to_string(in.line()) +
                       ": periodicity flags must be 0 or 1");
    periodic_flags[a] = static_cast<int>(periodic[a]);
  }
  d[ix::periodic_x] = periodic_flags[0], d[ix::periodic_y] = periodic_flags[1],
  d[ix::periodic_z] = periodic_flags[2];

  const double dx = gen.dx, dz = gen.dz;
  if (periodic_flags[0] != 1) {
    // boundaries_left, N0 = 0: inner column at x = 0, outer at -dx/2 shifted down dz/2.
    for (long k = 0; k <= L; ++k)
      gen.add(0 * dx, k * dz);
    for (long k = 0; k <= L; ++k)
      gen.add(static_cast<double>(0 - 0.5f) * dx, static_cast<double>(k - 0.5f) * dz);
    // boundaries_right
    for (long k = 0; k <= L; ++k)
      gen.add(N * dx, k * dz);
    for (long k = 0; k <= L; ++k)
      gen.add(static_cast<double>(static_cast<float>(N) + 0.5f) * dx,
              static_cast<double>(k - 0.5f) * dz);
  }
  if (periodic_flags[2] != 1) {
    // boundaries_bottom
    long finish = N - 1;
    if (periodic_flags[0] == 1) finish += 1;
    for (long i = 1; i <= finish; ++i)
      gen.add(i * dx, 0.0);
    if (periodic_flags[0] == 1) finish -= 1;
    for (long i = 0; i <= finish; ++i)
      gen.add(static_cast<double>(static_cast<float>(i) + 0.5f) * dx,
              0.0 - static_cast<double>(0.5f) * dz);
  }
  if (in.next_int("add wall") != 0) in.unsupported("an added wall");
  if (in.next_int("add obstacle") != 0) in.unsupported("an obstacle");
  const std::size_t nbf = gen.xp.size();
  if (in.next_int("add wavemaker") != 0) in.unsupported("a wavemaker");
  if (in.next_int("add gate") != 0) in.unsupported("a gate");
  if (in.next_int("add floating body") != 0) in.unsupported("a floating body");
  const std::size_t nbfm = gen.xp.size();
  const std::size_t nb = gen.xp.size();

  // ---- SUBROUTINE FLUID_PARTICLES / FILL_PART
  const int initial = in.next_int("initial conditions");
  if (initial != 2)
    in.unsupported("initial condition " + std::to_string(initial) + " (only 2, filled regions)");
  const int correct_pb = in.next_int("correct pressure at boundaries");
  double XXmin = 0, XXmax = 0, ZZmin = 0, ZZmax = 0;
  int fill = 1;
  while (fill == 1) {
    const auto xr = in.next(2, "region XMin, Xmax");
    const auto zr = in.next(2, "region ZMin, Zmax");
    XXmin = xr[0], XXmax = xr[1], ZZmin = zr[0], ZZmax = zr[1];
    if (!(XXmax > XXmin) || !(ZZmax > ZZmin))
      throw InputError(file + ":" + std::to_string(in.line()) +
                       ": expected Xmax > XMin and Zmax > ZMin");
    // The original fills a region past the box beyond its walls, where no wall holds it.
    if (XXmin < 0 || XXmax > static_cast<double>(vlx) || ZZmin < 0 ||
        ZZmax > static_cast<double>(vlz))
      throw InputError(file + ":" + std::to_string(in.line() - 1) + "-" +
                       std::to_string(in.line()) + ": expected a region inside the 0.." +
                       std::to_string(vlx) + " x 0.." + std::to_string(vlz) + " box");
    const long N_end = fortran_nint(XXmax / dx);
    const long N_ini = fortran_nint(XXmin / dx);
    const double XXmin_initial = XXmin;
    const float XXmax_initial = static_cast<float>(XXmax);
    const float ZZmax_initial = static_cast<float>(ZZmax);
    XXmin = N_ini * dx;
    XXmax = N_end * dx;
    if (XXmin > XXmin_initial + static_cast<double>(gen.vnorm_mass * 0.5f) * dx)
      XXmin = XXmin_initial; // undoes the rounding of nint for some domains (as the original)
    else if (XXmin < XXmin_initial + static_cast<double>(0.99f * gen.vnorm_mass * 0.5f) * dx)
      XXmin = XXmin_initial;
    long L_end = fortran_nint(ZZmax / dz);
    ZZmax = L_end * dz;
    long L_ini = fortran_nint(ZZmin / dz);
    ZZmin = L_ini * dz;
    if (ZZmax > static_cast<double>(gen.h_SWL)) ZZmax = gen.h_SWL;
    // ZZmin_BC1 is only assigned when the region starts above the floor; otherwise the
    // original reads an unset local. We take the floor height (hk = 0) there.
    float ZZmin_BC1 = 0.0f;
    for (long i = N_ini; i <= N_end; ++i) {
      const float hk = 0.0f; // (i-N_ini)*dx*tan(beta) with beta = 0
      if (i == N_ini && static_cast<double>(hk) < ZZmin) ZZmin_BC1 = hk;
      const float ZZinf = std::min(ZZmin_BC1, hk);
      L_ini = static_cast<long>(static_cast<double>(ZZinf) / dz);
      L_end = static_cast<long>(ZZmax / dz);
      if (L_end * dz < static_cast<double>(ZZmax_initial)) L_end += 1;
      for (long k = L_ini; k <= L_end; ++k) {
        double x1 = XXmin + (i - N_ini) * dx;
        double z1 = static_cast<double>(ZZinf) + (k - L_ini) * dz;
        const float hk2 = 0.0f;
        if (z1 > static_cast<double>(1.001f * hk2) + static_cast<double>(0.25f) * dz &&
            z1 < static_cast<double>(1.001f) * ZZmax &&
            x1 > static_cast<double>(0.999f) * XXmin_initial &&
            x1 < static_cast<double>(0.999f * XXmax_initial) + static_cast<double>(0.5f) * dx) {
          gen.add(x1, z1);
          gen.pressure(gen.xp.size() - 1, ZZmax);
        }
        if (gen.lattice == 2) {
          x1 = XXmin + static_cast<double>(static_cast<float>(i - N_ini) + 0.5f) * dx;
          z1 = static_cast<double>(ZZinf) +
               static_cast<double>(static_cast<float>(k - L_ini) + 0.5f) * dz;
          if (x1 <= static_cast<double>(1.001f) * XXmax &&
              z1 <= static_cast<double>(1.001f) * ZZmax) {
            gen.add(x1, z1);
            gen.pressure(gen.xp.size() - 1, ZZmax);
          }
        }
      }
    }
    fill = in.next_int("fill a new region");
  }
  const std::size_t np = gen.xp.size();

  // ---- boundary particle density, pressure and mass
  const float dr = static_cast<float>(dx * dz);
  for (std::size_t n = 0; n < nb; ++n) {
    if (correct_pb == 1 && gen.xp[n] <= XXmax && gen.xp[n] >= XXmin && gen.zp[n] <= ZZmax &&
        gen.zp[n] >= ZZmin) {
      gen.pressure(n, ZZmax);
    } else {
      gen.rhop[n] = gen.rho0;
    }
    gen.p[n] = correct_pb == 1 ? gen.B * (::powf(gen.rhop[n] / gen.rho0, gen.gamma) - 1.0f) : 0.0f;
    gen.pm[n] = n + 1 > nbfm ? gen.rhop[n] * dr : 0.5f * gen.rhop[n] * dr;
  }

  const auto times = in.next(2, "tmax and out");
  from_this_line({ix::tmax, ix::out});
  d[ix::tmax] = static_cast<float>(times[0]);
  d[ix::out] = static_cast<float>(times[1]);
  in.require(std::isfinite(times[0]) && std::isfinite(times[1]) && times[0] > 0 && times[1] > 0,
             "a positive tmax and output interval");
  d[ix::trec_ini] = in.next_real4("initial time of output");
  from_this_line({ix::trec_ini});
  const auto detail = in.next(3, "detailed recording out_detail, start, end");
  from_this_line({ix::dtrec_det, ix::t_sta_det, ix::t_end_det});
  d[ix::dtrec_det] = static_cast<float>(detail[0]);
  d[ix::t_sta_det] = static_cast<float>(detail[1]);
  d[ix::t_end_det] = static_cast<float>(detail[2]);
  const auto dt = in.next(2, "dt and i_var_dt");
  from_this_line({ix::dt, ix::variable_dt});
  d[ix::dt] = static_cast<float>(dt[0]);
  in.require(std::isfinite(dt[0]) && dt[0] > 0 && (dt[1] == 0 || dt[1] == 1),
             "a positive dt and i_var_dt 0 or 1");
  d[ix::variable_dt] = static_cast<int>(dt[1]);
  d[ix::cfl] = in.next_real4("CFL number");
  in.require(std::isfinite(d[ix::cfl]) && d[ix::cfl] > 0 && d[ix::cfl] <= 1,
             "a CFL number above 0 and at most 1");
  from_this_line({ix::cfl});
  const float coefficient = in.next_real4("h coefficient");
  in.require(std::isfinite(coefficient) && coefficient > 0.0f, "a positive h coefficient");
  from_this_line({ix::h});
  d[ix::riemann] = in.next_int("Riemann solver");
  from_this_line({ix::riemann});
  if (d.integer(ix::riemann) > 0) {
    if (d.integer(ix::viscosity) == 1)
      throw InputError(file + ":" + std::to_string(in.line()) +
                       ": a Riemann solver cannot be combined with artificial viscosity");
    const auto tvd = in.next(2, "iTVD, beta_lim");
    from_this_line({ix::tvd, ix::beta_lim});
    in.require(tvd[0] == 0 || tvd[0] == 1, "an iTVD flag of 0 or 1");
    d[ix::tvd] = static_cast<int>(tvd[0]);
    d[ix::beta_lim] = static_cast<float>(tvd[1]);
    d[ix::density_filter] = 0; // the original disables the filter here
  }
  in.next_int("compiler");
  in.next_int("precision of XYZ variables");

  d[ix::h_swl] = gen.h_SWL;
  d[ix::B] = gen.B;
  d[ix::gamma] = gen.gamma;
  d[ix::coef] = gen.coef;
  d[ix::eps] = 0.5f;
  d[ix::rho0] = gen.rho0;
  d[ix::visc_wall] = 0.0f;
  d[ix::vlx] = vlx, d[ix::vly] = 0.0f, d[ix::vlz] = vlz;
  d[ix::dx] = dx, d[ix::dy] = 0.0, d[ix::dz] = dz;
  d[ix::h] = static_cast<float>(static_cast<double>(coefficient) * std::sqrt(dx * dx + dz * dz));
  d[ix::np] = static_cast<double>(np);
  d[ix::nb] = static_cast<double>(nb);
  d[ix::nbf] = static_cast<double>(nbf);
  d[ix::te0] = gen.TE0;

  SphysicsCase out;
  out.indat = d;
  out.particles.dimension = 2;
  out.particles.reserve(np);
  for (std::size_t n = 0; n < np; ++n)
    out.particles.push_back(gen.xp[n], 0.0, gen.zp[n], 0.0, 0.0, 0.0, gen.rhop[n], gen.p[n],
                            gen.pm[n], 0,
                            n < nbf  ? ParticleKind::FixedBoundary
                            : n < nb ? ParticleKind::MovingBoundary
                                     : ParticleKind::Fluid);
  out.params = sphysics::params_from_indat(d, 2, file);
  sphysics::apply_periodic_window(out.params, out.particles);
  std::vector<std::pair<double, double>> fluid;
  for (std::size_t n = nb; n < np; ++n)
    fluid.emplace_back(gen.xp[n], gen.zp[n]);
  std::sort(fluid.begin(), fluid.end());
  for (std::size_t n = 1; n < fluid.size(); ++n)
    out.coincident += fluid[n] == fluid[n - 1];
  out.params.phases[0].fluid_particles = np - nb;
  return out;
}

} // namespace intusph::gen
