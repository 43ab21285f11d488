#include "sph/solver/solver.hpp"

#include "sph/io/error.hpp"
#include "sph/io/material_inputs.hpp"
#include "sph/io/run_outputs.hpp"
#include "sph/io/sphysics_format.hpp"
#include "sph/parallel/domain_exchange.hpp"
#include "sph/parallel/mpi_world.hpp"
#include "sph/parallel/rank_criteria.hpp"
#include "sph/physics/bubble_gas.hpp"
#include "sph/physics/bubble_tracking.hpp"
#include "sph/physics/gas_insertion.hpp"
#include "sph/physics/phase_table.hpp"
#include "sph/physics/time_step.hpp"
#include "sph/solver/breakdown_checks.hpp"
#include "sph/solver/insertion_schedule.hpp"
#include "sph/solver/integrators.hpp"
#include "sph/solver/melt_stages.hpp"
#include "sph/solver/progress.hpp"
#include "sph/solver/rate_pipeline.hpp"
#include "sph/solver/run_checkpoint.hpp"
#include "sph/solver/run_state.hpp"
#include "sph/solver/schedule.hpp"
#include "sph/solver/stop_request.hpp"
#include "sph/solver/thread_tuner.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <omp.h>
#include <unistd.h>

namespace intusph {

namespace fs = std::filesystem;

namespace {

// Real: the precision of the particle fields (params precision), one template for both.
template <int Dim, class Real> class Simulation {
public:
  Simulation(RunInput in, const RunOptions& options)
      : prm_(with_end_time(std::move(in.params), options.end_time)), opt_(options),
        phases_(prm_.phases, prm_.thermal), materials_(load_material_inputs(prm_)),
        s_(state_from_particles<Dim, Real>(std::move(in.particles),
                                           RatePipeline<Dim, Real>::fields_used(prm_), phases_)),
        pipeline_(prm_, phases_, &materials_),
        checks_(prm_, phases_, s_, physical_axes<Dim>(), sphysics_clock(in, options)),
        schedule_(prm_.time, sphysics_clock(in, options)),
        outputs_({options.run_dir, options.write_vtu, options.sphysics_output}, prm_),
        limits_(dt_limits_for(prm_, phases_)), melt_(prm_, phases_, materials_), insertions_(prm_),
        box_(prm_) {
    for (int d = 0; d < Dim; ++d)
      gravity_[d] = prm_.gravity[static_cast<std::size_t>(physical_axes<Dim>()[d])];
    cells_.configure(2.0 * prm_.h, box_.periodic, box_.lower, box_.upper);
    dt_ = prm_.time.dt_initial;
    dbc_interval_ = std::max(1, prm_.boundary.density_update_interval);
    next_id_ = static_cast<std::int64_t>(s_.size());
    if (prm_.bubble_gas.enabled)
      gas_ = std::make_unique<BubbleGas<Dim, Real>>(
          prm_, materials_.conversion ? &*materials_.conversion : nullptr, box_.periodic,
          box_.lower, box_.upper);
  }

  RunSummary run();

private:
  static Params with_end_time(Params prm, double end_time) {
    if (end_time > 0) prm.time.end = end_time;
    return prm;
  }
  static bool sphysics_clock(const RunInput& in, const RunOptions& options) {
    return options.clock >= 0 ? options.clock == 1 : in.sphysics_clock;
  }

  // ---- one step ------------------------------------------------------------------------
  IntegratorContext<Dim> integrator() const {
    return {phases_, gravity_, prm_.xsph_epsilon, dbc_now_, melt_.explicit_conduction()};
  }

  // One force evaluation at time t, with the melt's fields brought to t before it and its
  // pair weights (for this stage's implicit solves) built on the pass's cell list after it.
  void evaluate_rates(double t, bool thermal_stage) {
    melt_.before_rates(s_, t);
    const bool geometry = conduction_rates_ && melt_.conduction_geometry_due(step_, thermal_stage);
    pipeline_.set_conduction(conduction_rates_ ? melt_.rates_conduction() : nullptr);
    pipeline_.set_conduction_geometry(geometry);
    const RateSummary rates = pipeline_.evaluate(s_, cells_, halo());
    if (gas_) pipeline_.visit_kernel([&](const auto& kernel) { gas_->add_traction(s_, kernel); });
    pairs_total_ += rates.pair_count;
    evaluations_++;
    step_visc_max_ = std::max(step_visc_max_, world_.max(rates.max_visc_rate));
    pipeline_.visit_kernel([&](const auto& kernel) {
      melt_.after_rates(s_, cells_, kernel, t, true, thermal_stage, conduction_rates_, geometry);
    });
  }

  // The viscous term uses SPHysics's visc_dt: zeroed at the start of a step and raised by
  // every interaction pass of the step, so the corrector-stage estimate sees both passes.
  // With the implicit viscous step the limits are those of a creeping melt (time_step.hpp).
  DtEstimate estimate_dt() {
    if (melt_.implicit_viscosity()) {
      DtEstimate e = melt_.implicit_dt(s_, gravity_, limits_);
      e.dt_new = std::min(e.dt_new, 1.5 * dt_); // grow by at most half a step each step
      if (!prm_.time.variable_dt) e.dt_new = dt_, e.limit = DtLimit::Fixed;
      return e;
    }
    if (melt_.varying_viscosity()) limits_.laminar_dt = melt_.explicit_laminar_dt(s_);
    const DtCriteria c = criteria_over_ranks(world_, dt_criteria<Dim>(s_, gravity_));
    DtEstimate e = dt_from_criteria(c, step_visc_max_, limits_);
    if (!prm_.time.variable_dt) e.dt_new = dt_, e.limit = DtLimit::Fixed;
    return e;
  }

  void deactivate_escaped(bool mid_step) {
    std::string lines;
    int caught = checks_.deactivate_escaped(s_, phases_, mid_step, [&](std::size_t i) {
      lines += BreakdownChecks<Dim, Real>::escaped_line(s_, i) + "\n";
    });
    if (world_.distributed()) {
      // Rank 0 logs every rank's lines, in rank order.
      lines = world_.gather_text(lines);
      caught = static_cast<int>(world_.sum(static_cast<std::uint64_t>(caught)));
    }
    for (std::size_t at = 0, end; (end = lines.find('\n', at)) != std::string::npos; at = end + 1)
      outputs_.log_line(lines.substr(at, end - at));
    if (caught > 0)
      outputs_.log_line(" Number " + sphysics::list_int(caught) + "  time" +
                        sphysics::list_real4(static_cast<float>(time_)));
  }

  // The implicit viscous step (melt_stages.hpp) on the velocities an update produced.
  using Guess = typename MeltStages<Dim, Real>::Guess;
  void solve_viscous(double dt, Guess from) {
    if (!melt_.implicit_viscosity()) return;
    if (const std::string m = melt_.solve_velocity(s_, dt, from, gravity_); !m.empty())
      fail("step " + std::to_string(step_ + 1) + ": " + m);
  }

  // Predictor (rates at t, then rho, x, v to t + dt/2), corrector pass, final update: SPHysics
  // step_predictor_corrector or step_symplectic. Sets the next step's dt. A melt's viscous
  // term is solved implicitly after each update, its conduction once at the end.
  void step() {
    const double half = 0.5 * dt_;
    step_visc_max_ = 0.0;
    melt_.begin_step();
    conduction_rates_ = melt_.conduction_rates_due(step_, limits_.conduction_dt, dt_);
    deactivate_escaped(false);
    evaluate_rates(time_, false);
    const DtEstimate predicted = estimate_dt();
    save_start_of_step(s_);
    // Hughes & Graham (2009): boundary density is updated every ndt_DBCPerform steps.
    dbc_now_ = ++nstep_dbc_ % dbc_interval_ == 0;
    if (dbc_now_) nstep_dbc_ = 0;
    half_step(s_, integrator(), half);
    solve_viscous(half, Guess::StartOfStep);
    box_.wrap(s_);
    deactivate_escaped(true);
    evaluate_rates(time_ + half, true);
    if (melt_.implicit_viscosity()) melt_.remember_velocities(s_); // the final solve's guess
    if (prm_.time.scheme == TimeScheme::PredictorCorrector) {
      last_estimate_ = estimate_dt();
      predictor_corrector_update(s_, integrator(), half);
      solve_viscous(dt_, Guess::Remembered);
      box_.wrap(s_);
    } else {
      symplectic_update(s_, integrator(), dt_);
      if (melt_.implicit_viscosity()) {
        solve_viscous(dt_, Guess::Remembered);
        symplectic_positions(s_, dt_);
      }
      box_.wrap(s_);
      // SPHysics evaluates the corrector-stage criteria after the final update: the
      // accelerations are those of the corrector pass, the sound speeds the new ones.
      last_estimate_ = estimate_dt();
    }
    if (const std::string m = melt_.solve_temperature(s_, dt_, time_ + dt_); !m.empty())
      fail("step " + std::to_string(step_ + 1) + ": " + m);
    DtEstimate next = next_time_step(predicted, last_estimate_, prm_.time.variable_dt, dt_);
    if (prm_.time.variable_dt) melt_.limit_by_temperature(next, dt_);
    next_dt_ = next.dt_new, next_limit_ = next.limit;
    if (prm_.shifting.enabled) {
      pipeline_.shift(s_, cells_, dt_used_, shifting_scratch_, halo());
      box_.wrap(s_);
    }
    if (halo()) exchange_->migrate(s_, cells_);
    if (melt_.thermal()) melt_.before_rates(s_, time_ + dt_); // walls and fields at t^{n+1}
    if (gas_) bubble_census(time_ + dt_);
  }

  // ---- bubble gas (sph/physics/bubble_gas.hpp) ----------------------------------------------
  // The census on the step's final state; its volume-rate limit shortens the next step.
  void bubble_census(double t) {
    pipeline_.visit_kernel([&](const auto& kernel) { gas_->census(s_, kernel, t); });
    if (const double change = gas_->follow_bubbles(); change != 0) {
      phases_.phase.front().background_pressure = gas_->background();
      for (std::size_t i = 0; i < s_.size(); ++i)
        if (s_.phase[i] == 0) s_.p[i] = static_cast<Real>(double(s_.p[i]) + change);
    }
    const double limit = gas_->take_dt_limit();
    if (prm_.time.variable_dt && limit < next_dt_)
      next_dt_ = limit, next_limit_ = DtLimit::BubbleVolume;
    outputs_.bubble_events(gas_->take_events());
  }

  std::vector<double> coating_columns() const {
    if (!gas_) return {};
    const GasLedger& g = gas_->ledger();
    return {gas_->expansion_ratio(),
            gas_->thickness(),
            double(gas_->bubbles().size()),
            g.in_bubbles,
            g.vented,
            g.converted,
            g.error()};
  }

  std::string coating_json() const {
    if (!gas_) return "";
    const GasLedger& g = gas_->ledger();
    char text[768];
    std::snprintf(text, sizeof text,
                  "  \"coating\": {\"expansion_ratio\": %.9g, \"expansion_ratio_max\": %.9g, "
                  "\"ghost_scale\": %.6g, \"background_pressure_Pa\": %.6g, "
                  "\"thickness_m\": %.9g, \"bubbles\": %zu, \"coalescences\": %ld, \"bursts\": "
                  "%ld, \"gas_kg\": {\"initial\": %.9g, \"nucleated\": %.9g, \"converted\": "
                  "%.9g, \"in_bubbles\": %.9g, \"vented\": %.9g, \"collapsed\": %.9g, "
                  "\"balance_error\": %.3g}},\n",
                  gas_->expansion_ratio(), gas_->expansion_ratio_max(), gas_->ghost_scale(),
                  gas_->background(), gas_->thickness(), gas_->bubbles().size(),
                  gas_->coalescences(), gas_->bursts(), g.initial, g.nucleated, g.converted,
                  g.in_bubbles, g.vented, g.collapsed, g.error());
    return text;
  }

  // ---- distributed run (sph/parallel) ----------------------------------------------------
  DomainExchange<Dim, Real>* halo() { return world_.distributed() ? exchange_.get() : nullptr; }

  // Runs f() on rank 0 with every particle gathered there (the rare operations that need
  // the whole set), then gives the particles back to their owners.
  template <class F> void on_whole_set(F&& f) {
    if (!world_.distributed()) return f();
    exchange_->gather(s_);
    cells_.release_bounds();
    if (world_.root()) f();
    exchange_->scatter(s_);
  }

  std::size_t global_particles() const {
    return static_cast<std::size_t>(world_.sum(static_cast<std::uint64_t>(s_.size())));
  }

  void insert_gas_due() {
    if (!insertions_.due(time_)) return;
    // A distributed run inserts on rank 0, with every particle there, from the same seeded
    // generator: the run does not depend on the rank count.
    on_whole_set([&] {
      for (std::size_t k = 0; k < prm_.insertions.size(); ++k)
        pipeline_.visit_kernel([&](const auto& kernel) {
          return insert_gas<Dim>(s_, cells_, phases_, kernel, prm_.continuity, prm_.insertions[k],
                                 prm_.spacing, time_, insertions_.states()[k], next_id_);
        });
    });
    if (!world_.distributed()) return;
    insertions_.share(world_, next_id_);
    global_particles_ = global_particles();
  }

  // ---- outputs ---------------------------------------------------------------------------
  // The fields the outputs show that need neighbours (divergence of position, bubble radii),
  // each on a fresh cell list. The run does not depend on them: every pass sorts the
  // particles afresh (by cell, then id), so a run is the same with or without VTU output.
  void snapshot(int index, bool with_bubble_row = true) {
    if (opt_.write_vtu) {
      pipeline_.divergence_of_position(s_, cells_, scratch_, halo());
      outputs_.snapshot(s_, scratch_, free_surface_threshold(Dim, prm_.free_surface_threshold),
                        time_, index);
    }
    if (gas_) outputs_.bubbles_rows(gas_->bubbles(), time_);
    if (with_bubble_row && prm_.bubble_phase >= 0)
      on_whole_set([&] {
        cells_.rebuild(s_);
        outputs_.bubble_row(
            measure_bubble<Dim>(s_, cells_, prm_.bubble_phase, prm_.spacing, prm_.h, flags_),
            time_);
      });
  }

  void diagnostics_row() {
    const auto melt = melt_.counters();
    const StepRecord r{step_,
                       time_,
                       dt_used_,
                       used_limit_,
                       last_estimate_,
                       insertions_.inserted_particles(),
                       insertions_.inserted_mass(),
                       melt.step_viscous,
                       melt.step_thermal,
                       coating_columns()};
    outputs_.diagnostics_row(s_, r);
  }

  void sphysics_part(const std::string& name) {
    if (!opt_.sphysics_output) return;
    // Under a fixed dt the original never calls its time-step routine: its DT rows carry the
    // time and zeros.
    const DtEstimate estimate = prm_.time.variable_dt ? last_estimate_ : DtEstimate{};
    on_whole_set([&] { outputs_.sphysics_part(s_, name, step_, time_, dt_, estimate); });
  }

  // Rank 0 writes it; a failure to is every rank's (exit 4), so none waits in a later sum.
  void summary(const std::string& reason, const std::string& message) {
    std::string error;
    try {
      RunEnd end{reason,        message,       step_, step_ - first_step_,
                 time_,         prm_.time.end, time_, seconds_since(wall_start_),
                 coating_json()};
      // (a breakdown ends the loop where it stands)
      end.loop_wall_seconds = loop_wall_ >= 0 ? loop_wall_ : end.wall_seconds;
      end.first_step_wall_seconds = first_step_wall_;
      end.pairs = world_.sum(std::uint64_t{pairs_total_});
      end.first_step_pairs = world_.sum(std::uint64_t{first_step_pairs_});
      end.threads = tuner_.max_threads();
      end.steps_below_max = tuner_.steps_below_max();
      outputs_.summary(s_, end);
    } catch (const OutputError& e) {
      error = e.what();
    }
    error = world_.first_line(error);
    if (!error.empty()) throw OutputError(error);
  }

  [[noreturn]] void fail(const std::string& message) {
    restore_start_of_step(s_, phases_);
    std::string where;
    on_whole_set([&] { where = outputs_.last_good(s_, time_); });
    outputs_.flush();
    std::string
        unwritten; // the breakdown is what the run reports; a summary it could not write follows
    try {
      summary("broke down", message);
    } catch (const OutputError& e) {
      unwritten = std::string("; ") + e.what();
    }
    throw SimulationError(message + where + unwritten);
  }

  // ---- checkpoint (sph/solver/run_checkpoint.hpp; format and checks in io/checkpoint.hpp) ---
  void write_checkpoint() {
    Checkpoint c;
    c.clock = {time_,
               dt_,
               step_,
               nstep_dbc_,
               schedule_.snapshots(),
               schedule_.energy_clock(),
               next_dt_,
               static_cast<std::int32_t>(next_limit_)};
    c.sizes = outputs_.sizes();
    c.pvd = outputs_.pvd();
    c.next_id = next_id_;
    c.insertion_states = insertions_.serialised();
    if (gas_) c.bubble_gas = gas_->serialised();
    write_run_checkpoint<Dim>(outputs_.run_path(), c, s_, world_);
  }

  // Reads and checks the whole checkpoint before it changes anything else: the run's files
  // are cut back to their checkpointed sizes only once every field has passed.
  void read_checkpoint() {
    CheckpointExpectation expect;
    expect.particles = s_.size();
    expect.may_grow = !prm_.insertions.empty();
    expect.insertions = insertions_.states().size();
    expect.bubble_gas = gas_ != nullptr;
    expect.phases = prm_.phases.size();
    expect.largest_limit = static_cast<std::int32_t>(kLargestDtLimit);
    Checkpoint c = read_run_checkpoint<Dim>(outputs_.run_path(), expect, s_,
                                            RatePipeline<Dim, Real>::fields_used(prm_));
    time_ = c.clock.time, dt_ = c.clock.dt, step_ = c.clock.step;
    nstep_dbc_ = c.clock.nstep_dbc;
    schedule_.restore(c.clock.ngrab, c.clock.grab_energy);
    next_dt_ = c.clock.next_dt, next_limit_ = static_cast<DtLimit>(c.clock.next_limit);
    next_id_ = c.next_id;
    const std::string file = (outputs_.run_path() / "checkpoint" / "state.bin").string();
    insertions_.restore(c.insertion_states, file);
    if (gas_) {
      // The census's state, and the melt's background pressure as it had followed the bubbles
      // (the particles' pressures already carry it).
      if (const std::string wrong = gas_->restore(c.bubble_gas); !wrong.empty())
        throw InputError(file + ": checkpoint " + wrong);
      phases_.phase.front().background_pressure = gas_->background();
    }
    outputs_.resume(c.sizes, std::move(c.pvd));
  }

  // ---- members ----------------------------------------------------------------------------
  using State = ParticleState<Dim, Real>;
  Params prm_;
  RunOptions opt_;
  PhaseTable phases_;
  MaterialInputs materials_;
  State s_;
  RatePipeline<Dim, Real> pipeline_;
  BreakdownChecks<Dim, Real> checks_;
  OutputSchedule schedule_;
  RunOutputs<Dim, Real> outputs_;
  DtLimits limits_;
  MeltStages<Dim, Real> melt_;
  InsertionSchedule insertions_;
  PeriodicBox<Dim> box_;
  CellList<Dim> cells_;
  const MpiWorld& world_ = MpiWorld::get();
  std::unique_ptr<DomainExchange<Dim, Real>> exchange_;
  std::unique_ptr<BubbleGas<Dim, Real>> gas_;
  std::size_t global_particles_ = 0;
  std::array<double, Dim> gravity_{};
  ShiftingScratch shifting_scratch_;
  std::int64_t next_id_ = 0;
  int dbc_interval_ = 1, nstep_dbc_ = 0;
  bool dbc_now_ = false;
  bool conduction_rates_ = false; // this step evaluates explicit conduction (MeltStages)

  double time_ = 0, dt_ = 0, dt_used_ = 0, next_dt_ = 0, step_visc_max_ = 0;
  DtLimit next_limit_ = DtLimit::Initial, used_limit_ = DtLimit::Initial;
  DtEstimate last_estimate_;
  long step_ = 0, first_step_ = 0, evaluations_ = 0;
  std::vector<double> scratch_;
  std::vector<std::uint8_t> flags_;
  std::size_t pairs_total_ = 0, first_step_pairs_ = 0;
  double loop_wall_ = -1, first_step_wall_ = 0; // (loop_wall_ < 0: the loop still runs)
  ThreadTuner tuner_;
  Clock::time_point wall_start_ = Clock::now();
};

template <int Dim, class Real> RunSummary Simulation<Dim, Real>::run() {
  const bool tty = opt_.progress && world_.root() && ::isatty(STDERR_FILENO);
  if (world_.distributed() && (melt_.thermal() || melt_.implicit_viscosity() || gas_))
    throw InputError(opt_.run_dir +
                     ": thermal runs, the implicit viscous step and the bubble gas run on one "
                     "process (not yet under mpirun: their solves and census are not distributed)");
  if (opt_.restart) read_checkpoint();
  // Every rank holds the whole set here; a distributed run keeps each rank's slab.
  global_particles_ = s_.size();
  const int cut = box_.longest_axis(); // a distributed run cuts it into slabs
  exchange_ = std::make_unique<DomainExchange<Dim, Real>>(
      world_, s_, cells_, cut, box_.periodic[cut], prm_.rebalance_threshold);
  if (opt_.restart) {
    outputs_.open(true);
    world_.barrier();
    if (world_.root()) std::printf("restarting at step %ld, t = %.9g s\n", step_, time_);
  } else {
    melt_.start(s_, time_);
    if (const std::size_t removed = outputs_.open(false); removed > 0)
      std::printf("intusph-sph: a run from scratch: removed %zu snapshot files of an earlier run "
                  "from %s (continue a run with --restart to keep them)\n",
                  removed, opt_.run_dir.c_str());
    if (gas_) {
      pipeline_.visit_kernel([&](const auto& kernel) { gas_->start(s_, kernel, time_); });
      outputs_.bubble_events(gas_->take_events());
    }
    world_.barrier(); // the folders exist before any rank writes its piece
    outputs_.energy_row(s_, time_);
    snapshot(0);
    dt_used_ = dt_, used_limit_ = DtLimit::Initial;
    diagnostics_row();
  }
  announce_stops() = world_.root();
  catch_stop_signals();
  const auto start = wall_start_ = Clock::now();
  auto last_progress = start;
  const long start_step = first_step_ = step_;
  const double start_time = time_, end = prm_.time.end;
  RunSummary result;
  result.particles = global_particles_;
  tuner_ = ThreadTuner(omp_get_max_threads(), opt_.adaptive_threads && !world_.distributed());
  struct FullTeamAfterwards { // however the loop ends (a breakdown throws)
    int threads;
    ~FullTeamAfterwards() { omp_set_num_threads(threads); }
  } full_team{tuner_.max_threads()};

  while (schedule_.before_end(time_, end) &&
         !(opt_.max_steps >= 0 && step_ - start_step >= opt_.max_steps)) {
    schedule_.begin_step(time_);
    dt_used_ = dt_;
    used_limit_ = step_ == 0 && !opt_.restart ? DtLimit::Initial : next_limit_;
    const auto step_start = Clock::now();
    try {
      step();
      omp_set_num_threads(tuner_.after_step(seconds_since(step_start)));
    } catch (const CellGridError& e) {
      // A blow-up that threw particles far out: a breakdown like the others, with its
      // last_good.vtu and summary.json. On ranks the pass frames its grid on the bounds of
      // all ranks, so every rank meets it in the same call and all end together; a grid
      // only one rank built ends the job through MPI_Abort, as any rank's own failure does.
      if (world_.distributed() && !e.every_rank) throw;
      fail(std::string(e.what()) + " in step " + std::to_string(step_ + 1));
    }
    ++step_;
    if (step_ - start_step == 1)
      first_step_wall_ = seconds_since(start), first_step_pairs_ = pairs_total_;
    // The first breakdown any rank finds (the lowest rank's), on every rank.
    const std::string broken =
        world_.first_line(checks_.find_breakdown(s_, step_, next_dt_, next_limit_));
    if (!broken.empty()) fail(broken);
    schedule_.advance(time_, dt_, dt_used_, next_dt_);
    insert_gas_due();
    const bool output_due = schedule_.snapshot_due(time_);
    if (output_due) {
      snapshot(schedule_.index());
      char name[16];
      std::snprintf(name, sizeof name, "PART_%04d", schedule_.index());
      sphysics_part(name);
    }
    if (prm_.density_filter.type != DensityFilterType::None && prm_.density_filter.interval > 0 &&
        step_ % prm_.density_filter.interval == 0)
      pipeline_.filter_density(s_, cells_, scratch_, halo()); // the slab edges see their ghosts
    if (opt_.sphysics_output && schedule_.energy_row_due(time_, dt_))
      outputs_.energy_row(s_, time_);
    if (opt_.diagnostics_every > 0 && step_ % opt_.diagnostics_every == 0) diagnostics_row();
    if (output_due && opt_.checkpoint_every > 0 && schedule_.index() % opt_.checkpoint_every == 0)
      write_checkpoint();
    if (tty && seconds_since(last_progress) > 0.5) {
      last_progress = Clock::now();
      print_progress(start, step_ - start_step, double(global_particles_), step_, time_, start_time,
                     end, dt_used_, used_limit_);
    }
    if (world_.any(stop_requested())) { // every rank stops at the same step
      result.interrupted = true;
      break;
    }
  }
  if (tty) std::fprintf(stderr, "\n");

  const double wall = loop_wall_ = seconds_since(start);
  // The checkpoint comes first, so that a continuation is the same as an uninterrupted run.
  write_checkpoint();
  const bool finished = !schedule_.before_end(time_, end);
  // The final state as a last snapshot (after the checkpoint: the reorder cannot touch it).
  if (finished && opt_.write_vtu && !outputs_.written_at(time_))
    snapshot(schedule_.index() + 1, false);
  if (finished) sphysics_part("EPART"); // the final state, written like a snapshot
  outputs_.flush();
  summary(finished             ? "finished"
          : result.interrupted ? "interrupted"
                               : "step limit",
          finished             ? ""
          : result.interrupted ? "stopped by a signal; continue with --restart"
                               : "stopped after --steps; continue with --restart");

  result.steps = step_ - start_step;
  result.time = time_;
  result.wall_seconds = wall;
  const std::size_t particles = global_particles(), pairs = world_.sum(std::uint64_t{pairs_total_});
  result.particles = particles;
  result.particle_steps_per_second =
      double(result.steps) * double(particles) / std::max(wall, 1e-9);
  result.pairs_per_second = double(pairs) / std::max(wall, 1e-9);
  result.neighbours_per_particle =
      evaluations_ > 0 ? double(pairs) / double(evaluations_) / double(particles) : 0.0;
  if (exchange_) result.exchange = exchange_->counters();
  return result;
}

} // namespace

RunSummary run_simulation(RunInput input, const RunOptions& options) {
  stop_requested() = false;
  const bool single = input.params.precision == Precision::Float;
  if (input.params.dimension == 2)
    return single ? Simulation<2, float>(std::move(input), options).run()
                  : Simulation<2, double>(std::move(input), options).run();
  return single ? Simulation<3, float>(std::move(input), options).run()
                : Simulation<3, double>(std::move(input), options).run();
}

} // namespace intusph
