#include "solver.hpp"

#include "checkpoint.hpp"
#include "density_filter.hpp"
#include "error.hpp"
#include "free_surface.hpp"
#include "gas_insertion.hpp"
#include "install_layout.hpp"
#include "interactions.hpp"
#include "interface_forces.hpp"
#include "kernel_correction.hpp"
#include "kernels.hpp"
#include "particle_shifting.hpp"
#include "phase_table.hpp"
#include "sphysics_format.hpp"
#include "surface_tension.hpp"
#include "time_step.hpp"
#include "vtu_io.hpp"

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <omp.h>
#include <unistd.h>

namespace intusph {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop_requested{false};
// The first Ctrl-C or SIGTERM lets the step finish and a checkpoint be written; a second one
// (a step that does not finish, or a user who will not wait) ends the process at once.
extern "C" void request_stop(int signal) {
  if (g_stop_requested.exchange(true)) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

// Physical axis of each solver axis: 2-D runs in the x-z plane, as SPHysics 2-D does.
template <int Dim> constexpr std::array<int, Dim> physical_axes() {
  if constexpr (Dim == 2)
    return {0, 2};
  else
    return {0, 1, 2};
}

std::string format_seconds(double s) {
  const long total = static_cast<long>(s + 0.5);
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%02ld:%02ld:%02ld", total / 3600, (total / 60) % 60,
                total % 60);
  return buffer;
}

template <int Dim> class Simulation {
public:
  Simulation(RunInput in, const RunOptions& options)
      : prm_(std::move(in.params)), opt_(options), phases_(prm_.phases) {
    sphysics_clock_ = options.clock >= 0 ? options.clock == 1 : in.sphysics_clock;
    if (opt_.end_time > 0) prm_.time.end = opt_.end_time;
    init_state(in.particles);
    setup_limits();
  }

  RunSummary run();

private:
  using Vec = std::array<double, Dim>;

  // ---- set-up --------------------------------------------------------------------------
  void init_state(const ParticleSet& p) {
    const auto ax = physical_axes<Dim>();
    const std::size_t n = p.size();
    s_.resize(n);
    const std::vector<const std::vector<double>*> pos = {&p.x, &p.y, &p.z},
                                                  vel = {&p.u, &p.v, &p.w};
    for (std::size_t i = 0; i < n; ++i) {
      for (int d = 0; d < Dim; ++d) {
        s_.x[d][i] = (*pos[static_cast<std::size_t>(ax[d])])[i];
        s_.v[d][i] = (*vel[static_cast<std::size_t>(ax[d])])[i];
      }
      s_.rho[i] = p.rho[i];
      s_.mass[i] = p.mass[i];
      s_.phase[i] = p.phase[i];
      s_.kind[i] = p.kind[i];
      s_.id[i] = p.id[i];
      // Pressure and sound speed always follow the EoS, as SPHysics's getdata does.
      s_.p[i] = phases_.pressure(s_.phase[i], s_.rho[i]);
      s_.cs[i] = phases_.sound_speed(s_.phase[i], s_.rho[i]);
    }
    for (int d = 0; d < Dim; ++d)
      gravity_[d] = prm_.gravity[static_cast<std::size_t>(ax[d])];
    std::array<bool, Dim> periodic{};
    Vec pmin{}, pmax{};
    for (int d = 0; d < Dim; ++d) {
      periodic[d] = prm_.periodic[static_cast<std::size_t>(ax[d])];
      pmin[d] = prm_.domain_min[static_cast<std::size_t>(ax[d])];
      pmax[d] = prm_.domain_max[static_cast<std::size_t>(ax[d])];
    }
    periodic_ = periodic;
    period_min_ = pmin;
    period_max_ = pmax;
    cells_.configure(2.0 * prm_.h, periodic, pmin, pmax);

    for (const auto& pair : prm_.surface_tension)
      if (pair.sigma > 0) tension_.push_back({pair.phase_a, pair.phase_b, pair.sigma});
    // Fields of options not in use stay empty, so the per-rebuild reorder does not move them.
    if (!prm_.kernel_gradient_correction)
      for (auto& component : s_.correction)
        std::vector<double>().swap(component);
    if (tension_.empty())
      for (auto& component : s_.surface_stress)
        std::vector<double>().swap(component);
    limits_.h = prm_.h;
    limits_.cfl = prm_.time.cfl;
    for (const auto& pair : prm_.surface_tension) {
      if (pair.sigma <= 0) continue;
      const double rho = 0.5 * (prm_.phases[pair.phase_a].rho0 + prm_.phases[pair.phase_b].rho0);
      const double dt =
          std::sqrt(rho * prm_.h * prm_.h * prm_.h / (2.0 * kernels::pi * pair.sigma));
      limits_.surface_tension_dt =
          limits_.surface_tension_dt > 0 ? std::min(limits_.surface_tension_dt, dt) : dt;
    }
    double nu_max = 0;
    for (double nu : phases_.nu)
      nu_max = std::max(nu_max, nu);
    if (nu_max > 0) limits_.laminar_dt = 0.125 * prm_.h * prm_.h / nu_max;
    double c_max = 0;
    for (const auto& ph : prm_.phases)
      c_max = std::max(c_max, ph.sound_speed);
    dt_floor_ = 1e-6 * prm_.time.cfl * prm_.h / c_max;
    // Breakdown checks, for liquid phases only: a gas's density follows its bubble and a
    // light gas may jet far faster than its nominal sound speed (the orifice's reservoir air
    // reaches 430 m/s); reservoirs have no EoS at all. Not under the SPHysics clock: the
    // original has no such check, and its runs are compared step for step.
    for (std::size_t k = 0; k < prm_.phases.size(); ++k)
      density_checked_.push_back(!prm_.phases[k].reservoir && !phases_.gas[k]);
    speed_limit_ = prm_.breakdown.speed * c_max;
    dt_ = prm_.time.dt_initial;
    dbc_interval_ = std::max(1, prm_.boundary.density_update_interval);
    insertions_.resize(prm_.insertions.size());
    for (std::size_t k = 0; k < insertions_.size(); ++k) {
      insertions_[k].rng.seed(prm_.seed + k);
      insertions_[k].next_event = prm_.insertions[k].start + prm_.insertions[k].interval;
    }
    next_id_ = static_cast<std::int64_t>(s_.size());
  }

  // Fluid particles beyond these limits have left the domain. Where walls stand the limit
  // is the outermost wall layer (SPHysics's container limits); on an open side it is the
  // domain plus one domain length of headroom.
  void setup_limits() {
    const auto ax = physical_axes<Dim>();
    for (int d = 0; d < Dim; ++d) {
      const double dmin = prm_.domain_min[static_cast<std::size_t>(ax[d])];
      const double dmax = prm_.domain_max[static_cast<std::size_t>(ax[d])];
      double bmin = 1e300, bmax = -1e300;
      for (std::size_t i = 0; i < s_.size(); ++i)
        if (s_.kind[i] != kFluid)
          bmin = std::min(bmin, s_.x[d][i]), bmax = std::max(bmax, s_.x[d][i]);
      const double extent = std::max(dmax - dmin, 1e-12);
      const double margin = 0.25 * prm_.spacing;
      lower_limit_[d] = bmin < dmin - margin ? bmin : dmin - extent;
      upper_limit_[d] = bmax > dmax + margin ? bmax : dmax + extent;
      if (sphysics_clock_ && d == Dim - 1) upper_limit_[d] = dmax + 100.0 * extent; // no lid check
    }
    // getdata's trash point for deactivated particles: x = 2 xmax, the other coordinates 0,
    // where xmax is the largest x of all particles plus 0.1 h (unless x is periodic), in
    // REAL*4 as the original computes it.
    float xmax = -3.0e38f;
    for (std::size_t i = 0; i < s_.size(); ++i)
      xmax = std::max(xmax, static_cast<float>(s_.x[0][i]));
    if (!periodic_[0]) xmax += 0.1f * static_cast<float>(prm_.h);
    trash_ = Vec{};
    trash_[0] = static_cast<double>(2.0f * xmax);
  }

  // ---- physics -------------------------------------------------------------------------
  // The run's options reach the interaction loop as template arguments, chosen here once
  // per evaluation, never per pair.
  template <class K, ViscosityModel V, ContinuityForm C> RateSummary rates_for(const K& kernel) {
    const bool corrected = prm_.kernel_gradient_correction;
    const bool interface = !tension_.empty() || prm_.no_penetration_xi > 0;
    const double xi = prm_.no_penetration_xi;
    RateSummary rates = corrected ? compute_rates<Dim, K, V, C, true>(s_, cells_, kernel, phases_)
                                  : compute_rates<Dim, K, V, C, false>(s_, cells_, kernel, phases_);
    if (interface) {
      if (corrected)
        add_interface_forces<Dim, K, true>(s_, cells_, kernel, xi);
      else
        add_interface_forces<Dim, K, false>(s_, cells_, kernel, xi);
    }
    return rates;
  }

  RateSummary compute_all_rates() {
    cells_.rebuild(s_);
    RateSummary rates;
    const ViscosityModel visc = prm_.phases.front().viscosity_model;
    const ContinuityForm cont = prm_.continuity;
    kernels::with_kernel<Dim>(prm_.kernel, prm_.h, [&](const auto& kernel) {
      using K = std::decay_t<decltype(kernel)>;
      if (cont == ContinuityForm::Summation) density_summation<Dim>(s_, cells_, kernel, phases_);
      if (prm_.kernel_gradient_correction) compute_gradient_correction<Dim>(s_, cells_, kernel);
      if (!tension_.empty())
        compute_surface_stress<Dim>(s_, cells_, kernel, tension_, prm_.surface_tension_wu);
      const bool standard = cont == ContinuityForm::Standard;
      if (visc == ViscosityModel::Artificial)
        rates = standard
                    ? rates_for<K, ViscosityModel::Artificial, ContinuityForm::Standard>(kernel)
                    : rates_for<K, ViscosityModel::Artificial, ContinuityForm::Multiphase>(kernel);
      else
        rates = standard
                    ? rates_for<K, ViscosityModel::Laminar, ContinuityForm::Standard>(kernel)
                    : rates_for<K, ViscosityModel::Laminar, ContinuityForm::Multiphase>(kernel);
      return 0;
    });
    if (cont == ContinuityForm::Summation)
      for (std::size_t i = 0; i < s_.size(); ++i)
        if (s_.kind[i] == kFluid) s_.drho[i] = 0.0; // density is summed, not integrated
    pairs_total_ += rates.pair_count;
    evaluations_++;
    step_visc_max_ = std::max(step_visc_max_, rates.max_visc_rate);
    return rates;
  }

  // The viscous term uses SPHysics's visc_dt: zeroed at the start of a step and raised by
  // every interaction pass of the step, so the corrector-stage estimate sees both passes.
  DtEstimate estimate_dt() const {
    DtEstimate e = variable_time_step<Dim>(s_, gravity_, step_visc_max_, limits_);
    if (!prm_.time.variable_dt) e.dt_new = dt_, e.limit = DtLimit::Fixed;
    return e;
  }

  void eos_update(std::size_t i) {
    s_.p[i] = phases_.pressure(s_.phase[i], s_.rho[i]);
    s_.cs[i] = phases_.sound_speed(s_.phase[i], s_.rho[i]);
  }

  double clamp_boundary(std::size_t i, double rho) const {
    const double rho0 = prm_.phases[static_cast<std::size_t>(s_.phase[i])].rho0;
    return rho < rho0 ? rho0 : rho;
  }

  void save_old_state() {
    const std::size_t n = s_.size();
    for (int d = 0; d < Dim; ++d)
      std::copy(s_.x[d].begin(), s_.x[d].end(), s_.x_old[d].begin()),
          std::copy(s_.v[d].begin(), s_.v[d].end(), s_.v_old[d].begin());
    std::copy(s_.rho.begin(), s_.rho.begin() + static_cast<long>(n), s_.rho_old.begin());
  }

  // First half of both schemes: rho, x, v to t + dt/2 (boundary rho on DBC steps only).
  void half_step(double half) {
    const double eps = prm_.xsph_epsilon;
    const std::size_t n = s_.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (s_.kind[i] == kFluid) {
        s_.rho[i] = s_.rho_old[i] + half * s_.drho[i];
        eos_update(i);
        for (int d = 0; d < Dim; ++d) {
          s_.x[d][i] = s_.x_old[d][i] + half * (s_.v[d][i] + eps * s_.xsph[d][i]);
          s_.v[d][i] = s_.v_old[d][i] + half * (s_.acc[d][i] + gravity_[d]);
        }
      } else if (dbc_now_ && s_.kind[i] != kInactive) {
        s_.rho[i] = clamp_boundary(i, s_.rho_old[i] + half * s_.drho[i]);
        eos_update(i);
      }
    }
  }

  // SPHysics's check_limits, which the original calls before each interaction pass (under
  // the SPHysics clock only; elsewhere leaving the domain is a failure, see check_state).
  // A particle caught at the start of a step goes to the trash point (2 xmax, 0) with zero
  // velocity. One caught after the first half step ends the step at its start-of-step
  // position and density, because the corrector integrates its zero rates from there.
  // Either way it is frozen for the rest of the run.
  void check_limits(bool mid_step) {
    if (!sphysics_clock_) return;
    int caught = 0;
    for (std::size_t i = 0; i < s_.size(); ++i) {
      if (s_.kind[i] != kFluid) continue;
      for (int d = 0; d < Dim; ++d) {
        if (periodic_[d] || (s_.x[d][i] >= lower_limit_[d] && s_.x[d][i] <= upper_limit_[d]))
          continue;
        report_deactivation(i);
        ++caught;
        s_.kind[i] = kInactive;
        for (int e = 0; e < Dim; ++e) {
          s_.x[e][i] = mid_step ? s_.x_old[e][i] : trash_[e];
          s_.v[e][i] = 0.0, s_.v_old[e][i] = 0.0;
        }
        if (mid_step) s_.rho[i] = s_.rho_old[i];
        eos_update(i);
        break;
      }
    }
    if (caught > 0)
      log_line(" Number " + sphysics::list_int(caught) + "  time" +
               sphysics::list_real4(static_cast<float>(time_)));
  }

  // The original's wording, with the particle's IPART row (counted from 1) and the position
  // where it was caught, so the two codes' logs can be compared line by line.
  void report_deactivation(std::size_t i) {
    const int top = Dim - 1;
    log_line(" Particle out of limits: " + sphysics::list_int(s_.id[i] + 1) +
             "   last X position: " + sphysics::list_real4(static_cast<float>(s_.x[0][i])) +
             "   last Z-position: " + sphysics::list_real4(static_cast<float>(s_.x[top][i])));
  }

  // sphysics/sph.out (the original's log file) when SPHysics output is on; deactivations
  // also go to stdout.
  void log_line(const std::string& text, bool to_stdout = true) {
    if (to_stdout) std::printf("%s\n", text.c_str());
    if (sphysics_log_.is_open()) {
      sphysics_log_ << text << "\n";
      check_written(sphysics_log_, sphysics_dir() / "sph.out");
    }
  }

  void advance_dbc_counter() {
    // Hughes & Graham (2009): boundary density is updated every ndt_DBCPerform steps.
    ++nstep_dbc_;
    dbc_now_ = nstep_dbc_ % dbc_interval_ == 0;
    if (dbc_now_) nstep_dbc_ = 0;
  }

  // The stage both schemes share: rates at t, then rho, x, v to t + dt/2. Returns the
  // predictor-stage time-step estimate.
  DtEstimate predictor_stage(double half) {
    step_visc_max_ = 0.0;
    check_limits(false);
    compute_all_rates();
    const DtEstimate predicted = estimate_dt();
    save_old_state();
    advance_dbc_counter();
    half_step(half);
    wrap_periodic();
    check_limits(true);
    return predicted;
  }

  // SPHysics step_predictor_corrector, thesis 5.75-5.80.
  void step_predictor_corrector() {
    const double half = 0.5 * dt_;
    const DtEstimate predicted = predictor_stage(half);
    compute_all_rates();
    finish_estimate(predicted, estimate_dt());
    const double eps = prm_.xsph_epsilon;
    const std::size_t n = s_.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (s_.kind[i] == kFluid) {
        s_.rho[i] = s_.rho_old[i] + half * s_.drho[i];
        s_.rho[i] = 2.0 * s_.rho[i] - s_.rho_old[i];
        eos_update(i);
        for (int d = 0; d < Dim; ++d) {
          const double x_half = s_.x_old[d][i] + half * (s_.v[d][i] + eps * s_.xsph[d][i]);
          const double v_half = s_.v_old[d][i] + half * (s_.acc[d][i] + gravity_[d]);
          s_.x[d][i] = 2.0 * x_half - s_.x_old[d][i];
          s_.v[d][i] = 2.0 * v_half - s_.v_old[d][i];
        }
      } else if (dbc_now_ && s_.kind[i] != kInactive) {
        const double rho_half = clamp_boundary(i, s_.rho_old[i] + half * s_.drho[i]);
        s_.rho[i] = clamp_boundary(i, 2.0 * rho_half - s_.rho_old[i]);
        eos_update(i);
      }
    }
    wrap_periodic();
  }

  // SPHysics step_symplectic (Leimkuhler's position Verlet with the density update of
  // Monaghan 2005), thesis 5.78-5.80.
  void step_symplectic() {
    const double half = 0.5 * dt_;
    const DtEstimate predicted = predictor_stage(half);
    compute_all_rates();
    const std::size_t n = s_.size();
    const double dt = dt_;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const bool fluid = s_.kind[i] == kFluid;
      if (fluid || (dbc_now_ && s_.kind[i] != kInactive)) {
        const double eps_rdot = -s_.drho[i] / s_.rho[i];
        double rho = s_.rho_old[i] * (2.0 - eps_rdot * dt) / (2.0 + eps_rdot * dt);
        s_.rho[i] = fluid ? rho : clamp_boundary(i, rho);
        eos_update(i);
      }
      if (fluid) {
        for (int d = 0; d < Dim; ++d) {
          s_.v[d][i] = s_.v_old[d][i] + dt * (s_.acc[d][i] + gravity_[d]);
          s_.x[d][i] = s_.x_old[d][i] + half * (s_.v_old[d][i] + s_.v[d][i]);
        }
      }
    }
    wrap_periodic();
    // SPHysics evaluates the corrector-stage criteria after the final update: the
    // accelerations are those of the corrector pass, the sound speeds the new ones.
    finish_estimate(predicted, estimate_dt());
  }

  void finish_estimate(const DtEstimate& predicted, const DtEstimate& corrected) {
    last_estimate_ = corrected;
    if (!prm_.time.variable_dt) {
      next_dt_ = dt_;
      next_limit_ = DtLimit::Fixed;
      return;
    }
    if (predicted.dt_new <= corrected.dt_new)
      next_dt_ = predicted.dt_new, next_limit_ = predicted.limit;
    else
      next_dt_ = corrected.dt_new, next_limit_ = corrected.limit;
  }

  void wrap_periodic() {
    for (int d = 0; d < Dim; ++d) {
      if (!periodic_[d]) continue;
      const double lo = period_min_[d], length = period_max_[d] - period_min_[d];
      for (std::size_t i = 0; i < s_.size(); ++i) {
        double& x = s_.x[d][i];
        if (x < lo)
          x += length;
        else if (x >= lo + length)
          x -= length;
      }
    }
  }

  // Particle shifting acts between steps, on the state the step produced.
  void apply_shifting() {
    cells_.rebuild(s_);
    kernels::with_kernel<Dim>(prm_.kernel, prm_.h, [&](const auto& kernel) {
      shift_particles<Dim>(s_, cells_, kernel, phases_, prm_.shifting, dt_used_, shifting_scratch_,
                           free_surface_threshold(Dim, prm_.free_surface_threshold));
      return 0;
    });
    wrap_periodic();
  }

  void apply_density_filter() {
    cells_.rebuild(s_);
    kernels::with_kernel<Dim>(prm_.kernel, prm_.h, [&](const auto& kernel) {
      density_filter<Dim>(s_, cells_, kernel, phases_, prm_.density_filter.type, scratch_);
      return 0;
    });
  }

  // ---- checks ---------------------------------------------------------------------------
  void restore_old_state() {
    for (int d = 0; d < Dim; ++d)
      s_.x[d] = s_.x_old[d], s_.v[d] = s_.v_old[d];
    s_.rho = s_.rho_old;
    for (std::size_t i = 0; i < s_.size(); ++i)
      eos_update(i);
  }

  [[noreturn]] void fail(const std::string& message) {
    restore_old_state();
    std::string where;
    try {
      if (opt_.write_vtu) {
        fs::create_directories(output_dir());
        write_particles_vtu(to_particle_set(), (output_dir() / "last_good.vtu").string());
        where = "; last good state (t = " + std::to_string(time_) + " s) written to " +
                (output_dir() / "last_good.vtu").string();
      }
    } catch (const std::exception&) {
    }
    flush_diagnostics();
    write_summary("broke down", message, time_);
    throw SimulationError(message + where);
  }

  // RUNDIR/summary.json, for scripts and batch studies: what ran, how far, how fast and why
  // it ended. Written at every end of a run (finished, step limit, Ctrl-C, breakdown),
  // through a temporary name so a reader never sees half of it.
  void write_summary(const std::string& reason, const std::string& message,
                     double last_good_time) const {
    const auto quoted = [](const std::string& text) {
      std::string out = "\"";
      for (const char c : text) {
        if (c == '"' || c == '\\')
          out += '\\', out += c;
        else if (static_cast<unsigned char>(c) < 0x20)
          out += ' ';
        else
          out += c;
      }
      return out + "\"";
    };
    std::size_t fluid = 0, boundary = 0, inactive = 0;
    for (std::size_t i = 0; i < s_.size(); ++i)
      (s_.kind[i] == kFluid ? fluid : s_.kind[i] == kInactive ? inactive : boundary)++;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
    const long steps = step_ - first_step_;
    char numbers[768];
    std::snprintf(numbers, sizeof numbers,
                  "  \"dimension\": %d,\n"
                  "  \"particles\": {\"total\": %zu, \"fluid\": %zu, \"boundary\": %zu, "
                  "\"inactive\": %zu},\n"
                  "  \"steps\": %ld,\n  \"steps_this_run\": %ld,\n"
                  "  \"physical_time_s\": %.12g,\n  \"end_time_s\": %.12g,\n"
                  "  \"wall_time_s\": %.6g,\n  \"particle_steps_per_s\": %.6g,\n"
                  "  \"threads\": %d,\n  \"last_good_time_s\": %.12g,\n",
                  Dim, s_.size(), fluid, boundary, inactive, step_, steps, time_, prm_.time.end,
                  wall, double(steps) * double(s_.size()) / std::max(wall, 1e-9),
                  omp_get_max_threads(), last_good_time);
    const fs::path file = run_path() / "summary.json", part = run_path() / "summary.json.part";
    {
      std::ofstream out(part);
      out << "{\n  \"tool\": \"intusph-sph\",\n  \"version\": " << quoted(intusph_version())
          << ",\n  \"commit\": " << quoted(intusph_commit())
          << ",\n  \"case\": " << quoted(prm_.case_name)
          << ",\n  \"run_directory\": " << quoted(opt_.run_dir) << ",\n"
          << numbers << "  \"exit_reason\": " << quoted(reason)
          << ",\n  \"message\": " << quoted(message) << "\n}\n";
      out.flush();
      if (!out) return; // the run's own outputs report the I/O failure
    }
    std::error_code ec;
    fs::rename(part, file, ec);
  }

  void check_state() {
    static const char* axis_names = Dim == 2 ? "xz" : "xyz";
    for (std::size_t i = 0; i < s_.size(); ++i) {
      if (s_.kind[i] == kInactive) continue;
      const auto name = [&](const char* field, int d) {
        return std::string(field) + (d >= 0 ? std::string(" ") + axis_names[d] : std::string());
      };
      for (int d = 0; d < Dim; ++d) {
        if (!std::isfinite(s_.x[d][i])) nan_failure(i, name("position", d), s_.x[d][i]);
        if (!std::isfinite(s_.v[d][i])) nan_failure(i, name("velocity", d), s_.v[d][i]);
      }
      if (!std::isfinite(s_.rho[i])) nan_failure(i, "density", s_.rho[i]);
      if (!std::isfinite(s_.p[i])) nan_failure(i, "pressure", s_.p[i]);
      if (s_.kind[i] == kFluid && !sphysics_clock_) check_physical(i);
      // Under the SPHysics clock check_limits deactivates it at the start of the next step.
      if (s_.kind[i] != kFluid || sphysics_clock_) continue;
      for (int d = 0; d < Dim; ++d) {
        if (periodic_[d]) continue;
        if (s_.x[d][i] < lower_limit_[d] || s_.x[d][i] > upper_limit_[d]) {
          char text[256];
          std::snprintf(
              text, sizeof text,
              "step %ld: particle %lld left the domain (position %c = %.6g, limits %.6g..%.6g)",
              step_, static_cast<long long>(s_.id[i]), axis_names[d], s_.x[d][i], lower_limit_[d],
              upper_limit_[d]);
          fail(text);
        }
      }
    }
    if (next_dt_ < dt_floor_) {
      char text[256];
      std::snprintf(text, sizeof text,
                    "step %ld: time step %.3g s fell below the floor %.3g s (limited by %s)", step_,
                    next_dt_, dt_floor_, to_string(next_limit_));
      fail(text);
    }
  }

  // A finite state can still be a broken one (a blow-up grows for many steps before it
  // overflows): refuse liquid densities and speeds no physical run reaches.
  void check_physical(std::size_t i) {
    const auto phase = static_cast<std::size_t>(s_.phase[i]);
    if (!density_checked_[phase]) return;
    const Phase& ph = prm_.phases[phase];
    char text[320];
    const double lo = prm_.breakdown.density_min * ph.rho0,
                 hi = prm_.breakdown.density_max * ph.rho0;
    if (s_.rho[i] < lo || s_.rho[i] > hi) {
      std::snprintf(text, sizeof text,
                    "step %ld: particle %lld (phase %s) has density %.4g kg/m^3, outside "
                    "%.4g..%.4g (breakdown_checks density_min / density_max times rho0)",
                    step_, static_cast<long long>(s_.id[i]), ph.name.c_str(), s_.rho[i], lo, hi);
      fail(text);
    }
    double v2 = 0;
    for (int d = 0; d < Dim; ++d)
      v2 += s_.v[d][i] * s_.v[d][i];
    if (v2 > speed_limit_ * speed_limit_) {
      std::snprintf(text, sizeof text,
                    "step %ld: particle %lld (phase %s) moves at %.4g m/s, above %.4g m/s "
                    "(breakdown_checks speed times the largest sound speed)",
                    step_, static_cast<long long>(s_.id[i]), ph.name.c_str(), std::sqrt(v2),
                    speed_limit_);
      fail(text);
    }
  }

  [[noreturn]] void nan_failure(std::size_t i, const std::string& field, double value) {
    char text[256];
    std::snprintf(text, sizeof text, "step %ld: particle %lld has a non-finite %s (%g)", step_,
                  static_cast<long long>(s_.id[i]), field.c_str(), value);
    fail(text);
  }

  // ---- output ---------------------------------------------------------------------------
  fs::path run_path() const {
    return fs::path(opt_.run_dir);
  }
  fs::path output_dir() const {
    return run_path() / "output";
  }
  fs::path sphysics_dir() const {
    return run_path() / "sphysics";
  }

  // A text output that could not take a row (a full disk) stops the run with exit 4 at
  // once, rather than carrying on with rows silently lost. (A buffered stream reports the
  // failure when its buffer is written, within a few kilobytes.)
  static void check_written(const std::ostream& out, const fs::path& file) {
    if (!out)
      throw OutputError(file.string() + ": write failed (disk full?); the run stopped here");
  }

  ParticleSet to_particle_set() const {
    const auto ax = physical_axes<Dim>();
    const std::size_t n = s_.size();
    std::vector<std::size_t> by_id(n);
    for (std::size_t i = 0; i < n; ++i)
      by_id[static_cast<std::size_t>(s_.id[i])] = i;
    ParticleSet out;
    out.dimension = Dim;
    out.reserve(n);
    for (std::size_t row = 0; row < n; ++row) {
      const std::size_t i = by_id[row];
      double pos[3] = {0, 0, 0}, vel[3] = {0, 0, 0};
      for (int d = 0; d < Dim; ++d)
        pos[ax[d]] = s_.x[d][i], vel[ax[d]] = s_.v[d][i];
      const std::uint8_t kind = s_.kind[i] == kInactive ? std::uint8_t{kFluid} : s_.kind[i];
      out.push_back(pos[0], pos[1], pos[2], vel[0], vel[1], vel[2], s_.rho[i], s_.p[i], s_.mass[i],
                    s_.phase[i], static_cast<ParticleKind>(kind));
      out.id.back() = s_.id[i];
    }
    return out;
  }

  // Bubble tracking (thesis 6.8): centre of the tracked gas phase (mass-weighted), the
  // radius from its interface particles (gas particles with a particle of another phase
  // within 1.5 dx, i.e. among their nearest neighbours; their mean distance from the centre plus
  // dx/2, since a particle's centre lies half a spacing inside the interface it bounds) and the
  // volume-equivalent radius from the gas volume sum m / rho.
  void write_bubble_row() {
    if (prm_.bubble_phase < 0) return;
    const int gas = prm_.bubble_phase;
    double mass = 0, volume = 0, centre[Dim] = {};
    std::size_t count = 0;
    for (std::size_t i = 0; i < s_.size(); ++i) {
      if (s_.kind[i] != kFluid || s_.phase[i] != gas) continue;
      mass += s_.mass[i];
      volume += s_.mass[i] / s_.rho[i];
      for (int d = 0; d < Dim; ++d)
        centre[d] += s_.mass[i] * s_.x[d][i];
      ++count;
    }
    double r_interface = 0, r_volume = 0;
    std::size_t interface = 0;
    if (count > 0) {
      for (int d = 0; d < Dim; ++d)
        centre[d] /= mass;
      cells_.rebuild(s_);
      std::vector<std::uint8_t> at_interface;
      flag_phase_interface<Dim>(s_, cells_, gas, prm_.spacing, prm_.h, at_interface);
      for (std::size_t i = 0; i < s_.size(); ++i) {
        if (!at_interface[i]) continue;
        double r2 = 0;
        for (int d = 0; d < Dim; ++d)
          r2 += (s_.x[d][i] - centre[d]) * (s_.x[d][i] - centre[d]);
        r_interface += std::sqrt(r2);
        ++interface;
      }
      if (interface > 0) r_interface = r_interface / double(interface) + 0.5 * prm_.spacing;
      r_volume = Dim == 2 ? std::sqrt(volume / kernels::pi)
                          : std::cbrt(3.0 * volume / (4.0 * kernels::pi));
    }
    const fs::path file = run_path() / "bubble.csv";
    const bool fresh = !fs::exists(file);
    std::ofstream out(file, std::ios::app);
    if (fresh)
      out << "time,centre_x,centre_y,centre_z,radius_interface,radius_volume,gas_mass,gas_"
             "particles,interface_particles\n";
    const auto ax = physical_axes<Dim>();
    double c3[3] = {0, 0, 0};
    for (int d = 0; d < Dim; ++d)
      c3[ax[d]] = centre[d];
    char line[320];
    std::snprintf(line, sizeof line, "%.12g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%zu,%zu\n", time_, c3[0],
                  c3[1], c3[2], r_interface, r_volume, mass, count, interface);
    out << line;
    out.flush();
    check_written(out, file);
  }

  void write_snapshot(int index) {
    if (!opt_.write_vtu) return;
    char name[32];
    std::snprintf(name, sizeof name, "PART_%04d.vtu", index);
    // Divergence of position (5.71) and the surface flag it implies, in output (id) order.
    cells_.rebuild(s_);
    kernels::with_kernel<Dim>(prm_.kernel, prm_.h, [&](const auto& kernel) {
      divergence_of_position<Dim>(s_, cells_, kernel, scratch_);
      return 0;
    });
    const double threshold = free_surface_threshold(Dim, prm_.free_surface_threshold);
    std::vector<double> div_r(s_.size()), surface(s_.size());
    for (std::size_t i = 0; i < s_.size(); ++i) {
      const auto row = static_cast<std::size_t>(s_.id[i]);
      div_r[row] = scratch_[i];
      surface[row] = s_.kind[i] == kFluid && scratch_[i] < threshold ? 1.0 : 0.0;
    }
    write_particles_vtu(to_particle_set(), (output_dir() / name).string(),
                        {{"divergence_of_position", &div_r}, {"free_surface", &surface}});
    pvd_.emplace_back(time_, name);
    write_pvd((output_dir() / "particles.pvd").string(), pvd_);
  }

  void write_sphysics_part(const std::string& name) {
    sphysics::write_part(to_particle_set(), Dim, (sphysics_dir() / name).string());
    // poute's log lines: the snapshot, the step count after the step, the time and new dt.
    if (name != "EPART") log_line(" " + name, false);
    log_line(" In poute_2D, itime = " + sphysics::list_int(step_), false);
    log_line(" time, dt  " + sphysics::list_real4(static_cast<float>(time_)) +
                 sphysics::list_real4(static_cast<float>(dt_)),
             false);
    std::ofstream dt_file(sphysics_dir() / "DT", std::ios::app);
    dt_file << sphysics::list_real4(static_cast<float>(time_))
            << sphysics::list_real4(static_cast<float>(last_estimate_.dt_force))
            << sphysics::list_real4(static_cast<float>(last_estimate_.dt_sound_viscous))
            << sphysics::list_real4(static_cast<float>(last_estimate_.dt_new)) << "\n";
    dt_file.flush();
    check_written(dt_file, sphysics_dir() / "DT");
  }

  void write_energy_row() {
    const double g =
        std::sqrt(std::inner_product(gravity_.begin(), gravity_.end(), gravity_.begin(), 0.0));
    double ek_f = 0, ep_f = 0, ek_b = 0, ep_b = 0;
    for (std::size_t i = 0; i < s_.size(); ++i) {
      double v2 = 0;
      for (int d = 0; d < Dim; ++d)
        v2 += s_.v[d][i] * s_.v[d][i];
      const double ek = 0.5 * s_.mass[i] * v2, ep = g * s_.mass[i] * s_.x[Dim - 1][i];
      if (s_.kind[i] == kFluid)
        ek_f += ek, ep_f += ep;
      else if (s_.kind[i] != kInactive)
        ek_b += ek, ep_b += ep;
    }
    std::ofstream out(sphysics_dir() / "ENERGY", std::ios::app);
    for (double value : {time_, ek_f, ep_f, 0.0, ek_b, ep_b, 0.0})
      out << sphysics::e16_8(value);
    out << "\n";
    out.flush();
    check_written(out, sphysics_dir() / "ENERGY");
  }

  void open_diagnostics(bool append) {
    const fs::path file = run_path() / "diagnostics.csv";
    diagnostics_.open(file, append ? std::ios::app : std::ios::trunc);
    if (!diagnostics_) throw OutputError(file.string() + ": cannot write");
    if (!append)
      diagnostics_
          << "step,time,dt,dt_limit,dt_force,dt_sound_viscous,total_mass,kinetic_energy,"
             "potential_energy,"
             "max_speed,rho_min,rho_max,p_min,p_max,fluid,boundary,inactive,inserted_particles,"
             "inserted_mass\n";
  }

  void write_diagnostics_row() {
    double mass = 0, ek = 0, ep = 0, vmax = 0, rmin = 1e300, rmax = -1e300, pmin = 1e300,
           pmax = -1e300;
    std::size_t fluid = 0, boundary = 0, inactive = 0;
    std::uint64_t inserted = 0;
    double inserted_mass = 0;
    for (const auto& state : insertions_)
      inserted += state.inserted, inserted_mass += state.inserted_mass;
    for (std::size_t i = 0; i < s_.size(); ++i) {
      if (s_.kind[i] == kInactive) {
        ++inactive;
        continue;
      }
      if (s_.kind[i] != kFluid) {
        ++boundary;
        continue;
      }
      ++fluid;
      double v2 = 0, gz = 0;
      for (int d = 0; d < Dim; ++d)
        v2 += s_.v[d][i] * s_.v[d][i], gz -= gravity_[d] * s_.x[d][i];
      mass += s_.mass[i];
      ek += 0.5 * s_.mass[i] * v2;
      ep += s_.mass[i] * gz;
      vmax = std::max(vmax, std::sqrt(v2));
      rmin = std::min(rmin, s_.rho[i]), rmax = std::max(rmax, s_.rho[i]);
      pmin = std::min(pmin, s_.p[i]), pmax = std::max(pmax, s_.p[i]);
    }
    char line[512];
    std::snprintf(line, sizeof line,
                  "%ld,%.12g,%.6g,%s,%.6g,%.6g,%.12g,%.9g,%.9g,%.6g,%.9g,%.9g,%.9g,%.9g,%zu,%zu,%"
                  "zu,%llu,%.9g\n",
                  step_, time_, dt_used_, to_string(used_limit_), last_estimate_.dt_force,
                  last_estimate_.dt_sound_viscous, mass, ek, ep, vmax, rmin, rmax, pmin, pmax,
                  fluid, boundary, inactive, static_cast<unsigned long long>(inserted),
                  inserted_mass);
    diagnostics_ << line;
    check_written(diagnostics_, run_path() / "diagnostics.csv");
  }

  void flush_diagnostics() {
    if (diagnostics_.is_open()) diagnostics_.flush();
    if (sphysics_log_.is_open()) sphysics_log_.flush();
  }

  // ---- checkpoint -------------------------------------------------------------------------
  // The format and its checks are in sph/io/checkpoint.hpp; here, what of the run goes in.
  static std::uint64_t size_or_zero(const fs::path& file) {
    std::error_code ec;
    const auto size = fs::file_size(file, ec);
    return ec ? 0 : size;
  }

  void write_checkpoint() {
    flush_diagnostics(); // the sizes below are those of complete rows
    const fs::path dir = run_path() / "checkpoint";
    fs::create_directories(dir);
    Checkpoint c;
    c.clock = {time_,  dt_,          step_,    nstep_dbc_,
               ngrab_, grab_energy_, next_dt_, static_cast<std::int32_t>(next_limit_)};
    const auto sphysics_size = [&](const char* name) {
      return opt_.sphysics_output ? size_or_zero(sphysics_dir() / name) : std::uint64_t{0};
    };
    c.sizes = {size_or_zero(run_path() / "diagnostics.csv"), sphysics_size("DT"),
               sphysics_size("ENERGY"), sphysics_size("sph.out"),
               size_or_zero(run_path() / "bubble.csv")};
    c.pvd = pvd_;
    c.next_id = next_id_;
    for (const auto& state : insertions_)
      c.insertion_states.push_back(state.serialise());
    intusph::write_checkpoint<Dim>(dir / "state.bin", c, s_);
  }

  // Reads and checks the whole checkpoint before it changes anything else: the run's files
  // are truncated to their checkpointed sizes only once every field, the CRC and the
  // particle indices have passed.
  void read_checkpoint() {
    const fs::path file = run_path() / "checkpoint" / "state.bin";
    CheckpointExpectation expect;
    expect.particles = s_.size();
    expect.may_grow = !prm_.insertions.empty();
    expect.insertions = insertions_.size();
    expect.phases = prm_.phases.size();
    expect.largest_limit = static_cast<std::int32_t>(DtLimit::Fixed);
    Checkpoint c = intusph::read_checkpoint<Dim>(file, expect, s_);
    time_ = c.clock.time, dt_ = c.clock.dt, step_ = c.clock.step;
    nstep_dbc_ = c.clock.nstep_dbc, ngrab_ = c.clock.ngrab, grab_energy_ = c.clock.grab_energy;
    next_dt_ = c.clock.next_dt, next_limit_ = static_cast<DtLimit>(c.clock.next_limit);
    next_id_ = c.next_id;
    for (std::size_t k = 0; k < insertions_.size(); ++k)
      if (!insertions_[k].deserialise(c.insertion_states[k]))
        throw InputError(file.string() + ": checkpoint is corrupt (gas insertion " +
                         std::to_string(k + 1) + "'s state)");
    pvd_ = std::move(c.pvd);
    // Later rows belong to the interrupted continuation; drop them. A file shorter than
    // the checkpoint says was changed since, and is refused rather than padded.
    std::vector<std::pair<fs::path, std::uint64_t>> outputs = {
        {run_path() / "bubble.csv", c.sizes.bubble},
        {run_path() / "diagnostics.csv", c.sizes.diagnostics}};
    if (opt_.sphysics_output)
      outputs.insert(outputs.end(), {{sphysics_dir() / "DT", c.sizes.dt},
                                     {sphysics_dir() / "ENERGY", c.sizes.energy},
                                     {sphysics_dir() / "sph.out", c.sizes.log}});
    for (const auto& [output, size] : outputs)
      if (fs::exists(output) && fs::file_size(output) < size)
        throw InputError(output.string() + ": shorter than the checkpoint says (" +
                         std::to_string(fs::file_size(output)) + " < " + std::to_string(size) +
                         " bytes); the run directory was changed after the checkpoint");
    for (const auto& [output, size] : outputs)
      if (fs::exists(output)) fs::resize_file(output, size);
    if (opt_.write_vtu) write_pvd((output_dir() / "particles.pvd").string(), pvd_);
  }

  // ---- members ----------------------------------------------------------------------------
  Params prm_;
  RunOptions opt_;
  bool sphysics_clock_ = false;
  PhaseTable phases_;
  ParticleState<Dim> s_;
  CellList<Dim> cells_;
  Vec gravity_{};
  std::array<bool, Dim> periodic_{};
  Vec period_min_{}, period_max_{};
  Vec lower_limit_{}, upper_limit_{}, trash_{};
  DtLimits limits_;
  std::vector<SurfaceTensionTerm> tension_;
  ShiftingScratch shifting_scratch_;
  std::vector<InsertionState> insertions_;
  std::int64_t next_id_ = 0;
  double dt_floor_ = 0, speed_limit_ = 0;
  std::vector<char> density_checked_; // per phase: a liquid, checked for breakdown
  int dbc_interval_ = 1;

  double time_ = 0, dt_ = 0, dt_used_ = 0, next_dt_ = 0, step_visc_max_ = 0;
  DtLimit next_limit_ = DtLimit::Initial, used_limit_ = DtLimit::Initial;
  DtEstimate last_estimate_;
  long step_ = 0;
  int nstep_dbc_ = 0;
  bool dbc_now_ = false;
  int ngrab_ = 0;
  double grab_energy_ = 0;
  std::vector<std::pair<double, std::string>> pvd_;
  std::ofstream diagnostics_, sphysics_log_;
  std::vector<double> scratch_;
  std::size_t pairs_total_ = 0;
  std::chrono::steady_clock::time_point wall_start_ = std::chrono::steady_clock::now();
  long first_step_ = 0;
  long evaluations_ = 0;
};

template <int Dim> RunSummary Simulation<Dim>::run() {
  const bool tty = opt_.progress && ::isatty(STDERR_FILENO);
  if (opt_.write_vtu) fs::create_directories(output_dir());
  if (opt_.sphysics_output) fs::create_directories(sphysics_dir());

  if (opt_.restart) {
    read_checkpoint();
    open_diagnostics(true);
    if (opt_.sphysics_output) sphysics_log_.open(sphysics_dir() / "sph.out", std::ios::app);
    std::printf("restarting at step %ld, t = %.9g s\n", step_, time_);
  } else {
    open_diagnostics(false);
    if (opt_.sphysics_output) {
      std::ofstream(sphysics_dir() / "DT") << " time dt1 dt2 dt_new\n";
      std::ofstream(sphysics_dir() / "ENERGY", std::ios::trunc);
      sphysics_log_.open(sphysics_dir() / "sph.out", std::ios::trunc);
      write_energy_row();
    }
    if (prm_.bubble_phase >= 0) fs::remove(run_path() / "bubble.csv");
    write_snapshot(0);
    write_bubble_row();
    used_limit_ = DtLimit::Initial;
    dt_used_ = dt_;
    write_diagnostics_row();
  }

  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const auto start = std::chrono::steady_clock::now();
  wall_start_ = start;
  first_step_ = step_;
  auto last_progress = start;
  const long start_step = step_;
  const double start_time = time_;
  const double end = prm_.time.end, out = prm_.time.output_interval, first = prm_.time.first_output;
  RunSummary summary;
  summary.particles = s_.size();

  while (time_ < end && !(opt_.max_steps >= 0 && step_ - start_step >= opt_.max_steps)) {
    // SPHysics decides at the start of a step whether the state after it is written.
    const bool sphysics_output_due = (time_ - first) - out * ngrab_ >= out;
    dt_used_ = dt_;
    used_limit_ = step_ == 0 && !opt_.restart ? DtLimit::Initial : next_limit_;
    if (prm_.time.scheme == TimeScheme::PredictorCorrector)
      step_predictor_corrector();
    else
      step_symplectic();
    if (prm_.shifting.enabled) apply_shifting();
    ++step_;
    check_state();
    if (sphysics_clock_) {
      dt_ = next_dt_;
      time_ += dt_; // SPHysics advances the clock by the new step
    } else {
      time_ += dt_used_;
      dt_ = next_dt_;
    }
    for (std::size_t k = 0; k < insertions_.size(); ++k)
      kernels::with_kernel<Dim>(prm_.kernel, prm_.h, [&](const auto& kernel) {
        return insert_gas<Dim>(s_, cells_, phases_, kernel, prm_.continuity, prm_.insertions[k],
                               prm_.spacing, time_, insertions_[k], next_id_);
      });

    const bool output_due =
        sphysics_clock_ ? sphysics_output_due : time_ >= first + (ngrab_ + 1) * out - 1e-9 * out;
    if (output_due) {
      ++ngrab_;
      // Output times a long step passed over are skipped, not written late; a step past
      // millions of them (a corrupt or extreme time step) jumps, rather than counting.
      if (!sphysics_clock_) {
        const double passed = (time_ - first) / out;
        if (passed - ngrab_ > 1e6)
          ngrab_ = static_cast<int>(std::min(std::floor(passed), 2.0e9));
        else
          while (time_ >= first + (ngrab_ + 1) * out - 1e-9 * out)
            ++ngrab_;
      }
      write_snapshot(ngrab_);
      write_bubble_row();
      if (opt_.sphysics_output) {
        char name[16];
        std::snprintf(name, sizeof name, "PART_%04d", ngrab_);
        write_sphysics_part(name);
      }
    }
    if (prm_.density_filter.type != DensityFilterType::None && prm_.density_filter.interval > 0 &&
        step_ % prm_.density_filter.interval == 0)
      apply_density_filter();
    if (opt_.sphysics_output) {
      if (grab_energy_ > out || time_ == first) {
        write_energy_row();
        grab_energy_ = 0;
      } else {
        grab_energy_ += dt_;
      }
    }
    if (opt_.diagnostics_every > 0 && step_ % opt_.diagnostics_every == 0) write_diagnostics_row();
    if (output_due && opt_.checkpoint_every > 0 && ngrab_ % opt_.checkpoint_every == 0)
      write_checkpoint();

    if (tty) {
      const auto now = std::chrono::steady_clock::now();
      if (std::chrono::duration<double>(now - last_progress).count() > 0.5) {
        last_progress = now;
        const double wall = std::chrono::duration<double>(now - start).count();
        const double rate = double(step_ - start_step) * double(s_.size()) / std::max(wall, 1e-9);
        const double eta = wall * (end - time_) / std::max(time_ - start_time, 1e-30);
        std::fprintf(
            stderr, "\r  step %ld  t = %.5g s  dt = %.3g s (%s)  %.3g particle-steps/s  ETA %s   ",
            step_, time_, dt_used_, to_string(used_limit_), rate, format_seconds(eta).c_str());
        std::fflush(stderr);
      }
    }
    if (g_stop_requested) {
      summary.interrupted = true;
      break;
    }
  }
  if (tty) std::fprintf(stderr, "\n");

  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // The checkpoint comes first, so that a continuation is the same as an uninterrupted run.
  write_checkpoint();
  const bool finished = time_ >= end;
  if (finished && (pvd_.empty() || pvd_.back().first != time_)) write_snapshot(ngrab_ + 1);
  // EPART: the final state, written like a snapshot (with its DT row).
  if (opt_.sphysics_output && finished) write_sphysics_part("EPART");
  flush_diagnostics();
  write_summary(finished              ? "finished"
                : summary.interrupted ? "interrupted"
                                      : "step limit",
                finished              ? ""
                : summary.interrupted ? "stopped by a signal; continue with --restart"
                                      : "stopped after --steps; continue with --restart",
                time_);

  summary.steps = step_ - start_step;
  summary.time = time_;
  summary.wall_seconds = wall;
  summary.particle_steps_per_second =
      double(summary.steps) * double(s_.size()) / std::max(wall, 1e-9);
  summary.pairs_per_second = double(pairs_total_) / std::max(wall, 1e-9);
  summary.neighbours_per_particle =
      evaluations_ > 0 ? double(pairs_total_) / double(evaluations_) / double(s_.size()) : 0.0;
  return summary;
}

} // namespace

RunSummary run_simulation(RunInput input, const RunOptions& options) {
  g_stop_requested = false;
  if (input.params.dimension == 2) return Simulation<2>(std::move(input), options).run();
  return Simulation<3>(std::move(input), options).run();
}

} // namespace intusph
