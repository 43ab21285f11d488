// Kernels and the interaction pass on particle arrangements built in the test: partition of
// unity and normalisation of every kernel, the SPH pressure gradient of a linear field, and
// the Bonet & Lok correction making it exact on a disordered lattice.
#include "sph/physics/cell_list.hpp"
#include "sph/physics/interactions.hpp"
#include "sph/physics/interface_forces.hpp"
#include "sph/physics/kernel_correction.hpp"
#include "sph/physics/kernels.hpp"
#include "sph/physics/particle_shifting.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/phase_table.hpp"

#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <type_traits>

using namespace intusph;

namespace {

// Integral of W over the plane / space by a fine midpoint rule.
template <int Dim, class K> double kernel_integral(const K& k) {
  const double h = k.h, step = h / (Dim == 2 ? 200.0 : 40.0);
  double sum = 0;
  const int n = static_cast<int>(2.0 * h / step) + 1;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      if constexpr (Dim == 2) {
        sum += k.w(std::hypot(i * step, j * step)) * step * step;
      } else {
        for (int l = -n; l <= n; ++l)
          sum += k.w(std::sqrt(double(i * i + j * j + l * l)) * step) * step * step * step;
      }
    }
  return sum;
}

template <class K> void check_gradient_matches_derivative(const K& k) {
  for (double r : {0.3, 0.9, 1.4, 1.9}) {
    const double e = 1e-6, rr = r * k.h;
    const double derivative = (k.w(rr + e) - k.w(rr - e)) / (2 * e);
    CHECK(k.grad_factor(rr) * rr == Catch::Approx(derivative).epsilon(1e-5));
  }
}

// A square lattice in [0,1]^2 (x, z) with every site moved by up to `jitter` dx.
ParticleState<2> lattice(int n, double jitter, unsigned seed) {
  ParticleState<2> s;
  s.resize(static_cast<std::size_t>(n * n));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const double dx = 1.0 / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const std::size_t k = static_cast<std::size_t>(i * n + j);
      s.x[0][k] = (i + 0.5 + u(rng)) * dx;
      s.x[1][k] = (j + 0.5 + u(rng)) * dx;
      s.v[0][k] = s.v[1][k] = 0.0;
      s.rho[k] = 1000.0;
      s.mass[k] = 1000.0 * dx * dx;
      s.phase[k] = 0;
      s.kind[k] = kFluid;
      s.id[k] = static_cast<std::int64_t>(k);
    }
  return s;
}

// Largest relative error of the SPH velocity divergence, through the continuity equation
// 5.34, for the linear field v = (x, 2 z): d(rho)/dt = -3 rho exactly.
template <bool Corrected> double linear_divergence_error(double jitter) {
  const int n = 40;
  const double dx = 1.0 / n, h = 1.3 * dx;
  ParticleState<2> s = lattice(n, jitter, 7);
  Phase water;
  water.B = 1e5;
  water.viscosity = 0.0;
  PhaseTable phases({water});
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.v[0][i] = s.x[0][i];
    s.v[1][i] = 2.0 * s.x[1][i];
    s.p[i] = 0.0;
    s.cs[i] = 10.0;
  }
  CellList<2> cells;
  cells.configure(2 * h, {false, false}, {0, 0}, {1, 1});
  cells.rebuild(s);
  const kernels::Wendland<2> kernel(h);
  if constexpr (Corrected) compute_gradient_correction<2>(s, cells, kernel);
  compute_rates<2, kernels::Wendland<2>, ViscosityModel::Artificial, ContinuityForm::Multiphase,
                Corrected>(s, cells, kernel, phases, true);
  double worst = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.x[0][i] < 0.2 || s.x[0][i] > 0.8 || s.x[1][i] < 0.2 || s.x[1][i] > 0.8) continue;
    worst = std::max(worst, std::fabs(s.drho[i] + 3.0 * s.rho[i]) / (3.0 * s.rho[i]));
  }
  return worst;
}

} // namespace

TEST_CASE("Every kernel integrates to one in 2-D and 3-D and its gradient is dW/dr",
          "[kernels][quick]") {
  const double h = 0.013;
  CHECK(kernel_integral<2>(kernels::Wendland<2>(h)) == Catch::Approx(1.0).epsilon(1e-4));
  CHECK(kernel_integral<2>(kernels::CubicSpline<2>(h)) == Catch::Approx(1.0).epsilon(1e-4));
  CHECK(kernel_integral<2>(kernels::Quadratic<2>(h)) == Catch::Approx(1.0).epsilon(1e-4));
  // The Gaussian is truncated at 2h: 1 - exp(-4) of its mass remains in 2-D.
  CHECK(kernel_integral<2>(kernels::Gaussian<2>(h)) ==
        Catch::Approx(1.0 - std::exp(-4.0)).epsilon(1e-4));
  CHECK(kernel_integral<3>(kernels::Wendland<3>(h)) == Catch::Approx(1.0).epsilon(2e-3));
  CHECK(kernel_integral<3>(kernels::CubicSpline<3>(h)) == Catch::Approx(1.0).epsilon(2e-3));
  CHECK(kernel_integral<3>(kernels::Quadratic<3>(h)) == Catch::Approx(1.0).epsilon(2e-3));
  check_gradient_matches_derivative(kernels::Wendland<2>(h));
  check_gradient_matches_derivative(kernels::CubicSpline<3>(h));
  check_gradient_matches_derivative(kernels::Quadratic<2>(h));
  check_gradient_matches_derivative(kernels::Gaussian<3>(h));
}

TEST_CASE("Kernel gradient correction applies where the original's does: |det M| > 0.01 and "
          "each diagonal entry of the symmetrised M above 0.25",
          "[kernels][sphysics][quick]") {
  using M2 = Eigen::Matrix2d;
  CHECK(gradient_correction_applies(M2::Identity().eval()));
  // The first particle the earlier test (|det M| > 1e-6 max|M|^2) corrected and the original
  // did not: M22 = 0.2498.
  CHECK_FALSE(gradient_correction_applies((M2() << 1.0, 0.0, 0.0, 0.2498).finished()));
  CHECK(gradient_correction_applies((M2() << 1.0, 0.0, 0.0, 0.2502).finished()));
  // Diagonals fine, determinant not: 0.3 * 0.3 - 0.29 * 0.29 = 0.0059.
  CHECK_FALSE(gradient_correction_applies((M2() << 0.3, 0.29, 0.29, 0.3).finished()));
  CHECK(gradient_correction_applies(Eigen::Matrix3d::Identity().eval()));
  CHECK_FALSE(
      gradient_correction_applies((Eigen::Matrix3d() << 1, 0, 0, 0, 1, 0, 0, 0, 0.2).finished()));
}

TEST_CASE(
    "Divergence of a linear velocity field: close on a lattice, exact with gradient correction",
    "[kernels][interactions][quick]") {
  const double regular = linear_divergence_error<false>(0.0);
  const double disordered = linear_divergence_error<false>(0.25);
  const double corrected = linear_divergence_error<true>(0.25);
  UNSCOPED_INFO("relative errors: lattice " << regular << ", disordered " << disordered
                                            << ", corrected " << corrected);
  // On the square lattice the error is the kernel's discrete second moment against the
  // continuum's: -sum_j V_j F(r) r_x^2 (the same for z) differs from 1.
  const double dx = 1.0 / 40, h = 1.3 * dx;
  const kernels::Wendland<2> kernel(h);
  double moment = 0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) {
      const double r = std::hypot(i, j) * dx;
      if (r > 0 && r < 2 * h) moment -= dx * dx * kernel.grad_factor(r) * (i * dx) * (i * dx);
    }
  CHECK(regular == Catch::Approx(std::fabs(1.0 - moment)).margin(1e-9));
  CHECK(disordered > 0.05); // SPH's inconsistency on a disordered arrangement
  CHECK(corrected < 1e-9);  // Bonet & Lok: exact for linear fields
}

TEST_CASE("Particle shifting (5.66-5.69) evens out a disordered periodic lattice",
          "[shifting][quick]") {
  const int n = 30;
  const double dx = 1.0 / n, h = 1.3 * dx;
  ParticleState<2> s = lattice(n, 0.25, 11);
  Phase water;
  water.B = 1e5;
  PhaseTable phases({water});
  for (std::size_t i = 0; i < s.size(); ++i) {
    s.v[0][i] = 1.0; // uniform translation: |u| sets the diffusion coefficient, and the
    s.v[1][i] = 0.0; // Taylor correction of a uniform field is zero
    s.p[i] = 0.0;
    s.cs[i] = 10.0;
  }
  CellList<2> cells;
  cells.configure(2 * h, {true, true}, {0, 0}, {1, 1});
  const kernels::Wendland<2> kernel(h);
  ShiftingScratch scratch;
  Params::Shifting options;
  options.low_velocity_floor = 0.001;
  auto spread = [&]() {
    cells.rebuild(s);
    shift_particles<2>(s, cells, kernel, phases, options, 0.0, scratch,
                       free_surface_threshold(2, 0)); // measure
    double mean = 0, var = 0;
    for (double c : scratch.concentration)
      mean += c;
    mean /= double(s.size());
    for (double c : scratch.concentration)
      var += (c - mean) * (c - mean);
    return std::sqrt(var / double(s.size())) / mean;
  };
  const double before = spread();
  for (int step = 0; step < 40; ++step) {
    cells.rebuild(s);
    shift_particles<2>(s, cells, kernel, phases, options, 2e-3, scratch,
                       free_surface_threshold(2, 0));
    for (int d = 0; d < 2; ++d)
      for (auto& x : s.x[d])
        x = x - std::floor(x); // periodic wrap
  }
  const double after = spread();
  UNSCOPED_INFO("relative spread of the concentration: " << before << " -> " << after);
  CHECK(after < 0.5 * before);
  for (std::size_t i = 0; i < s.size(); ++i)
    CHECK(s.v[0][i] == Catch::Approx(1.0).margin(1e-12));
}

// The shifting tests' setting: a periodic unit square of water on a 30 x 30 lattice.
struct PeriodicWaterSquare {
  static constexpr int n = 30;
  const double dx = 1.0 / n, h = 1.3 * dx;
  const kernels::Wendland<2> kernel{h};
  const PhaseTable phases{{water()}};
  CellList<2> cells;
  PeriodicWaterSquare() { cells.configure(2 * h, {true, true}, {0, 0}, {1, 1}); }
  static Phase water() {
    Phase p;
    p.B = 1e5;
    return p;
  }
};

// Every other row of a lattice slid by dx/4: each particle sees the same C (the rows mirror
// each other), so the thesis's difference gradient 5.69 is zero, yet the neighbourhoods have
// lost their point symmetry and a uniform pressure would push the rows (sum V_j grad W != 0),
// as on the strained lattice at a Taylor-Green hyperbolic point. Lind's sum gradient moves
// the rows back to a symmetric stacking (offset 0 or dx/2).
TEST_CASE("Shifting with the sum gradient repairs a slid lattice the difference form cannot see",
          "[shifting][quick]") {
  const PeriodicWaterSquare square;
  const int n = square.n;
  const double dx = square.dx;
  const auto& kernel = square.kernel;
  const auto& phases = square.phases;
  CellList<2> cells = square.cells;
  auto offset_left = [&](bool gradient_sum) {
    ParticleState<2> s = lattice(n, 0.0, 1);
    for (std::size_t k = 0; k < s.size(); ++k)
      if (s.id[k] % 2 == 1) s.x[0][k] += 0.25 * dx; // odd rows (constant z)
    Params::Shifting options;
    options.low_velocity_floor = 0.2;
    options.gradient_sum = gradient_sum;
    ShiftingScratch scratch;
    for (int step = 0; step < 200; ++step) {
      cells.rebuild(s);
      shift_particles<2>(s, cells, kernel, phases, options, 0.0, scratch,
                         free_surface_threshold(2, 0));
      for (auto& x : s.x[0])
        x = x - std::floor(x);
    }
    // Slide of the odd rows against the even ones, as a distance from a symmetric stacking.
    double slide[2] = {0, 0};
    for (std::size_t k = 0; k < s.size(); ++k) {
      const double site = (double(s.id[k] / n) + 0.5) * dx; // lattice(): id = i n + j, x = i
      double d = s.x[0][k] - site;
      d -= std::round(d); // periodic
      slide[s.id[k] % 2] += d / (0.5 * double(s.size()));
    }
    const double offset = std::abs(slide[1] - slide[0]);
    return std::min(offset, std::abs(offset - 0.5 * dx)) / (0.25 * dx);
  };
  const double with_difference = offset_left(false), with_sum = offset_left(true);
  UNSCOPED_INFO("slide left (1 = dx/4): difference " << with_difference << ", sum " << with_sum);
  CHECK(with_difference == Catch::Approx(1.0).margin(1e-6));
  CHECK(with_sum < 0.2);
}

TEST_CASE("No-penetration force 5.86 between phases, and a reservoir phase's fixed pressure",
          "[interface][quick]") {
  const double h = 0.01, r = 0.5 * h;
  ParticleState<2> s;
  s.resize(2);
  for (std::size_t i = 0; i < 2; ++i) {
    s.x[0][i] = 0.5 + (i == 0 ? 0.0 : r);
    s.x[1][i] = 0.5;
    s.v[0][i] = s.v[1][i] = 0.0;
    s.rho[i] = 1000.0;
    s.mass[i] = 0.1;
    s.p[i] = 0.0;
    s.cs[i] = 10.0;
    s.kind[i] = kFluid;
    s.id[i] = static_cast<std::int64_t>(i);
  }
  s.phase[0] = 0;
  s.phase[1] = 1;
  for (auto& component : s.surface_stress)
    component.clear(); // no surface tension
  Phase water, air;
  water.B = air.B = 1e5;
  water.viscosity = air.viscosity = 0.0;
  PhaseTable phases({water, air});
  CellList<2> cells;
  cells.configure(2 * h, {false, false}, {0, 0}, {1, 1});
  cells.rebuild(s);
  const kernels::Wendland<2> kernel(h);
  const double xi = 1e-3;
  compute_rates<2, kernels::Wendland<2>, ViscosityModel::Artificial, ContinuityForm::Multiphase,
                false>(s, cells, kernel, phases, true);
  add_interface_forces<2, kernels::Wendland<2>, false>(s, cells, kernel, xi);
  // P_d = h / r = 2: f = xi (2^6 - 2^4) (x_i - x_j) / (r^2 m_i), pushing the particles apart.
  const std::size_t left = s.x[0][0] < s.x[0][1] ? 0 : 1, right = 1 - left;
  const double expected = xi * (64.0 - 16.0) * r / (r * r * 0.1);
  CHECK(s.acc[0][left] == Catch::Approx(-expected).epsilon(1e-12));
  CHECK(s.acc[0][right] == Catch::Approx(expected).epsilon(1e-12));
  // Same phase: no force.
  s.phase[left] = s.phase[right];
  compute_rates<2, kernels::Wendland<2>, ViscosityModel::Artificial, ContinuityForm::Multiphase,
                false>(s, cells, kernel, phases, true);
  add_interface_forces<2, kernels::Wendland<2>, false>(s, cells, kernel, xi);
  CHECK(s.acc[0][left] == 0.0);

  Phase reservoir = air;
  reservoir.reservoir = true;
  reservoir.reservoir_pressure = 253312.5;
  CHECK(eos_pressure(reservoir, 1.0) == 253312.5);
  CHECK(eos_pressure(reservoir, 5.0) == 253312.5);
}

// shifting.max_shift bounds each step's shift (the schema's demonstration option: one entry
// in parameter_keys.cpp, one member in params.hpp, its use in particle_shifting.hpp).
TEST_CASE("Shifting moves no particle further than max_shift h in a step", "[shifting][quick]") {
  const PeriodicWaterSquare square;
  const int n = square.n;
  const double h = square.h;
  const auto& kernel = square.kernel;
  const auto& phases = square.phases;
  CellList<2> cells = square.cells;
  const auto largest_step = [&](double max_shift) {
    ParticleState<2> s = lattice(n, 0.3, 7); // a disturbed lattice: large grad C
    const ParticleState<2> before = s;
    Params::Shifting options;
    options.low_velocity_floor = 0.5;
    options.gradient_sum = true;
    options.max_shift = max_shift;
    ShiftingScratch scratch;
    cells.rebuild(s);
    shift_particles<2>(s, cells, kernel, phases, options, 0.0, scratch,
                       free_surface_threshold(2, 0));
    double largest = 0;
    for (std::size_t k = 0; k < s.size(); ++k) {
      std::size_t j = 0;
      while (before.id[j] != s.id[k])
        ++j;
      largest =
          std::max(largest, std::hypot(s.x[0][k] - before.x[0][j], s.x[1][k] - before.x[1][j]));
    }
    return largest / h;
  };
  const double free = largest_step(1.0), capped = largest_step(0.01);
  UNSCOPED_INFO("largest shift: " << free << " h uncapped, " << capped << " h capped at 0.01 h");
  CHECK(free > 0.02);
  CHECK(capped <= 0.01 * (1 + 1e-12));
  CHECK(capped > 0.0099);
}

namespace {

// A jittered 3-D block of fluid (and, when `walls`, a floor of boundary particles) with random
// velocities, densities and two phases, the rates' inputs all set.
ParticleState<3> stirred_block(int n, bool walls, unsigned seed) {
  ParticleState<3> s;
  const int layers = walls ? n + 2 : n;
  s.resize(static_cast<std::size_t>(n * n * layers));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double dx = 1.0 / n;
  std::size_t k = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < layers; ++c, ++k) {
        s.x[0][k] = (a + 0.5 + 0.2 * u(rng)) * dx;
        s.x[1][k] = (b + 0.5 + 0.2 * u(rng)) * dx;
        s.x[2][k] = (c + 0.5 + 0.2 * u(rng)) * dx;
        for (int d = 0; d < 3; ++d)
          s.v[d][k] = 0.1 * u(rng);
        s.rho[k] = 1000.0 * (1.0 + 0.01 * u(rng));
        s.p[k] = 1e3 * u(rng);
        s.cs[k] = 20.0 * (1.0 + 0.1 * u(rng));
        s.mass[k] = 1000.0 * dx * dx * dx * (1.0 + 0.05 * u(rng));
        s.phase[k] = (a + b) % 2;
        s.kind[k] = walls && c < 2 ? kFixedBoundary : kFluid;
        s.id[k] = static_cast<std::int64_t>(k);
      }
  return s;
}

template <ViscosityModel Visc, ContinuityForm Cont>
void check_pair_once_against_gather(bool walls) {
  const int n = 12;
  const double h = 1.3 / n;
  ParticleState<3> once = stirred_block(n, walls, 11);
  Phase melt, gas;
  melt.B = gas.B = 1e5;
  melt.viscosity_model = gas.viscosity_model = Visc;
  melt.viscosity = Visc == ViscosityModel::Artificial ? 0.1 : 1e-3;
  gas.viscosity = Visc == ViscosityModel::Artificial ? 0.3 : 2e-3;
  PhaseTable phases({melt, gas});
  CellList<3> cells;
  cells.configure(2 * h, {false, false, false}, {0, 0, 0}, {1, 1, 1});
  cells.rebuild(once);
  ParticleState<3> gathered = once;
  // The gather sweep runs with the kernel correction; with L = I it is the plain gradient.
  for (std::size_t i = 0; i < gathered.size(); ++i)
    for (int k = 0; k < 9; ++k)
      gathered.correction[k][i] = k % 4 == 0 ? 1.0 : 0.0;
  const kernels::Wendland<3> kernel(h);
  const RateSummary a =
      compute_rates<3, kernels::Wendland<3>, Visc, Cont, false>(once, cells, kernel, phases, true);
  const RateSummary b = compute_rates<3, kernels::Wendland<3>, Visc, Cont, true>(
      gathered, cells, kernel, phases, true);
  CHECK(a.pair_count == b.pair_count);
  CHECK(a.max_visc_rate == Catch::Approx(b.max_visc_rate).epsilon(1e-14));
  // The two sweeps add the same terms in another order: they agree to rounding, relative to
  // the largest magnitude of each field.
  const auto largest = [&](const std::vector<double>& f) {
    double m = 0;
    for (double x : f)
      m = std::max(m, std::fabs(x));
    return m;
  };
  double worst = 0;
  const auto compare = [&](const std::vector<double>& x, const std::vector<double>& y) {
    const double scale = std::max(largest(y), 1e-300);
    for (std::size_t i = 0; i < x.size(); ++i)
      worst = std::max(worst, std::fabs(x[i] - y[i]) / scale);
  };
  for (int d = 0; d < 3; ++d) {
    compare(once.acc[d], gathered.acc[d]);
    compare(once.xsph[d], gathered.xsph[d]);
  }
  compare(once.drho, gathered.drho);
  compare(once.visc_rate, gathered.visc_rate);
  CHECK(worst < 1e-12);
  CHECK(once.neighbour_count == gathered.neighbour_count);
  if (!walls) {
    // Each pair's momentum terms are equal and opposite: sum m_i a_i vanishes to rounding.
    double total[3] = {}, magnitude = 0;
    for (std::size_t i = 0; i < once.size(); ++i)
      for (int d = 0; d < 3; ++d) {
        total[d] += once.mass[i] * once.acc[d][i];
        magnitude += std::fabs(once.mass[i] * once.acc[d][i]);
      }
    for (int d = 0; d < 3; ++d)
      CHECK(std::fabs(total[d]) < 1e-13 * magnitude);
  }
}

} // namespace

TEST_CASE("Pair-once rates match the gather sweep and conserve momentum", "[rates][quick]") {
  check_pair_once_against_gather<ViscosityModel::Artificial, ContinuityForm::Standard>(false);
  check_pair_once_against_gather<ViscosityModel::Artificial, ContinuityForm::Standard>(true);
  check_pair_once_against_gather<ViscosityModel::Laminar, ContinuityForm::Multiphase>(false);
  check_pair_once_against_gather<ViscosityModel::Laminar, ContinuityForm::Multiphase>(true);
}

TEST_CASE("The pair-once schedule covers every cell once and orders tiles that share particles",
          "[rates][quick]") {
  // One particle per cell, so a forward range of particles is a range of cells. Periodic,
  // the tile counts are 3 (odd, with left-over layers), 1 and 2; walled, 4, 2 and 2 or more,
  // with partial last tiles.
  constexpr long W = CellList<3>::kTileCells;
  for (const bool periodic : {false, true}) {
    const double cell = 0.1;
    const std::array<long, 3> count{3 * W + 3, W + 3, 2 * W};
    ParticleState<3> s;
    s.resize(static_cast<std::size_t>(count[0] * count[1] * count[2]));
    std::size_t k = 0;
    for (long c = 0; c < count[2]; ++c)
      for (long b = 0; b < count[1]; ++b)
        for (long a = 0; a < count[0]; ++a, ++k) {
          s.x[0][k] = (a + 0.5) * cell, s.x[1][k] = (b + 0.5) * cell, s.x[2][k] = (c + 0.5) * cell;
          s.kind[k] = kFluid, s.id[k] = static_cast<std::int64_t>(k);
        }
    // One empty cell, whose tile still runs.
    s.kind[17] = kInactive;
    CellList<3> cells;
    const std::array<double, 3> hi{count[0] * cell, count[1] * cell, count[2] * cell};
    cells.configure(2 * cell, {periodic, periodic, periodic}, {0, 0, 0}, hi);
    cells.rebuild(s);
    if (!periodic) REQUIRE(cells.total_cells() >= count[0] * count[1] * count[2]);
    const auto& plan = cells.pair_once_schedule();
    const std::size_t tiles = plan.tiles();
    if (periodic)
      CHECK(tiles == 3u * 1u * 2u);
    else
      CHECK(tiles >= 4u * 2u * 2u); // (the walled grid may add a layer of cells)
    std::vector<int> seen(static_cast<std::size_t>(cells.total_cells()), 0);
    // reached_by[p]: the tiles whose cells' forward ranges reach particle p.
    std::vector<std::vector<std::size_t>> reached_by(s.size());
    for (std::size_t t = 0; t < tiles; ++t) {
      for (std::uint32_t m = plan.pred_begin[t]; m < plan.pred_begin[t + 1]; ++m)
        CHECK(plan.predecessors[m] < t);
      for (std::uint32_t m = plan.tile_begin[t]; m < plan.tile_begin[t + 1]; ++m) {
        const long c = plan.cells[m];
        seen[static_cast<std::size_t>(c)]++;
        CHECK(cells.cell_begin(c) != cells.cell_end(c));
        CellList<3>::NeighbourRange ranges[CellList<3>::kMaxRanges];
        const int nranges = cells.forward_neighbours(c, ranges);
        for (int r = 0; r < nranges; ++r)
          for (std::uint32_t p = ranges[r].begin; p < ranges[r].end; ++p)
            if (reached_by[p].empty() || reached_by[p].back() != t) reached_by[p].push_back(t);
      }
    }
    for (long c = 0; c < cells.total_cells(); ++c)
      CHECK(seen[static_cast<std::size_t>(c)] ==
            (cells.cell_begin(c) != cells.cell_end(c) ? 1 : 0));
    // Two tiles that reach one particle never run at once: the later waits for the earlier.
    const auto waits_for = [&](std::size_t later, std::size_t earlier) {
      for (std::uint32_t m = plan.pred_begin[later]; m < plan.pred_begin[later + 1]; ++m)
        if (plan.predecessors[m] == earlier) return true;
      return false;
    };
    std::size_t shared = 0;
    for (const auto& by : reached_by)
      for (std::size_t a = 0; a < by.size(); ++a)
        for (std::size_t b = a + 1; b < by.size(); ++b, ++shared)
          CHECK(waits_for(std::max(by[a], by[b]), std::min(by[a], by[b])));
    CHECK(shared > 0);
  }
}

// The pair-once shifting and interface forces add each pair to both sides; here their sums are
// set against a direct sum over every pair, written out from 5.68-5.69 (and the Taylor
// gradients), 5.64 and 5.86, on a jittered two-phase lattice with a wall row, random
// velocities, densities and surface stresses. Only the order of the sums differs: 1e-10.
// The 3-D shifting runs its pair terms vectorised (kShiftingSimd), each lane with partial
// sums; it must still equal the direct sum over every pair, in both gradient forms, with walls
// and a second phase, and in float.
namespace {
template <class Real> void check_shifting_3d(bool gradient_sum) {
  const int n = 14;
  const double dx = 1.0 / n, h = 1.3 * dx, support2 = 4.0 * h * h;
  ParticleState<3, Real> s;
  s.resize(static_cast<std::size_t>(n * n * n));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c) {
        const std::size_t i = static_cast<std::size_t>((a * n + b) * n + c);
        const double x[3] = {(a + 0.5 + 0.2 * u(rng)) * dx, (b + 0.5 + 0.2 * u(rng)) * dx,
                             (c + 0.5 + 0.2 * u(rng)) * dx};
        for (int d = 0; d < 3; ++d)
          s.x[d][i] = x[d], s.v[d][i] = Real(u(rng));
        const double rx = x[0] - 0.5, ry = x[1] - 0.5, rz = x[2] - 0.55;
        s.phase[i] = rx * rx + ry * ry + rz * rz < 0.25 * 0.25 ? 1 : 0; // a gas ball
        s.rho[i] = Real((s.phase[i] == 1 ? 1.9 : 1000.0) * (1.0 + 0.01 * u(rng)));
        s.mass[i] = Real((s.phase[i] == 1 ? 1.9 : 1000.0) * dx * dx * dx);
        s.kind[i] = c == 0 ? kFixedBoundary : kFluid; // the bottom layer a wall
        s.p[i] = 0, s.cs[i] = 10;
        s.id[i] = static_cast<std::int64_t>(i);
      }
  Phase water, gas;
  water.B = gas.B = 1e5;
  water.rho0 = 1000.0, gas.rho0 = 1.9;
  PhaseTable phases({water, gas});
  CellList<3> cells;
  cells.configure(2 * h, {false, false, false}, {0, 0, 0}, {1, 1, 1});
  cells.rebuild(s);
  const kernels::Wendland<3, Real> kernel{Real(h)};
  Params::Shifting options;
  options.taylor_correction = true;
  options.gradient_sum = gradient_sum;
  ShiftingScratch scratch;
  const ParticleState<3, Real> before = s;
  shift_particles<3>(s, cells, kernel, phases, options, 1e-4, scratch,
                     free_surface_threshold(3, 0));
  s = before;
  const std::size_t count = s.size();
  const auto volume = [&](std::size_t i) { return double(s.mass[i]) / double(s.rho[i]); };
  const auto pairs_of = [&](std::size_t i, auto&& f) {
    for (std::size_t j = 0; j < count; ++j) {
      double d[3], r2 = 0;
      for (int a = 0; a < 3; ++a)
        d[a] = s.x[a][i] - s.x[a][j], r2 += d[a] * d[a];
      if (j != i && r2 < support2 && r2 >= 1e-18) f(j, d, r2);
    }
  };
  // float separations and kernel values: agreement to float's precision
  const double tolerance = std::is_same_v<Real, float> ? 2e-5 : 1e-10;
  int checked = 0, taylor_pairs = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (s.kind[i] != kFluid) continue;
    double c = volume(i) * double(kernel.w(0)), divergence = 0.0;
    pairs_of(i, [&](std::size_t j, const double*, double r2) {
      const double r = std::sqrt(r2);
      c += volume(j) * double(kernel.w(Real(r)));
      if (s.kind[j] != kFluid || s.phase[j] == s.phase[i])
        divergence -= volume(j) * double(kernel.grad_factor(Real(r))) * r2;
    });
    CHECK(scratch.concentration[i] == Catch::Approx(c).epsilon(tolerance));
    CHECK(scratch.divergence[i] == Catch::Approx(divergence).epsilon(tolerance).margin(tolerance));
    double g[18] = {}, scale[18] = {}; // grad C, grad C_own, grad rho, grad v ([b][a])
    pairs_of(i, [&](std::size_t j, const double* d, double r2) {
      const double f = volume(j) * double(kernel.grad_factor(Real(std::sqrt(r2))));
      const bool own = s.kind[j] == kFluid && s.phase[j] == s.phase[i];
      const double dc = gradient_sum ? 1.0 : scratch.concentration[j] - scratch.concentration[i];
      taylor_pairs += own;
      for (int a = 0; a < 3; ++a) {
        g[a] += dc * f * d[a], scale[a] += std::fabs(dc * f * d[a]);
        if (own || s.kind[j] != kFluid) g[3 + a] += f * d[a], scale[3 + a] += std::fabs(f * d[a]);
        if (own) {
          const double drho = double(s.rho[j]) - double(s.rho[i]);
          g[6 + a] += drho * f * d[a], scale[6 + a] += std::fabs(drho * f * d[a]);
          for (int b = 0; b < 3; ++b) {
            const double dv = double(s.v[b][j]) - double(s.v[b][i]);
            g[9 + b * 3 + a] += dv * f * d[a], scale[9 + b * 3 + a] += std::fabs(dv * f * d[a]);
          }
        }
      }
    });
    for (int k = 0; k < 18; ++k) // (relative to the sum of the terms' magnitudes)
      CHECK(scratch.gradients[i * 18 + static_cast<std::size_t>(k)] ==
            Catch::Approx(g[k]).margin(tolerance * (scale[k] + 1e-12)));
    ++checked;
  }
  CHECK(checked > 2000);
  CHECK(taylor_pairs > 50000);
}
} // namespace

TEST_CASE("Shifting in 3-D, its pair terms vectorised, equals a direct sum over every pair",
          "[shifting][quick]") {
  SECTION("difference form, double") {
    check_shifting_3d<double>(false);
  }
  SECTION("sum form, double") {
    check_shifting_3d<double>(true);
  }
  SECTION("difference form, float") {
    check_shifting_3d<float>(false);
  }
}

TEST_CASE("Pair-once shifting sums and interface forces equal a direct sum over every pair",
          "[shifting][interface][quick]") {
  const int n = 24;
  const double dx = 1.0 / n, h = 1.3 * dx, support2 = 4.0 * h * h;
  ParticleState<2> s = lattice(n, 0.2, 5);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& component : s.surface_stress)
    component.assign(s.size(), 0.0);
  s.on_interface.assign(s.size(), 0);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double rx = s.x[0][i] - 0.5, ry = s.x[1][i] - 0.55;
    s.phase[i] = rx * rx + ry * ry < 0.2 * 0.2 ? 1 : 0; // a gas disc in the water
    s.rho[i] = (s.phase[i] == 1 ? 1.9 : 1000.0) * (1.0 + 0.01 * u(rng));
    s.mass[i] = (s.phase[i] == 1 ? 1.9 : 1000.0) * dx * dx;
    s.kind[i] = s.x[1][i] < dx ? kFixedBoundary : kFluid; // the bottom row a wall
    s.v[0][i] = u(rng), s.v[1][i] = u(rng);
    s.p[i] = 0.0, s.cs[i] = 10.0;
    s.on_interface[i] = u(rng) > 0.0;
    for (auto& component : s.surface_stress)
      component[i] = s.on_interface[i] ? u(rng) : 0.0;
  }
  Phase water, gas;
  water.B = gas.B = 1e5;
  water.rho0 = 1000.0, gas.rho0 = 1.9;
  PhaseTable phases({water, gas});
  CellList<2> cells;
  cells.configure(2 * h, {false, false}, {0, 0}, {1, 1});
  cells.rebuild(s);
  const kernels::Wendland<2> kernel(h);
  const std::size_t count = s.size();
  const auto volume = [&](std::size_t i) { return s.mass[i] / s.rho[i]; };
  const auto pairs_of = [&](std::size_t i, auto&& f) {
    for (std::size_t j = 0; j < count; ++j) {
      const double d[2] = {s.x[0][i] - s.x[0][j], s.x[1][i] - s.x[1][j]};
      const double r2 = d[0] * d[0] + d[1] * d[1];
      if (j != i && r2 < support2 && r2 >= 1e-18) f(j, d, r2);
    }
  };

  SECTION("shifting: C, the divergence of position and the four gradients") {
    Params::Shifting options;
    options.taylor_correction = true;
    ShiftingScratch scratch;
    const ParticleState<2> before = s;
    shift_particles<2>(s, cells, kernel, phases, options, 1e-4, scratch,
                       free_surface_threshold(2, 0));
    s = before;
    int checked = 0;
    for (std::size_t i = 0; i < count; ++i) {
      if (s.kind[i] != kFluid) continue;
      double c = volume(i) * kernel.w(0.0), divergence = 0.0;
      pairs_of(i, [&](std::size_t j, const double*, double r2) {
        c += volume(j) * kernel.w(std::sqrt(r2));
        if (s.kind[j] != kFluid || s.phase[j] == s.phase[i])
          divergence -= volume(j) * kernel.grad_factor(std::sqrt(r2)) * r2;
      });
      CHECK(scratch.concentration[i] == Catch::Approx(c).epsilon(1e-10));
      CHECK(scratch.divergence[i] == Catch::Approx(divergence).epsilon(1e-10).margin(1e-10));
      // grad C, grad C_own, grad rho, grad v ([b][a]): 3 Dim + Dim^2 per particle
      double g[10] = {};
      pairs_of(i, [&](std::size_t j, const double* d, double r2) {
        const double f = volume(j) * kernel.grad_factor(std::sqrt(r2));
        const bool own = s.kind[j] == kFluid && s.phase[j] == s.phase[i];
        for (int a = 0; a < 2; ++a) {
          g[a] += (scratch.concentration[j] - scratch.concentration[i]) * f * d[a];
          if (own || s.kind[j] != kFluid) g[2 + a] += f * d[a];
          if (own) {
            g[4 + a] += (s.rho[j] - s.rho[i]) * f * d[a];
            for (int b = 0; b < 2; ++b)
              g[6 + b * 2 + a] += (s.v[b][j] - s.v[b][i]) * f * d[a];
          }
        }
      });
      for (int k = 0; k < 10; ++k)
        CHECK(scratch.gradients[i * 10 + static_cast<std::size_t>(k)] ==
              Catch::Approx(g[k]).epsilon(1e-10).margin(1e-9 * (std::fabs(g[k]) + 1e-3)));
      ++checked;
    }
    CHECK(checked > 400);
  }

  SECTION("interface forces: 5.64 and 5.86 on the fluid particles of mixed cells") {
    const double xi = 1e-6;
    for (int d = 0; d < 2; ++d)
      s.acc[d].assign(count, 0.0);
    add_interface_forces<2, kernels::Wendland<2>, false>(s, cells, kernel, xi);
    int received = 0;
    for (std::size_t i = 0; i < count; ++i) {
      // the gather form's rule: fluid, in a cell whose neighbourhood holds two phases (the
      // rebuild sorted the particles by cell)
      long cell = 0;
      for (long c = 0; c < cells.total_cells(); ++c)
        if (i >= cells.cell_begin(c) && i < cells.cell_end(c)) cell = c;
      const bool mixed = std::popcount(cells.neighbourhood_phases(cell)) > 1;
      double acc[2] = {};
      if (s.kind[i] == kFluid && mixed) {
        ++received;
        pairs_of(i, [&](std::size_t j, const double* d, double r2) {
          if (s.on_interface[i] || s.on_interface[j]) {
            const double F = kernel.grad_factor(std::sqrt(r2));
            for (int a = 0; a < 2; ++a)
              for (int b = 0; b < 2; ++b)
                acc[a] += s.mass[j] / (s.rho[i] * s.rho[j]) *
                          (s.surface_stress[a * 2 + b][i] + s.surface_stress[a * 2 + b][j]) * F *
                          d[b];
          }
          if (s.phase[j] != s.phase[i] && r2 < h * h) {
            const double pd2 = h * h / r2, pd4 = pd2 * pd2;
            for (int a = 0; a < 2; ++a)
              acc[a] += xi * (pd4 * pd2 - pd4) / (r2 * s.mass[i]) * d[a];
          }
        });
      }
      for (int a = 0; a < 2; ++a)
        CHECK(s.acc[a][i] == Catch::Approx(acc[a]).epsilon(1e-10).margin(1e-10));
    }
    CHECK(received > 100);
  }

  SECTION("interface forces in the rates pass's sweep: the pass of their own's sums, bit for bit") {
    // The solver adds the terms from the rates pass's own pair lists (fluid partners only for a
    // wall particle): the same pairs, met in the same order, so every bit is the same.
    const double xi = 1e-6;
    using Rates = kernels::Wendland<2>;
    // Half the wall of the gas phase: wall-water pairs then carry 5.86 to the water.
    for (std::size_t i = 0; i < count; ++i)
      if (s.kind[i] != kFluid && s.x[0][i] < 0.5) s.phase[i] = 1;
    cells.rebuild(s);
    ParticleState<2> without = s, separate = s, fused = s;
    compute_rates<2, Rates, ViscosityModel::Artificial, ContinuityForm::Multiphase, false>(
        without, cells, kernel, phases, true);
    compute_rates<2, Rates, ViscosityModel::Artificial, ContinuityForm::Multiphase, false>(
        separate, cells, kernel, phases, true);
    add_interface_forces<2, Rates, false>(separate, cells, kernel, xi);
    const InterfaceSweep<2, double> sweep = begin_interface_sweep(fused, cells, xi);
    compute_rates<2, Rates, ViscosityModel::Artificial, ContinuityForm::Multiphase, false>(
        fused, cells, kernel, phases, true,
        static_cast<const ConductionConstants<double>*>(nullptr), false, &sweep);
    finish_interface_sweep(fused, sweep);
    int differ = 0, changed = 0;
    for (std::size_t i = 0; i < count; ++i)
      for (int a = 0; a < 2; ++a) {
        differ += fused.acc[a][i] != separate.acc[a][i];
        changed += fused.acc[a][i] != without.acc[a][i];
      }
    CHECK(differ == 0);
    CHECK(changed > 200);       // (the terms reach the particles near the disc and the wall)
    int other_rates_differ = 0; // (the rest of the pass is untouched)
    for (std::size_t i = 0; i < count; ++i)
      other_rates_differ +=
          fused.drho[i] != separate.drho[i] || fused.xsph[0][i] != separate.xsph[0][i];
    CHECK(other_rates_differ == 0);
  }
}
