// A run's outputs (replaces SPHysics poute / ini_output / energy and the PART, DT, ENERGY
// files, plus intusph's own): the VTU snapshots and their PVD, diagnostics.csv, bubble.csv,
// summary.json, last_good.vtu, and under --sphysics-output the original's PART_nnnn, EPART,
// DT, ENERGY and sph.out in their formats.
//
// A distributed run (issue 17): each rank writes its piece of every snapshot
// (output/pieces/PART_nnnn_rRRRR.vtu) and rank 0 the .pvtu over them, listed in the PVD;
// the sums of diagnostics.csv, ENERGY and summary.json are combined over the ranks (in rank
// order), and rank 0 writes every other file. The SPHysics files and last_good.vtu are
// written from the state gathered on rank 0.
//
// Every writer takes a const view of the particle state: output never reorders, moves or
// refreshes anything, so a run writes the same trajectory with or without its outputs. The
// fields computed for output (divergence of position, bubble radii) come in ready-made from
// the driver, which computes them on a current cell list.
#pragma once

#include "sph/io/checkpoint.hpp"
#include "sph/io/params.hpp"
#include "sph/io/particles.hpp"
#include "sph/io/vtu_io.hpp"
#include "sph/physics/bubble_gas.hpp"
#include "sph/physics/bubble_tracking.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/time_step.hpp"

#include <array>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace intusph {

// Which outputs a run writes, and where.
struct OutputSelection {
  std::string run_dir;
  bool vtu = true;       // output/PART_nnnn.vtu and particles.pvd
  bool sphysics = false; // sphysics/: PART_nnnn, EPART, DT, ENERGY, sph.out
};

// One step as diagnostics.csv records it.
struct StepRecord {
  long step = 0;
  double time = 0, dt_used = 0;
  DtLimit limit = DtLimit::Initial;
  DtEstimate estimate; // the corrector-stage criteria of the step
  std::uint64_t inserted_particles = 0;
  double inserted_mass = 0;
  long viscous_iterations = 0, thermal_iterations = 0; // the step's implicit CG iterations
  std::vector<double> coating; // bubble-gas runs: the columns after them, in header order
};

// How a run ended, for summary.json.
struct RunEnd {
  std::string reason, message;
  long steps = 0, steps_this_run = 0;
  double time = 0, end_time = 0, last_good_time = 0, wall_seconds = 0;
  std::string extra_json; // members of the run's own ("  \"coating\": {...},\n"), or ""
  // The time-stepping loop alone (wall_seconds adds the final checkpoint and output), its
  // first step (which pays for first touches and warm-up), and the pairs computed, all ranks'.
  double loop_wall_seconds = 0, first_step_wall_seconds = 0;
  std::uint64_t pairs = 0, first_step_pairs = 0;
  int threads = 1;          // --threads (or all cores)
  long steps_below_max = 0; // steps the thread tuner ran on fewer
};

// Physical axis of each solver axis: 2-D runs in the x-z plane, as SPHysics 2-D does.
template <int Dim> constexpr std::array<int, Dim> physical_axes() {
  if constexpr (Dim == 2)
    return {0, 2};
  else
    return {0, 1, 2};
}

// The state in the file layout: rows in id order, 3-D positions (deactivated particles
// are written as fluid, as SPHysics's PART files do).
template <int Dim, class Real> ParticleSet to_particle_set(const ParticleState<Dim, Real>& s);

template <int Dim, class Real = double> class RunOutputs {
public:
  RunOutputs(OutputSelection selection, const Params& prm);

  // Creates the output folders and starts the text files (headers) for a fresh run, or
  // appends to them for a restart (after resume()).
  // Opens the run's files. From scratch (not restart), the snapshots an earlier run left in
  // output/ and sphysics/ are removed first: they are this tool's own, and left beside the
  // new ones a ParaView file-group open would mix the two runs. Returns how many were removed
  // (rank 0; 0 elsewhere).
  std::size_t open(bool restart);

  void snapshot(const ParticleState<Dim, Real>& s,
                const std::vector<double>& divergence_of_position, double surface_threshold,
                double time, int index);
  void bubble_row(const BubbleMeasurement<Dim>& bubble, double time);
  // Bubble-gas runs: bubbles.csv (one row per bubble) and bubble_events.csv.
  void bubbles_rows(const std::vector<BubbleRecord>& bubbles, double time);
  void bubble_events(const std::vector<BubbleEvent>& events);
  void diagnostics_row(const ParticleState<Dim, Real>& s, const StepRecord& step);
  void energy_row(const ParticleState<Dim, Real>& s, double time);
  // A SPHysics PART file (or EPART) and poute's log lines and DT row.
  void sphysics_part(const ParticleState<Dim, Real>& s, const std::string& name, long step,
                     double time, double dt, const DtEstimate& estimate);
  // sphysics/sph.out (when SPHysics output is on) and, by default, stdout.
  void log_line(const std::string& text, bool to_stdout = true);
  // output/last_good.vtu; returns the message's tail naming it, or "" when not written.
  std::string last_good(const ParticleState<Dim, Real>& s, double time) noexcept;
  void summary(const ParticleState<Dim, Real>& s, const RunEnd& end) const;
  void flush();

  // The checkpoint's record of the outputs, and a restart's return to it: later rows of
  // the text files belong to the interrupted continuation and are cut off.
  CheckpointOutputSizes sizes();
  const std::vector<std::pair<double, std::string>>& pvd() const { return pvd_; }
  void resume(const CheckpointOutputSizes& sizes, std::vector<std::pair<double, std::string>> pvd);
  bool written_at(double time) const { return !pvd_.empty() && pvd_.back().first == time; }

  std::filesystem::path run_path() const { return selection_.run_dir; }

private:
  bool root() const; // rank 0 of a distributed run, or the one process
  std::filesystem::path output_dir() const { return run_path() / "output"; }
  std::filesystem::path sphysics_dir() const { return run_path() / "sphysics"; }

  OutputSelection selection_;
  std::string case_name_;
  // The temperature and viscosity fields of a thermal run, in output order, as VTU fields.
  void thermal_fields(const ParticleState<Dim, Real>& s, const std::vector<std::size_t>& by_id,
                      std::vector<double>& temperature, std::vector<double>& viscosity,
                      std::vector<ExtraField>& extra) const;

  bool track_bubble_ = false, thermal_ = false, implicit_ = false, coating_ = false;
  std::vector<double> rho0_;             // per phase
  std::vector<std::string> phase_names_; // per phase id, for the snapshots' field data
  std::array<double, Dim> gravity_{};    // in solver axes
  std::vector<std::pair<double, std::string>> pvd_;
  std::ofstream diagnostics_, sphysics_log_;
};

} // namespace intusph
