// Performance benchmark (DualSPHysics-style counters): particles, neighbours per particle,
// steps/s, particle-steps/s, pair interactions/s, threads and build type; scaling from one
// to all threads and from N to 8N particles. Never asserted in a test.
#include "sph/solver/benchmark.hpp"

#include "gen/case_spec.hpp"
#include "gen/geometry.hpp"
#include "sph/solver/run_input.hpp"
#include "sph/solver/solver.hpp"
#include "sph/solver/test_cases.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <omp.h>
#include <sys/resource.h>
#include <unistd.h>

namespace intusph {

namespace {

#ifdef NDEBUG
constexpr const char* kBuildType = "Release";
#else
constexpr const char* kBuildType = "Debug";
#endif

struct BenchResult {
  std::size_t particles;
  RunSummary summary;
};

BenchResult bench_case(const std::string& yaml, long steps, const std::string& tag) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("intusph-bench-" + tag + "-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "case.yaml";
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    std::fputs(yaml.c_str(), f);
    std::fclose(f);
  }
  gen::CaseSpec spec = gen::read_case(file.string());
  RunInput input;
  input.particles = gen::build_particles(spec);
  input.params = spec.params;
  input.source = file.string();
  RunOptions options;
  options.run_dir = (dir / "run").string();
  fs::create_directories(options.run_dir);
  options.max_steps = steps;
  options.write_vtu = false;
  options.progress = false;
  options.diagnostics_every = 0;
  options.checkpoint_every = 0;
  options.end_time = 1e9;
  options.adaptive_threads = false; // rates quoted at the thread count printed
  BenchResult result{input.particles.size(), run_simulation(std::move(input), options)};
  fs::remove_all(dir);
  return result;
}

void print_row(const char* name, int dim, const BenchResult& r, int threads) {
  const RunSummary& s = r.summary;
  std::printf("%-22s %d-D %9zu %8.1f %9.1f %12.3g %12.3g %3d  %s\n", name, dim, r.particles,
              s.neighbours_per_particle, double(s.steps) / s.wall_seconds,
              s.particle_steps_per_second, s.pairs_per_second, threads, kBuildType);
}

} // namespace

int run_benchmark(bool quick) {
  const int max_threads = omp_get_max_threads();
  const long steps2 = quick ? 20 : 100, steps3 = quick ? 10 : 40;
  std::printf("intusph-sph benchmark: Wendland kernel, h = 1.3 dx, predictor-corrector, double "
              "precision, %s build\n",
              kBuildType);
  std::printf("(pair interactions are counted from both sides: each i-j evaluation once)\n\n");
  std::printf("%-22s %-3s %9s %8s %9s %12s %12s %3s  %s\n", "case", "dim", "particles", "neigh/p",
              "steps/s", "part-steps/s", "pairs/s", "thr", "build");
  const double dx2 = quick ? 0.02 : 0.01, dx3 = quick ? 0.04 : 0.02;
  const auto r2 = bench_case(benchmark_dambreak_yaml(2, dx2), steps2, "2d");
  print_row("dambreak_2d", 2, r2, max_threads);
  const auto r3 = bench_case(benchmark_dambreak_yaml(3, dx3), steps3, "3d");
  print_row("dambreak_3d", 3, r3, max_threads);

  std::printf("\nthread scaling (3-D):\n");
  omp_set_num_threads(1);
  const auto r3_one = bench_case(benchmark_dambreak_yaml(3, dx3), steps3, "3d1");
  print_row("dambreak_3d", 3, r3_one, 1);
  omp_set_num_threads(max_threads);
  std::printf("  speed-up %d threads / 1 thread: %.2fx\n", max_threads,
              r3.summary.particle_steps_per_second / r3_one.summary.particle_steps_per_second);

  std::printf("\nsize scaling (3-D, dx halved: 8x particles):\n");
  const auto r3_big = bench_case(benchmark_dambreak_yaml(3, dx3 / 2), quick ? 3 : 10, "3d8");
  print_row("dambreak_3d (8N)", 3, r3_big, max_threads);
  const double per_step_small = r3.summary.wall_seconds / double(r3.summary.steps);
  const double per_step_big = r3_big.summary.wall_seconds / double(r3_big.summary.steps);
  std::printf("  time per step grows %.2fx for %.2fx particles\n", per_step_big / per_step_small,
              double(r3_big.particles) / double(r3.particles));

  std::printf("\nsurface tension (3-D water-air bubble of thesis Table 6.1, dx/R = %g):\n",
              quick ? 0.25 : 0.1);
  const double dx_bubble = quick ? 0.005 : 0.002;
  const long steps_bubble = quick ? 3 : 10;
  const auto single = bench_case(benchmark_bubble_yaml(dx_bubble, false, 0.0), steps_bubble, "1ph");
  print_row("all water", 3, single, max_threads);
  const auto two = bench_case(benchmark_bubble_yaml(dx_bubble, true, 0.0), steps_bubble, "2ph");
  print_row("water-air, no tension", 3, two, max_threads);
  const auto tension = bench_case(benchmark_bubble_yaml(dx_bubble, true, 0.07), steps_bubble, "st");
  print_row("water-air, tension", 3, tension, max_threads);
  std::printf("  time per step with surface tension: %.2fx the single-phase step, %.2fx the "
              "two-phase step without it\n",
              single.summary.particle_steps_per_second / tension.summary.particle_steps_per_second,
              two.summary.particle_steps_per_second / tension.summary.particle_steps_per_second);

  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  std::printf("\npeak resident memory: %.1f MiB (%.0f bytes per particle of the largest case)\n",
              double(usage.ru_maxrss) / 1024.0,
              double(usage.ru_maxrss) * 1024.0 /
                  double(std::max(r3_big.particles, tension.particles)));
  return 0;
}

} // namespace intusph
