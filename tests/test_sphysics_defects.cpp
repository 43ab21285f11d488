// Defects against the original SPHysics 2-D found on answer files beyond Case 1, one test
// each: the viscous time-step term of deactivated particles, the Gaussian kernel's tensile
// correction, where check_limits leaves a deactivated particle and what it prints, and the
// answer-file refusals (the line they name, the ideal gas). The same behaviours are checked
// against the original's own output by the reference matrix (tests/sphysics_matrix.sh).
#include "sph/io/particles.hpp"
#include "sph/io/sphysics_format.hpp"
#include "sph/physics/cell_list.hpp"
#include "sph/physics/interactions.hpp"
#include "sph/physics/kernels.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/phase_table.hpp"
#include "sph/physics/time_step.hpp"
#include "sph/solver/schedule.hpp"
#include "test_support.hpp"

#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>

#include <cmath>
#include <filesystem>
#include <regex>
#include <sstream>

namespace fs = std::filesystem;
using namespace intusph;
using Catch::Matchers::ContainsSubstring;

namespace {

// A small 2-D SPHysicsGen answer file: a 0.28 x 0.28 m column in a 2 x 1 m box, Wendland,
// predictor-corrector, no filter, artificial viscosity, a fixed dt of 5e-4 s, 1.5 ms.
std::string answer_lines(int algorithm, int viscosity, int kernel_correction, int eos,
                         int riemann) {
  std::string text;
  const auto line = [&](const std::string& value) { text += value + "   answer\n"; };
  line("0");                               // 1 start
  line("5");                               // 2 kernel
  line(std::to_string(algorithm));         // 3 algorithm
  line("0");                               // 4 filter
  line(std::to_string(kernel_correction)); // 5 kernel correction
  line(std::to_string(viscosity));         // 6 viscosity treatment
  line(viscosity == 1 ? "0.1" : "1e-6");   // 7 viscosity value
  line("0");                               // 8 vorticity
  line(std::to_string(eos));               // 9 equation of state
  for (const char* v : {"0.3",
                        "10",
                        "2",
                        "15",
                        "1",
                        "2",
                        "2.0,1.0",
                        "0.02,0.02",
                        "0",
                        "0,0,0",
                        "0",
                        "0",
                        "0",
                        "0",
                        "0",
                        "2",
                        "0",
                        "0.02,0.3",
                        "0.02,0.3",
                        "0",
                        "0.0015,0.0005",
                        "0.",
                        "0.0005,1.0,-1.0",
                        "0.0005,0",
                        "0.2",
                        "0.92"})
    line(v);
  line(std::to_string(riemann));
  if (riemann > 0) line("0,0");
  line("1");
  line("1");
  return text;
}

test_support::CommandResult generate(const std::string& answers, const fs::path& dir,
                                     const std::string& format = "sphysics") {
  test_support::write_file(dir / "answers.txt", answers);
  return test_support::run(std::string(INTUSPH_GEN_EXE) + " --from-sphysics '" +
                           (dir / "answers.txt").string() + "' -o '" + (dir / "run").string() +
                           "' --format " + format);
}

ParticleState<2> square_lattice(int n, double dx) {
  ParticleState<2> s;
  s.resize(static_cast<std::size_t>(n * n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const auto k = static_cast<std::size_t>(i * n + j);
      s.x[0][k] = (i + 0.5) * dx, s.x[1][k] = (j + 0.5) * dx;
      s.v[0][k] = 0.01 * std::sin(7.0 * s.x[1][k]), s.v[1][k] = 0.0;
      s.rho[k] = 1000.0, s.mass[k] = 1000.0 * dx * dx, s.p[k] = 0.0, s.cs[k] = 10.0;
      s.phase[k] = 0, s.kind[k] = kFluid, s.id[k] = static_cast<std::int64_t>(k);
    }
  return s;
}

} // namespace

TEST_CASE("A deactivated particle's stale viscous rate never reaches the time step; its sound "
          "speed does",
          "[sphysics][defects]") {
  const int n = 12;
  const double dx = 0.05, h = 1.3 * dx;
  ParticleState<2> s = square_lattice(n, dx);
  Phase water;
  water.B = 1e5;
  PhaseTable phases({water});
  CellList<2> cells;
  cells.configure(2 * h, {false, false}, {0, 0}, {1, 1});
  const kernels::Wendland<2> kernel(h);
  cells.rebuild(s);
  const double fresh =
      compute_rates<2, kernels::Wendland<2>, ViscosityModel::Artificial, ContinuityForm::Standard,
                    false>(s, cells, kernel, phases, true)
          .max_visc_rate;
  REQUIRE(fresh > 0);
  // Deactivate one particle with a stale, huge rate left over from before (as a particle that
  // left the tank carries it): the next pass must not see it.
  s.kind[0] = kInactive;
  s.visc_rate[0] = 1e6;
  s.cs[0] = 99.0;
  cells.rebuild(s);
  const RateSummary after =
      compute_rates<2, kernels::Wendland<2>, ViscosityModel::Artificial, ContinuityForm::Standard,
                    false>(s, cells, kernel, phases, true);
  CHECK(after.max_visc_rate < 2.0 * fresh);
  // SPHysics's variable_time_step loops over every fluid row, deactivated ones too: their
  // frozen sound speed stays in the criterion (here 99 m/s against the others' 10).
  DtLimits limits;
  limits.h = h;
  const DtEstimate e = variable_time_step<2>(s, {0.0, -9.81}, after.max_visc_rate, limits);
  CHECK(e.dt_sound_viscous == Catch::Approx(h / (99.0 + h * after.max_visc_rate)));
}

TEST_CASE("The Gaussian kernel carries SPHysics's tensile correction with W(Delta p) = a2 "
          "exp(-0.5)",
          "[sphysics][defects][kernels]") {
  const double h = 0.03;
  STATIC_REQUIRE(kernels::Gaussian<2>::tensile_correction);
  STATIC_REQUIRE(kernels::Gaussian<3>::tensile_correction);
  STATIC_REQUIRE(kernels::CubicSpline<2>::tensile_correction);
  STATIC_REQUIRE_FALSE(kernels::Wendland<2>::tensile_correction);
  STATIC_REQUIRE_FALSE(kernels::Quadratic<2>::tensile_correction);
  const kernels::Gaussian<2> g(h);
  CHECK(g.w_delta_p() == Catch::Approx(std::exp(-0.5) / (kernels::pi * h * h)).epsilon(1e-14));
  CHECK(g.w_delta_p() == Catch::Approx(g.w(h / std::sqrt(2.0))).epsilon(1e-14));

  // Two particles in tension (negative pressure): the pair force gains R (W / W(dp))^4 with
  // R = 0.2 (|p_i| / rho_i^2 + |p_j| / rho_j^2), as celij adds it.
  ParticleState<2> s;
  s.resize(2);
  const double r = 0.9 * h, rho = 1000.0, p = -500.0, m = 0.5;
  for (std::size_t k = 0; k < 2; ++k) {
    s.x[0][k] = 0.5 + (k == 0 ? 0.0 : r), s.x[1][k] = 0.5;
    s.v[0][k] = s.v[1][k] = 0.0;
    s.rho[k] = rho, s.p[k] = p, s.cs[k] = 10.0, s.mass[k] = m;
    s.phase[k] = 0, s.kind[k] = kFluid, s.id[k] = static_cast<std::int64_t>(k);
  }
  Phase water;
  water.B = 1e5;
  PhaseTable phases({water});
  CellList<2> cells;
  cells.configure(2 * h, {false, false}, {0, 0}, {1, 1});
  cells.rebuild(s);
  compute_rates<2, kernels::Gaussian<2>, ViscosityModel::Artificial, ContinuityForm::Standard,
                false>(s, cells, g, phases, true);
  const double pr = p / (rho * rho), fab = std::pow(g.w(r) / g.w_delta_p(), 4);
  const double p_v = 2.0 * pr + 2.0 * 0.2 * std::fabs(pr) * fab;
  const std::size_t left = s.x[0][0] < s.x[0][1] ? 0 : 1;
  // a_left = -m p_v F (x_left - x_right), F = grad_factor(r).
  CHECK(s.acc[0][left] == Catch::Approx(-m * p_v * g.grad_factor(r) * (-r)).epsilon(1e-12));
}

TEST_CASE("check_limits: a particle caught at the start of a step goes to (2 xmax, 0); one "
          "caught mid-step stays where the step began; the log counts rows from 1",
          "[sphysics][defects][sph]") {
  const fs::path dir = test_support::temp_dir("check-limits");
  const auto g = generate(answer_lines(1, 1, 0, 1, 0), dir);
  INFO(g.output);
  REQUIRE(g.status == 0);
  const fs::path run = dir / "run";
  const sphysics::Indat d = sphysics::read_indat((run / "INDAT").string());
  const auto np = static_cast<std::size_t>(d.integer(sphysics::indat::np)),
             nb = static_cast<std::size_t>(d.integer(sphysics::indat::nb)),
             nbf = static_cast<std::size_t>(d.integer(sphysics::indat::nbf));
  ParticleSet p = sphysics::read_part((run / "IPART").string(), 2, np, nb, nbf);
  // Two fluid particles moved away from the column, just above the floor, diving at it: A
  // leaves the container (z < -dz/2) within the first half step, B only in the full step.
  const std::size_t a = np - 1, b = np - 2;
  p.x[a] = 1.0, p.z[a] = 0.02, p.w[a] = -200.0;
  p.x[b] = 1.5, p.z[b] = 0.02, p.w[b] = -90.0;
  sphysics::write_part(p, 2, (run / "IPART").string());
  // Run it as an original SPHysics directory (INDAT + IPART only).
  fs::remove(run / "params.yaml");
  fs::remove(run / "particles.vtu");
  const auto r = test_support::run(std::string(INTUSPH_SPH_EXE) + " '" + run.string() +
                                   "' --sphysics-output --no-vtu --quiet");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const ParticleSet end =
      sphysics::read_part((run / "sphysics" / "EPART").string(), 2, np, nb, nbf);
  // A: frozen at its start-of-step position, at rest.
  CHECK(end.x[a] == Catch::Approx(1.0).margin(1e-7));
  CHECK(end.z[a] == Catch::Approx(0.02).margin(1e-7));
  CHECK(end.u[a] == 0.0);
  CHECK(end.w[a] == 0.0);
  // B: getdata's trash point, x = 2 (largest x of all particles + 0.1 h) in REAL*4, z = 0.
  float xmax = -1e30f;
  for (std::size_t i = 0; i < np; ++i)
    xmax = std::max(xmax, static_cast<float>(p.x[i]));
  xmax += 0.1f * static_cast<float>(d[sphysics::indat::h]);
  CHECK(end.x[b] == Catch::Approx(static_cast<double>(2.0f * xmax)).margin(1e-6));
  CHECK(end.z[b] == 0.0);
  CHECK(end.u[b] == 0.0);
  CHECK(end.w[b] == 0.0);
  // The log names IPART rows counted from 1 and the clock of the step that caught them:
  // A in step 1 (t = 0), B at the start of step 2 (t = dt, REAL*4 5e-4 s).
  const std::string log = test_support::read_file(run / "sphysics" / "sph.out");
  const std::regex caught_a("Particle out of limits: +" + std::to_string(a + 1) +
                            " .*\\n Number +1  time +0\\.0+ *\\n");
  const std::regex caught_b("Particle out of limits: +" + std::to_string(b + 1) +
                            " .*\\n Number +1  time +(4\\.99999|5\\.00000)[0-9]+E-04 *\\n");
  CHECK(std::regex_search(log, caught_a));
  CHECK(std::regex_search(log, caught_b));
  CHECK_THAT(r.output, ContainsSubstring("Particle out of limits: "));
}

TEST_CASE("Answer-file refusals name the answer line, and the ideal gas is refused cleanly",
          "[sphysics][defects][gen][bad-input][quick]") {
  struct Refusal {
    std::string answers, where, what;
  };
  std::vector<Refusal> refusals = {
      {answer_lines(4, 1, 0, 1, 0), "answers.txt:3:", "time-stepping algorithm 4"},
      {answer_lines(1, 3, 0, 1, 0), "answers.txt:6:", "viscosity treatment 3"},
      {answer_lines(1, 1, 1, 1, 0), "answers.txt:5:", "kernel correction 1"},
      {answer_lines(1, 2, 0, 1, 1), "answers.txt:36:", "Riemann solver"},
      {answer_lines(1, 1, 0, 2, 0), "answers.txt:9:", "equation of state 2 (ideal gas"},
      // Morris: the original's pressures are all 0 (no sound speed); vorticity: no VORT files.
      {answer_lines(1, 1, 0, 3, 0), "answers.txt:9:", "equation of state 3 (Morris"},
  };
  // Values the original generator accepts but no run can use, and sizes no machine holds.
  const auto edited = [&](int line, const std::string& value) {
    std::string text = answer_lines(1, 1, 0, 1, 0);
    std::size_t at = 0;
    for (int k = 1; k < line; ++k)
      at = text.find('\n', at) + 1;
    return text.replace(at, text.find('\n', at) - at, value + "   answer");
  };
  const std::vector<Refusal> values = {
      {edited(7, "-0.1"), "answers.txt:7:", "expected a viscosity value"},
      {edited(34, "0"), "answers.txt:34:", "expected a CFL number above 0"},
      {edited(30, "-1,0.0005"), "answers.txt:30:", "expected a positive tmax"},
      {edited(27, "0.02,2.5"), "answers.txt:27-28:", "expected a region inside the 0..2"},
      {edited(17, "1e-6,1e-6"), "answers.txt:17:", "raise it with --max-particles"},
      {edited(8, "1"), "answers.txt:8:", "vorticity printing (VORT_nnnn files; answer 0)"},
      {edited(1, "1"), "answers.txt:1:", "starting option 1 (restarting an old run"},
      {edited(1, "3"), "answers.txt:1:", "starting option 3 (restarting an old run"},
      {edited(1, "5"), "answers.txt:1:", "expected a starting option of 0 or 2"},
      {edited(32, "0.0005,0.0,0.001"), "answers.txt:32:", "detailed recording (DETPART_nnnn"},
  };
  refusals.insert(refusals.end(), values.begin(), values.end());
  // Overlapping regions: the original fills each from the floor up, so the overlap holds
  // its particles twice. Accepted as the original does, with a warning.
  {
    const fs::path dir = test_support::temp_dir("overlap");
    const auto r = generate(edited(29, "1   answer\n0.02,0.2   answer\n0.02,0.1   answer\n0"), dir);
    INFO(r.output);
    CHECK(r.status == 0);
    CHECK_THAT(r.output, ContainsSubstring("fluid particles sit on another"));
    const auto plain = generate(answer_lines(1, 1, 0, 1, 0), test_support::temp_dir("no-overlap"));
    CHECK_THAT(plain.output, !ContainsSubstring("sit on another"));
  }
  // The same two refused in an INDAT the solver is given directly, on the INDAT's line.
  {
    const fs::path dir = test_support::temp_dir("refusal-indat");
    REQUIRE(generate(answer_lines(1, 1, 0, 1, 0), dir).status == 0);
    fs::remove(dir / "run" / "params.yaml"); // the solver then reads the SPHysics files
    const std::string indat = test_support::read_file(dir / "run" / "INDAT");
    for (const auto& [entry, message] : std::vector<std::pair<int, std::string>>{
             {44, "INDAT:44: vorticity printing"}, {10, "INDAT:10: equation of state 3 (Morris"}}) {
      std::istringstream lines(indat);
      std::string edited_indat, line;
      for (int n = 1; std::getline(lines, line); ++n)
        edited_indat += (n == entry ? std::string(entry == 10 ? "3" : "1") : line) + "\n";
      test_support::write_file(dir / "run" / "INDAT", edited_indat);
      const auto r = test_support::run(std::string(INTUSPH_SPH_EXE) + " '" +
                                       (dir / "run").string() + "' --steps 1");
      INFO(r.output);
      CHECK(r.status == 2);
      CHECK_THAT(r.output, ContainsSubstring(message));
    }
  }
  int k = 0;
  for (const auto& refusal : refusals) {
    for (const char* format : {"sphysics", "native"}) {
      const fs::path dir = test_support::temp_dir("refusal-" + std::to_string(k++));
      const auto r = generate(refusal.answers, dir, format);
      INFO(r.output);
      CHECK(r.status == 2);
      CHECK_THAT(r.output, ContainsSubstring(refusal.where) && ContainsSubstring(refusal.what));
      CHECK_FALSE(fs::exists(dir / "run"));
    }
  }
}

TEST_CASE("The SPHysics clock is REAL*4 as the original's: 400 fixed steps of 5e-5 read "
          "0.020000052, 2,400 steps end a 0.12 s run, and a fixed dt's DT rows are zeros",
          "[sphysics][defects][sph][quick]") {
  Params::Time time;
  time.output_interval = 0.01;
  time.first_output = 0;
  OutputSchedule clock(time, true), physical(time, false);
  double t = 0, dt = static_cast<float>(5e-5), t_physical = 0, dt_physical = dt;
  long steps = 0;
  while (clock.before_end(t, 0.12)) {
    clock.advance(t, dt, dt, dt);
    physical.advance(t_physical, dt_physical, dt_physical, dt_physical);
    if (++steps == 400) {
      CHECK(static_cast<float>(t) == 0.020000052f);
      CHECK(t_physical == Catch::Approx(0.0199999995).epsilon(1e-9)); // a double sum
    }
  }
  CHECK(steps == 2400);
  // The answer file above runs a fixed dt of 5e-4 s: its DT rows carry the time and zeros,
  // as the original's (which never calls its time-step routine then).
  const fs::path dir = test_support::temp_dir("fixed-dt");
  REQUIRE(generate(answer_lines(1, 1, 0, 1, 0), dir).status == 0);
  const auto r = test_support::run(std::string(INTUSPH_SPH_EXE) + " '" + (dir / "run").string() +
                                   "' --sphysics-output --quiet");
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::istringstream rows(test_support::read_file(dir / "run" / "sphysics" / "DT"));
  std::string line;
  std::getline(rows, line); // the header
  int checked = 0;
  while (std::getline(rows, line)) {
    std::istringstream cells(line);
    double when = 0, dt1 = 1, dt2 = 1, dt_new = 1;
    cells >> when >> dt1 >> dt2 >> dt_new;
    CHECK(when > 0);
    CHECK(dt1 == 0.0);
    CHECK(dt2 == 0.0);
    CHECK(dt_new == 0.0);
    ++checked;
  }
  CHECK(checked >= 2);
}

TEST_CASE("A periodic x answer file wraps over the original's window: the boundary particles' "
          "x range plus vnorm_mass dx (LX + dx/2 on SC, LX shifted by dx/2 on BCC)",
          "[sphysics][defects][quick]") {
  Params prm;
  prm.periodic = {true, false, false};
  prm.spacing = 0.02;
  prm.domain_min = {0, 0, 0}, prm.domain_max = {1.0, 0, 0.6};
  ParticleSet p;
  p.dimension = 2;
  for (int k = 0; k < 50; ++k) // a floor of boundary particles at x = 0.01 .. 0.99 (+ 1.0)
    p.push_back(0.01 + 0.02 * k, 0, 0, 0, 0, 0, 1000, 0, 0.4, 0, ParticleKind::FixedBoundary);
  p.push_back(1.0, 0, -0.01, 0, 0, 0, 1000, 0, 0.4, 0, ParticleKind::FixedBoundary);
  p.push_back(1.5, 0, 0.1, 0, 0, 0, 1000, 0, 0.4, 0, ParticleKind::Fluid); // not counted
  Params sc = prm;
  sphysics::apply_periodic_window(sc, p);
  CHECK(sc.domain_min[0] == static_cast<double>(0.01f));
  CHECK(sc.domain_max[0] == static_cast<double>(1.0f + 0.02f));
  Params bcc = prm;
  bcc.lattice = LatticeType::BodyCentredCubic;
  sphysics::apply_periodic_window(bcc, p);
  CHECK(bcc.domain_max[0] == static_cast<double>(1.0f + 0.5f * 0.02f));
  // Not periodic: the domain stands.
  Params closed = prm;
  closed.periodic = {false, false, false};
  sphysics::apply_periodic_window(closed, p);
  CHECK(closed.domain_max[0] == 1.0);
}
