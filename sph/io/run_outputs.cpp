#include "sph/io/run_outputs.hpp"
#include "sph/solver/isa_dispatch.hpp"

#include "sph/io/error.hpp"
#include "sph/io/install_layout.hpp"
#include "sph/io/sphysics_format.hpp"
#include "sph/io/vtu_io.hpp"
#include "sph/parallel/mpi_world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>
#include <omp.h>
#include <sstream>
#include <sys/resource.h>

namespace intusph {

namespace fs = std::filesystem;

namespace {

// A text output that could not take a row (a full disk) stops the run with exit 4 at once,
// rather than carrying on with rows silently lost. (A buffered stream reports the failure
// when its buffer is written, within a few kilobytes.)
void check_written(const std::ostream& out, const fs::path& file) {
  if (!out) throw OutputError(file.string() + ": write failed (disk full?); the run stopped here");
}

std::uint64_t size_or_zero(const fs::path& file) {
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  return ec ? 0 : size;
}

std::string json_string(const std::string& text) {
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
}

// The particles' slots in id order (a distributed run's piece holds some of the ids).
template <int Dim, class Real>
std::vector<std::size_t> slots_by_id(const ParticleState<Dim, Real>& s) {
  std::vector<std::size_t> by_id(s.size());
  std::iota(by_id.begin(), by_id.end(), std::size_t{0});
  std::sort(by_id.begin(), by_id.end(),
            [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
  return by_id;
}

} // namespace

template <int Dim, class Real> ParticleSet to_particle_set(const ParticleState<Dim, Real>& s) {
  const auto ax = physical_axes<Dim>();
  const std::size_t n = s.size();
  const std::vector<std::size_t> by_id = slots_by_id(s);
  ParticleSet out;
  out.dimension = Dim;
  out.reserve(n);
  for (std::size_t row = 0; row < n; ++row) {
    const std::size_t i = by_id[row];
    double pos[3] = {0, 0, 0}, vel[3] = {0, 0, 0};
    for (int d = 0; d < Dim; ++d)
      pos[ax[d]] = s.x[d][i], vel[ax[d]] = s.v[d][i];
    const std::uint8_t kind = s.kind[i] == kInactive ? std::uint8_t{kFluid} : s.kind[i];
    out.push_back(pos[0], pos[1], pos[2], vel[0], vel[1], vel[2], s.rho[i], s.p[i], s.mass[i],
                  s.phase[i], static_cast<ParticleKind>(kind));
    out.id.back() = s.id[i];
  }
  return out;
}

template <int Dim, class Real>
RunOutputs<Dim, Real>::RunOutputs(OutputSelection selection, const Params& prm)
    : selection_(std::move(selection)), case_name_(prm.case_name),
      track_bubble_(prm.bubble_phase >= 0), thermal_(prm.thermal.enabled),
      implicit_(prm.implicit_viscosity.enabled ||
                (prm.thermal.enabled && prm.thermal.solver == ThermalOptions::Solver::Implicit)),
      coating_(prm.bubble_gas.enabled) {
  for (const auto& ph : prm.phases)
    rho0_.push_back(ph.rho0), phase_names_.push_back(ph.name);
  const auto ax = physical_axes<Dim>();
  for (int d = 0; d < Dim; ++d)
    gravity_[d] = prm.gravity[static_cast<std::size_t>(ax[d])];
}

namespace {
// The snapshot files of an earlier run: output/PART_nnnn.vtu and .pvtu, their pieces,
// particles.pvd, last_good.vtu; sphysics/PART_nnnn and EPART.
std::size_t remove_earlier_snapshots(const fs::path& output, const fs::path& sphysics) {
  std::size_t removed = 0;
  std::error_code ec;
  const auto sweep = [&](const fs::path& dir, auto&& ours) {
    if (!fs::is_directory(dir, ec)) return;
    std::vector<fs::path> doomed; // listed first: removing while iterating is unspecified
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.is_regular_file(ec) && ours(entry.path().filename().string()))
        doomed.push_back(entry.path());
    for (const auto& file : doomed)
      removed += fs::remove(file, ec) ? 1 : 0;
  };
  const auto snapshot = [](const std::string& name) {
    return (name.starts_with("PART_") && (name.ends_with(".vtu") || name.ends_with(".pvtu"))) ||
           name == "particles.pvd" || name == "last_good.vtu";
  };
  sweep(output, snapshot);
  sweep(output / "pieces", [](const std::string& name) { return name.starts_with("PART_"); });
  sweep(sphysics,
        [](const std::string& name) { return name.starts_with("PART_") || name == "EPART"; });
  return removed;
}
} // namespace

template <int Dim, class Real> std::size_t RunOutputs<Dim, Real>::open(bool restart) {
  if (!root()) return 0; // rank 0 writes every file but the snapshot pieces
  const std::size_t removed = restart ? 0 : remove_earlier_snapshots(output_dir(), sphysics_dir());
  if (selection_.vtu) fs::create_directories(output_dir());
  if (selection_.vtu && MpiWorld::get().distributed())
    fs::create_directories(output_dir() / "pieces");
  if (selection_.sphysics) fs::create_directories(sphysics_dir());
  const fs::path file = run_path() / "diagnostics.csv";
  diagnostics_.open(file, restart ? std::ios::app : std::ios::trunc);
  if (!diagnostics_) throw OutputError(file.string() + ": cannot write");
  if (restart) {
    if (selection_.sphysics) sphysics_log_.open(sphysics_dir() / "sph.out", std::ios::app);
    return removed;
  }
  // Every column names its unit (SI; C for temperatures). A 2-D run is a slab 1 m deep, so
  // its masses and energies are per metre of depth (kg/m, J/m) under the same names.
  diagnostics_ << "step,time_s,dt_s,dt_limit,dt_force_s,dt_sound_viscous_s,total_mass_kg,"
                  "kinetic_energy_J,potential_energy_J,max_speed_m_s,rho_min_kg_m3,rho_max_kg_m3,"
                  "p_min_Pa,p_max_Pa,fluid,boundary,inactive,inserted_particles,inserted_mass_kg";
  // Thermal runs: fluid temperatures (C); implicit runs: the step's CG iterations.
  if (thermal_) diagnostics_ << ",T_min_C,T_max_C,T_mean_C";
  if (implicit_) diagnostics_ << ",cg_iterations_viscous,cg_iterations_thermal";
  // Bubble-gas runs: the coating's expansion and the gas's accounts (kg; kg/m in 2-D).
  if (coating_)
    diagnostics_ << ",expansion_ratio,coating_thickness_m,bubbles,gas_in_bubbles_kg,gas_vented_kg,"
                    "gas_converted_kg,gas_balance_error";
  diagnostics_ << "\n";
  if (selection_.sphysics) {
    std::ofstream(sphysics_dir() / "DT") << " time dt1 dt2 dt_new\n";
    std::ofstream(sphysics_dir() / "ENERGY", std::ios::trunc);
    sphysics_log_.open(sphysics_dir() / "sph.out", std::ios::trunc);
  }
  if (track_bubble_) fs::remove(run_path() / "bubble.csv");
  if (coating_) {
    const char* volume = Dim == 2 ? "area_m2" : "volume_m3";
    std::ofstream bubbles(run_path() / "bubbles.csv", std::ios::trunc);
    bubbles
        << "# one row per bubble per output; 2-D volumes are per unit depth (m^2), masses kg/m\n"
        << "time_s,bubble," << volume
        << ",equivalent_radius_m,centroid_x_m,centroid_y_m,centroid_z_m,gas_mass_kg,"
           "pressure_Pa,gauge_pressure_Pa,temperature_C\n";
    check_written(bubbles, run_path() / "bubbles.csv");
    std::ofstream events(run_path() / "bubble_events.csv", std::ios::trunc);
    events << "time_s,event,bubble,from,gas_mass_kg\n";
    check_written(events, run_path() / "bubble_events.csv");
  }
  return removed;
}

template <int Dim, class Real>
void RunOutputs<Dim, Real>::bubbles_rows(const std::vector<BubbleRecord>& bubbles, double time) {
  if (!coating_ || !root()) return;
  const fs::path file = run_path() / "bubbles.csv";
  std::ofstream out(file, std::ios::app);
  const auto ax = physical_axes<Dim>();
  for (const auto& b : bubbles) {
    double c3[3] = {0, 0, 0};
    for (int d = 0; d < Dim; ++d)
      c3[ax[d]] = b.centroid[static_cast<std::size_t>(d)];
    char line[400];
    std::snprintf(line, sizeof line, "%.12g,%lld,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.6g\n",
                  time, static_cast<long long>(b.id), b.volume, b.radius, c3[0], c3[1], c3[2],
                  b.gas_mass, b.pressure, b.gauge, b.temperature);
    out << line;
  }
  out.flush();
  check_written(out, file);
}

template <int Dim, class Real>
void RunOutputs<Dim, Real>::bubble_events(const std::vector<BubbleEvent>& events) {
  if (!coating_ || !root() || events.empty()) return;
  const fs::path file = run_path() / "bubble_events.csv";
  std::ofstream out(file, std::ios::app);
  for (const auto& e : events) {
    std::ostringstream ids; // space-separated: the column stays one CSV field
    for (std::size_t k = 0; k < e.from.size(); ++k)
      ids << (k ? " " : "") << e.from[k];
    const std::string from = ids.str();
    char line[400];
    std::snprintf(line, sizeof line, "%.12g,%s,%lld,%s,%.9g\n", e.time, e.kind.c_str(),
                  static_cast<long long>(e.bubble), from.c_str(), e.gas_mass);
    out << line;
  }
  out.flush();
  check_written(out, file);
}

template <int Dim, class Real>
void RunOutputs<Dim, Real>::snapshot(const ParticleState<Dim, Real>& s,
                                     const std::vector<double>& divergence_of_position,
                                     double surface_threshold, double time, int index) {
  if (!selection_.vtu) return;
  const MpiWorld& world = MpiWorld::get();
  char name[48];
  std::snprintf(name, sizeof name, "PART_%04d.vtu", index);
  // The divergence of position (5.71) and the surface flag it implies, in output (id) order.
  std::vector<double> div_r(s.size()), surface(s.size());
  const std::vector<std::size_t> by_id = slots_by_id(s);
  for (std::size_t row = 0; row < s.size(); ++row) {
    const std::size_t i = by_id[row];
    div_r[row] = divergence_of_position[i];
    surface[row] = s.kind[i] == kFluid && divergence_of_position[i] < surface_threshold ? 1.0 : 0.0;
  }
  std::vector<ExtraField> extra = {{"divergence_of_position", &div_r, false},
                                   {"free_surface", &surface, true}};
  const SnapshotInfo info{time, phase_names_};
  // Thermal runs: the temperature (C) and, where it follows T, the dynamic viscosity (Pa s).
  std::vector<double> temperature, viscosity, conversion;
  thermal_fields(s, by_id, temperature, viscosity, extra);
  if (!s.conversion.empty()) {
    conversion.resize(s.size());
    for (std::size_t row = 0; row < s.size(); ++row)
      conversion[row] = s.conversion[by_id[row]];
    extra.push_back({"conversion", &conversion});
  }
  if (world.distributed()) {
    // One piece per rank, then rank 0's .pvtu over them once all are in place.
    const auto piece = [&](int rank) {
      char text[64];
      std::snprintf(text, sizeof text, "pieces/PART_%04d_r%04d.vtu", index, rank);
      return std::string(text);
    };
    write_particles_vtu(to_particle_set(s), (output_dir() / piece(world.rank())).string(), extra,
                        info);
    world.barrier();
    std::snprintf(name, sizeof name, "PART_%04d.pvtu", index);
    pvd_.emplace_back(time, name);
    if (!root()) return;
    std::vector<std::string> pieces;
    for (int r = 0; r < world.size(); ++r)
      pieces.push_back(piece(r));
    write_pvtu((output_dir() / name).string(), pieces, extra);
  } else {
    write_particles_vtu(to_particle_set(s), (output_dir() / name).string(), extra, info);
    pvd_.emplace_back(time, name);
  }
  write_pvd((output_dir() / "particles.pvd").string(), pvd_);
}

template <int Dim, class Real>
void RunOutputs<Dim, Real>::thermal_fields(const ParticleState<Dim, Real>& s,
                                           const std::vector<std::size_t>& by_id,
                                           std::vector<double>& temperature,
                                           std::vector<double>& viscosity,
                                           std::vector<ExtraField>& extra) const {
  if (s.thermal()) {
    temperature.resize(s.size());
    for (std::size_t row = 0; row < s.size(); ++row)
      temperature[row] = s.temperature[by_id[row]];
    extra.push_back({"temperature", &temperature});
  }
  if (!s.nu.empty()) {
    viscosity.resize(s.size());
    for (std::size_t row = 0; row < s.size(); ++row) {
      const std::size_t i = by_id[row];
      viscosity[row] = double(s.nu[i]) * rho0_[static_cast<std::size_t>(s.phase[i])];
    }
    extra.push_back({"dynamic_viscosity", &viscosity});
  }
}

template <int Dim, class Real>
void RunOutputs<Dim, Real>::bubble_row(const BubbleMeasurement<Dim>& bubble, double time) {
  if (!track_bubble_ || !root()) return;
  const fs::path file = run_path() / "bubble.csv";
  const bool fresh = !fs::exists(file);
  std::ofstream out(file, std::ios::app);
  if (fresh)
    out << "time_s,centre_x_m,centre_y_m,centre_z_m,radius_interface_m,radius_volume_m,gas_mass_"
           "kg,gas_particles,interface_particles\n";
  const auto ax = physical_axes<Dim>();
  double c3[3] = {0, 0, 0};
  for (int d = 0; d < Dim; ++d)
    c3[ax[d]] = bubble.gas.centre[d];
  char line[320];
  std::snprintf(line, sizeof line, "%.12g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%zu,%zu\n", time, c3[0],
                c3[1], c3[2], bubble.radius_interface, bubble.radius_volume, bubble.gas.mass,
                bubble.gas.count, bubble.interface_particles);
  out << line;
  out.flush();
  check_written(out, file);
}

template <int Dim, class Real>
void RunOutputs<Dim, Real>::diagnostics_row(const ParticleState<Dim, Real>& s,
                                            const StepRecord& step) {
  double mass = 0, ek = 0, ep = 0, vmax = 0, rmin = 1e300, rmax = -1e300, pmin = 1e300,
         pmax = -1e300, tmin = 1e300, tmax = -1e300, tsum = 0;
  std::size_t fluid = 0, boundary = 0, inactive = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.kind[i] == kInactive) {
      ++inactive;
      continue;
    }
    if (s.kind[i] != kFluid) {
      ++boundary;
      continue;
    }
    ++fluid;
    // Sums in double whatever the fields' precision.
    double v2 = 0, gz = 0;
    for (int d = 0; d < Dim; ++d) {
      const double v = s.v[d][i];
      v2 += v * v, gz -= gravity_[d] * s.x[d][i];
    }
    const double m = s.mass[i], rho = s.rho[i], p = s.p[i];
    mass += m;
    ek += 0.5 * m * v2;
    ep += m * gz;
    vmax = std::max(vmax, std::sqrt(v2));
    rmin = std::min(rmin, rho), rmax = std::max(rmax, rho);
    pmin = std::min(pmin, p), pmax = std::max(pmax, p);
    if (thermal_) {
      const double T = s.temperature[i];
      tmin = std::min(tmin, T), tmax = std::max(tmax, T), tsum += T;
    }
  }
  const MpiWorld& world = MpiWorld::get();
  if (world.distributed()) {
    mass = world.sum(mass), ek = world.sum(ek), ep = world.sum(ep), vmax = world.max(vmax);
    rmin = world.min(rmin), rmax = world.max(rmax), pmin = world.min(pmin), pmax = world.max(pmax);
    std::vector<std::uint64_t> counts = {fluid, boundary, inactive};
    world.sum_in_place(counts);
    fluid = counts[0], boundary = counts[1], inactive = counts[2];
  }
  if (!root()) return;
  char line[512];
  std::snprintf(line, sizeof line,
                "%ld,%.12g,%.6g,%s,%.6g,%.6g,%.12g,%.9g,%.9g,%.6g,%.9g,%.9g,%.9g,%.9g,%zu,%zu,%"
                "zu,%llu,%.9g\n",
                step.step, step.time, step.dt_used, to_string(step.limit), step.estimate.dt_force,
                step.estimate.dt_sound_viscous, mass, ek, ep, vmax, rmin, rmax, pmin, pmax, fluid,
                boundary, inactive, static_cast<unsigned long long>(step.inserted_particles),
                step.inserted_mass);
  const bool more = thermal_ || implicit_ || coating_;
  if (more) line[std::strlen(line) - 1] = '\0'; // the row goes on
  diagnostics_ << line;
  if (thermal_) {
    std::snprintf(line, sizeof line, ",%.9g,%.9g,%.9g", tmin, tmax,
                  tsum / double(std::max<std::size_t>(fluid, 1)));
    diagnostics_ << line;
  }
  if (implicit_) diagnostics_ << "," << step.viscous_iterations << "," << step.thermal_iterations;
  if (coating_)
    for (double value : step.coating) {
      std::snprintf(line, sizeof line, ",%.9g", value);
      diagnostics_ << line;
    }
  if (more) diagnostics_ << "\n";
  check_written(diagnostics_, run_path() / "diagnostics.csv");
}

template <int Dim, class Real>
void RunOutputs<Dim, Real>::energy_row(const ParticleState<Dim, Real>& s, double time) {
  if (!selection_.sphysics) return;
  const double g =
      std::sqrt(std::inner_product(gravity_.begin(), gravity_.end(), gravity_.begin(), 0.0));
  double ek_f = 0, ep_f = 0, ek_b = 0, ep_b = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    double v2 = 0;
    for (int d = 0; d < Dim; ++d) {
      const double v = s.v[d][i];
      v2 += v * v;
    }
    const double m = s.mass[i];
    const double ek = 0.5 * m * v2, ep = g * m * s.x[Dim - 1][i];
    if (s.kind[i] == kFluid)
      ek_f += ek, ep_f += ep;
    else if (s.kind[i] != kInactive)
      ek_b += ek, ep_b += ep;
  }
  const MpiWorld& world = MpiWorld::get();
  ek_f = world.sum(ek_f), ep_f = world.sum(ep_f), ek_b = world.sum(ek_b), ep_b = world.sum(ep_b);
  if (!root()) return;
  std::ofstream out(sphysics_dir() / "ENERGY", std::ios::app);
  for (double value : {time, ek_f, ep_f, 0.0, ek_b, ep_b, 0.0})
    out << sphysics::e16_8(value);
  out << "\n";
  out.flush();
  check_written(out, sphysics_dir() / "ENERGY");
}

template <int Dim, class Real>
void RunOutputs<Dim, Real>::sphysics_part(const ParticleState<Dim, Real>& s,
                                          const std::string& name, long step, double time,
                                          double dt, const DtEstimate& estimate) {
  if (!selection_.sphysics || !root()) return; // rank 0 holds the gathered state
  sphysics::write_part(to_particle_set(s), Dim, (sphysics_dir() / name).string());
  // poute's log lines: the snapshot, the step count after the step, the time and new dt.
  if (name != "EPART") log_line(" " + name, false);
  log_line(" In poute_2D, itime = " + sphysics::list_int(step), false);
  log_line(" time, dt  " + sphysics::list_real4(static_cast<float>(time)) +
               sphysics::list_real4(static_cast<float>(dt)),
           false);
  std::ofstream dt_file(sphysics_dir() / "DT", std::ios::app);
  dt_file << sphysics::list_real4(static_cast<float>(time))
          << sphysics::list_real4(static_cast<float>(estimate.dt_force))
          << sphysics::list_real4(static_cast<float>(estimate.dt_sound_viscous))
          << sphysics::list_real4(static_cast<float>(estimate.dt_new)) << "\n";
  dt_file.flush();
  check_written(dt_file, sphysics_dir() / "DT");
}

template <int Dim, class Real>
void RunOutputs<Dim, Real>::log_line(const std::string& text, bool to_stdout) {
  if (!root()) return;
  if (to_stdout) std::printf("%s\n", text.c_str());
  if (sphysics_log_.is_open()) {
    sphysics_log_ << text << "\n";
    check_written(sphysics_log_, sphysics_dir() / "sph.out");
  }
}

template <int Dim, class Real>
std::string RunOutputs<Dim, Real>::last_good(const ParticleState<Dim, Real>& s,
                                             double time) noexcept {
  try {
    // Written with --no-vtu too: a breakdown is what the file is for.
    if (!root()) return ""; // rank 0 holds the gathered state
    fs::create_directories(output_dir());
    const std::string file = (output_dir() / "last_good.vtu").string();
    std::vector<ExtraField> extra;
    std::vector<double> temperature, viscosity;
    thermal_fields(s, slots_by_id(s), temperature, viscosity, extra);
    write_particles_vtu(to_particle_set(s), file, extra, SnapshotInfo{time, phase_names_});
    return "; last good state (t = " + std::to_string(time) + " s) written to " + file;
  } catch (const std::exception&) {
    return "";
  }
}

namespace {
// The process's peak resident memory so far (what the benchmark's bytes per particle are
// measured from).
double peak_resident_bytes() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) * 1024.0;
}
} // namespace

// RUNDIR/summary.json, for scripts and batch studies: what ran, how far, how fast and why
// it ended. Written at every end of a run (finished, step limit, Ctrl-C, breakdown), through
// a temporary name so a reader never sees half of it.
template <int Dim, class Real>
void RunOutputs<Dim, Real>::summary(const ParticleState<Dim, Real>& s, const RunEnd& end) const {
  std::size_t fluid = 0, boundary = 0, inactive = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    (s.kind[i] == kFluid ? fluid : s.kind[i] == kInactive ? inactive : boundary)++;
  const MpiWorld& world = MpiWorld::get();
  std::vector<std::uint64_t> counts = {fluid, boundary, inactive, s.size()};
  world.sum_in_place(counts);
  fluid = counts[0], boundary = counts[1], inactive = counts[2];
  const std::size_t total = counts[3];
  // Peak memory of the largest rank, and the layout.
  const double peak = world.max(peak_resident_bytes());
  if (!root()) return;
  char ranks[96];
  std::snprintf(ranks, sizeof ranks, "  \"mpi_ranks\": %d,\n", world.size());
  // The loop's rates, and the steady ones: the first step left out where there are more.
  const double loop = std::max(end.loop_wall_seconds, 1e-9);
  const bool steady = end.steps_this_run > 1 && end.loop_wall_seconds > end.first_step_wall_seconds;
  const double steady_wall = steady ? end.loop_wall_seconds - end.first_step_wall_seconds : loop;
  const double steady_steps = double(steady ? end.steps_this_run - 1 : end.steps_this_run);
  const double steady_pairs = double(steady ? end.pairs - end.first_step_pairs : end.pairs);
  char timing[640];
  std::snprintf(timing, sizeof timing,
                "  \"loop_wall_time_s\": %.6g,\n  \"first_step_wall_time_s\": %.6g,\n"
                "  \"final_output_wall_time_s\": %.6g,\n  \"pair_interactions\": %llu,\n"
                "  \"pair_interactions_per_s\": %.6g,\n"
                "  \"steady_pair_interactions_per_s\": %.6g,\n"
                "  \"steady_particle_steps_per_s\": %.6g,\n"
                "  \"steps_on_fewer_threads\": %ld,\n",
                end.loop_wall_seconds, end.first_step_wall_seconds,
                std::max(end.wall_seconds - end.loop_wall_seconds, 0.0),
                static_cast<unsigned long long>(end.pairs), double(end.pairs) / loop,
                steady_pairs / steady_wall, steady_steps * double(total) / steady_wall,
                end.steps_below_max);
  char numbers[768];
  std::snprintf(numbers, sizeof numbers,
                "  \"dimension\": %d,\n"
                "  \"particles\": {\"total\": %zu, \"fluid\": %zu, \"boundary\": %zu, "
                "\"inactive\": %zu},\n"
                "  \"steps\": %ld,\n  \"steps_this_run\": %ld,\n"
                "  \"physical_time_s\": %.12g,\n  \"end_time_s\": %.12g,\n"
                "  \"wall_time_s\": %.6g,\n  \"particle_steps_per_s\": %.6g,\n"
                "  \"threads\": %d,\n  \"precision\": \"%s\",\n  \"isa\": \"%s\",\n"
                "  \"peak_resident_bytes\": %.0f,\n  \"last_good_time_s\": %.12g,\n",
                Dim, total, fluid, boundary, inactive, end.steps, end.steps_this_run, end.time,
                end.end_time, end.wall_seconds, double(end.steps_this_run) * double(total) / loop,
                end.threads, sizeof(Real) == 4 ? "float" : "double", build_isa(), peak,
                end.last_good_time);
  const fs::path file = run_path() / "summary.json", part = run_path() / "summary.json.part";
  {
    std::ofstream out(part);
    out << "{\n  \"tool\": \"intusph-sph\",\n  \"version\": " << json_string(intusph_version())
        << ",\n  \"commit\": " << json_string(intusph_commit())
        << ",\n  \"case\": " << json_string(case_name_)
        << ",\n  \"run_directory\": " << json_string(selection_.run_dir) << ",\n"
        << numbers << timing << ranks << end.extra_json
        << "  \"exit_reason\": " << json_string(end.reason)
        << ",\n  \"message\": " << json_string(end.message) << "\n}\n";
    out.flush();
    if (!out) {
      std::error_code ignored;
      fs::remove(part, ignored);
      throw OutputError(file.string() + ": cannot write (read-only folder or full disk?); the " +
                        "summary of an earlier run there is not this run's");
    }
  }
  std::error_code ec;
  fs::rename(part, file, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(part, ignored);
    throw OutputError(file.string() + ": cannot be replaced (" + ec.message() + ")");
  }
}

template <int Dim, class Real> bool RunOutputs<Dim, Real>::root() const {
  return MpiWorld::get().root();
}

template <int Dim, class Real> void RunOutputs<Dim, Real>::flush() {
  if (diagnostics_.is_open()) diagnostics_.flush();
  if (sphysics_log_.is_open()) sphysics_log_.flush();
}

template <int Dim, class Real> CheckpointOutputSizes RunOutputs<Dim, Real>::sizes() {
  flush(); // the sizes are those of complete rows
  const auto sphysics_size = [&](const char* name) {
    return selection_.sphysics ? size_or_zero(sphysics_dir() / name) : std::uint64_t{0};
  };
  return {size_or_zero(run_path() / "diagnostics.csv"),
          sphysics_size("DT"),
          sphysics_size("ENERGY"),
          sphysics_size("sph.out"),
          size_or_zero(run_path() / "bubble.csv"),
          size_or_zero(run_path() / "bubbles.csv"),
          size_or_zero(run_path() / "bubble_events.csv")};
}

// A file shorter than the checkpoint says was changed since, and is refused rather than
// padded; nothing is cut until every file has passed.
template <int Dim, class Real>
void RunOutputs<Dim, Real>::resume(const CheckpointOutputSizes& sizes,
                                   std::vector<std::pair<double, std::string>> pvd) {
  pvd_ = std::move(pvd);
  if (!root()) return;
  std::vector<std::pair<fs::path, std::uint64_t>> outputs = {
      {run_path() / "bubble.csv", sizes.bubble},
      {run_path() / "diagnostics.csv", sizes.diagnostics}};
  if (coating_)
    outputs.insert(outputs.end(), {{run_path() / "bubbles.csv", sizes.bubbles},
                                   {run_path() / "bubble_events.csv", sizes.bubble_events}});
  if (selection_.sphysics)
    outputs.insert(outputs.end(), {{sphysics_dir() / "DT", sizes.dt},
                                   {sphysics_dir() / "ENERGY", sizes.energy},
                                   {sphysics_dir() / "sph.out", sizes.log}});
  for (const auto& [output, size] : outputs)
    if (fs::exists(output) && fs::file_size(output) < size)
      throw InputError(output.string() + ": shorter than the checkpoint says (" +
                       std::to_string(fs::file_size(output)) + " < " + std::to_string(size) +
                       " bytes); the run directory was changed after the checkpoint");
  for (const auto& [output, size] : outputs)
    if (fs::exists(output)) fs::resize_file(output, size);
  if (selection_.vtu) {
    fs::create_directories(output_dir());
    write_pvd((output_dir() / "particles.pvd").string(), pvd_);
  }
}

template ParticleSet to_particle_set<2>(const ParticleState<2, double>&);
template ParticleSet to_particle_set<3>(const ParticleState<3, double>&);
template ParticleSet to_particle_set<2>(const ParticleState<2, float>&);
template ParticleSet to_particle_set<3>(const ParticleState<3, float>&);
template class RunOutputs<2, double>;
template class RunOutputs<3, double>;
template class RunOutputs<2, float>;
template class RunOutputs<3, float>;

} // namespace intusph
