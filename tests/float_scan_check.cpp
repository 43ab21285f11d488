// The float candidate scan (neighbour_loop.hpp: scan_bounds, scan_range_in_float) lists
// exactly the pairs of the double scan, with the same separations, bit for bit.
//
// Built for x86-64-v3, like the solver that runs it (intusph-sph-x86-64-v3), as its own
// executable: the portable test binary has no float scan (kFloatScan is false there), and
// code built for another level must not share one binary's inline functions with it. On a CPU
// without AVX2 and FMA it exits 77 (ctest: skipped).
//
// For every particle of each state, both sweeps (pair-once and gather), Neighbours::gather
// runs with the rates pass's float positions and without them, and the two lists must match
// in length, order, index and every separation. The states: a jittered block over walls; an
// exact lattice whose support 2h = sqrt(12) dx passes through lattice points (pairs on the
// boundary, which float cannot decide); the block 1 km from the origin (a large rounding
// bound); coincident and nearly coincident particles; and a 2-D lattice.
#include "sph/physics/interactions.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>

namespace {

using namespace intusph;

template <int Dim>
ParticleState<Dim> block(int n, double dx, double jitter, double offset, unsigned seed) {
  ParticleState<Dim> s;
  const int layers = n + 2; // the lowest two a wall
  std::size_t count = static_cast<std::size_t>(layers);
  for (int d = 1; d < Dim; ++d)
    count *= static_cast<std::size_t>(n);
  s.resize(count);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t k = 0; k < count; ++k) {
    std::size_t rest = k;
    int layer = 0;
    for (int d = 0; d < Dim; ++d) {
      const int along = d == Dim - 1 ? layers : n;
      const auto a = static_cast<int>(rest % static_cast<std::size_t>(along));
      rest /= static_cast<std::size_t>(along);
      s.x[d][k] = (a + 0.5 + jitter * u(rng)) * dx + (d == 0 ? offset : 0.0);
      if (d == Dim - 1) layer = a;
    }
    for (int d = 0; d < Dim; ++d)
      s.v[d][k] = 0.1 * u(rng);
    s.rho[k] = 1000.0;
    s.p[k] = 1e3 * u(rng);
    s.cs[k] = 20.0;
    s.mass[k] = 1000.0 * std::pow(dx, Dim);
    s.phase[k] = 0;
    s.kind[k] = layer < 2 ? kFixedBoundary : kFluid;
    s.id[k] = static_cast<std::int64_t>(k);
  }
  return s;
}

struct Tally {
  std::size_t lists = 0, pairs = 0, differences = 0;
  bool float_bounds = false;
};

// Both sweeps' lists, with and without the float scan, for every particle of s.
template <int Dim> Tally compare_scans(ParticleState<Dim> s, double h) {
  PhaseTable phases({Phase{}});
  CellList<Dim> cells;
  std::array<bool, Dim> periodic{};
  std::array<double, Dim> zero{};
  cells.configure(2 * h, periodic, zero, zero);
  cells.rebuild(s);
  const kernels::Wendland<Dim> kernel(h);
  // In 3-D the rates pass writes the float positions and their bounds (and leaves them
  // current); in 2-D, where it scans in double, the same functions are called here.
  compute_rates<Dim, kernels::Wendland<Dim>, ViscosityModel::Artificial, ContinuityForm::Standard,
                false>(s, cells, kernel, phases, false);
  if constexpr (Dim == 2) {
    begin_scan_positions(s, cells);
    double largest = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i)
      largest = std::max(largest, write_scan_position(s, i));
    finish_scan_positions(s, cells, 2.0 * h, largest);
  }
  Tally tally;
  tally.float_bounds = s.scan.bounds.usable();
  std::atomic<std::size_t> lists{0}, pairs{0}, differences{0};
  const auto check = [&](std::uint32_t i, const auto& neighbours) {
    thread_local PairList<Dim, double> in_float, in_double;
    const bool fluid_only = s.kind[i] != kFluid;
    neighbours.gather(in_float, fluid_only, &s.scan);
    neighbours.gather(in_double, fluid_only, nullptr);
    bool same = in_float.n == in_double.n;
    const std::size_t n = in_double.n;
    if (same && n > 0) {
      same = std::memcmp(in_float.j.data(), in_double.j.data(), n * sizeof(std::uint32_t)) == 0 &&
             std::memcmp(in_float.r2.data(), in_double.r2.data(), n * sizeof(double)) == 0;
      for (int d = 0; d < Dim; ++d)
        same = same &&
               std::memcmp(in_float.dx[d].data(), in_double.dx[d].data(), n * sizeof(double)) == 0;
    }
    lists += 1, pairs += n, differences += same ? 0 : 1;
  };
  const double support2 = 4.0 * h * h;
  for_each_particle_forward<Dim>(cells, s, support2, check);
  for_each_particle<Dim>(cells, s, support2, check);
  tally.lists = lists, tally.pairs = pairs, tally.differences = differences;
  return tally;
}

int failures = 0;

void report(const char* name, const Tally& t, bool float_expected) {
  const bool ok = t.differences == 0 && t.pairs > 0 && t.float_bounds == float_expected;
  std::printf("%s %s: %zu lists, %zu pairs, %zu differing, float scan %s\n", ok ? "ok  " : "FAIL",
              name, t.lists, t.pairs, t.differences, t.float_bounds ? "on" : "off (double)");
  failures += ok ? 0 : 1;
}

} // namespace

int main() {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  if (!(__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))) {
    std::printf("skipped: this CPU has no AVX2 and FMA (the float scan is not built for it)\n");
    return 77;
  }
#endif
  if (!kFloatScan) {
    std::printf("FAIL: built without the float scan (kFloatScan is false)\n");
    return 1;
  }
  const double dx = 1.0 / 12;
  // Jittered, 1.3 dx: no pair sits on the support.
  report("jittered block over walls, 3-D",
         compare_scans<3>(block<3>(12, dx, 0.2, 0.0, 3), 1.3 * dx), true);
  // An exact lattice with h = sqrt(3) dx: 2h = sqrt(12) dx passes through lattice points.
  report("lattice with pairs on the support, 3-D",
         compare_scans<3>(block<3>(10, dx, 0.0, 0.0, 3), std::sqrt(3.0) * dx), true);
  // The lattice and one particle 50 m away: the rounding bound grows with |x - origin| (to
  // 2e-5 m here), and more candidates go undecided to the double test.
  {
    ParticleState<3> s = block<3>(10, dx, 0.0, 0.0, 3);
    s.x[0][s.size() - 1] = 50.0;
    report("lattice with one particle 50 m out, 3-D", compare_scans<3>(s, std::sqrt(3.0) * dx),
           true);
  }
  // 1 km from the origin (the cell grid's origin follows the particles).
  report("jittered block 1 km out, 3-D",
         compare_scans<3>(block<3>(12, dx, 0.2, 1000.0, 5), 1.3 * dx), true);
  // Coincident and nearly coincident particles (the exact test drops r^2 < 1e-18).
  {
    ParticleState<3> s = block<3>(8, dx, 0.2, 0.0, 7);
    const std::size_t a = s.size() - 1, b = s.size() - 2, c = s.size() - 3;
    for (int d = 0; d < 3; ++d)
      s.x[d][a] = s.x[d][a - 10], s.x[d][b] = s.x[d][b - 10] + (d == 0 ? 5e-10 : 0.0),
      s.x[d][c] = s.x[d][c - 10] + (d == 0 ? 2e-9 : 0.0);
    report("coincident particles, 3-D", compare_scans<3>(s, 1.3 * dx), true);
  }
  report("lattice with pairs on the support, 2-D",
         compare_scans<2>(block<2>(30, dx, 0.0, 0.0, 3), std::sqrt(2.0) * dx), true);
  report("jittered block, 2-D", compare_scans<2>(block<2>(30, dx, 0.25, 0.0, 9), 1.3 * dx), true);
  return failures == 0 ? 0 : 1;
}
