// intusph-sph's driver: the SPHysics main program and step_* routines made legible.
//
// A run reads top to bottom: load the run directory, build the per-phase table and the
// particle state, then loop { step (predictor-corrector or symplectic), clock, outputs,
// density filter, energy, checks }. Dimension is a template parameter of one code path.
#pragma once

#include "sph/parallel/domain_exchange.hpp"
#include "sph/solver/run_input.hpp"

#include <stdexcept>
#include <string>

namespace intusph {

struct RunOptions {
  std::string run_dir;
  bool restart = false;
  bool sphysics_output = false; // PART_nnnn, EPART, DT, ENERGY in the original formats
  int checkpoint_every = 10;    // outputs between checkpoints (0: only at a clean stop)
  int diagnostics_every = 1;    // steps between diagnostics.csv rows
  double end_time = -1;         // overrides params when > 0
  long max_steps = -1;          // stop after this many steps (benchmarks, tests)
  int clock = -1;               // -1 from the run, 0 physical, 1 SPHysics
  bool write_vtu = true;
  bool progress = true;         // progress line when stderr is a terminal
  bool adaptive_threads = true; // fewer threads while fewer are faster (thread_tuner.hpp)
};

struct RunSummary {
  long steps = 0;
  double time = 0;
  double wall_seconds = 0;
  double particle_steps_per_second = 0;
  double pairs_per_second = 0;
  double neighbours_per_particle = 0;
  std::size_t particles = 0;
  bool interrupted = false;
  ExchangeCounters exchange; // this rank's halo and migration traffic (distributed runs)
};

// Runs the simulation; throws InputError for bad input and SimulationError when the run
// breaks down (NaN, particle out of the domain, time step below the floor).
RunSummary run_simulation(RunInput input, const RunOptions& options);

class SimulationError : public std::runtime_error {
public:
  explicit SimulationError(const std::string& message) : std::runtime_error(message) {}
};

} // namespace intusph
