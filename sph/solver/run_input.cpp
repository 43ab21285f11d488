#include "sph/solver/run_input.hpp"

#include "sph/io/error.hpp"
#include "sph/io/sphysics_format.hpp"
#include "sph/io/vtu_io.hpp"
#include "sph/physics/equation_of_state.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace intusph {

namespace fs = std::filesystem;

void check_weak_compressibility(const Params& prm, const std::string& source) {
  // The pressure difference between two phases at their reference densities drives speeds
  // up to U = sqrt(2 dp / rho0) in the lighter one; weakly compressible SPH needs the Mach
  // number U / c0 well below one (density errors ~ Ma^2). Refused above 0.3. A reservoir
  // phase is not checked as the driven one: its pressure is held, not read from its
  // density, so its sound speed bounds no density error (the phases it drives are checked).
  // With the implicit viscous step the melt creeps: the speed is bounded by the viscous one,
  // dp L / (4 eta) for the larger dynamic viscosity of the pair and the domain's largest
  // extent L (a bubble's Stokes growth), whichever is lower.
  double worst_mach = 0, worst_dp = 0, worst_speed = 0;
  std::size_t worst = 0;
  std::string worst_other;
  double extent = 0;
  for (int axis = 0; axis < 3; ++axis)
    extent = std::max(extent, prm.domain_max[axis] - prm.domain_min[axis]);
  for (std::size_t a = 0; a < prm.phases.size(); ++a) {
    const Phase& pa = prm.phases[a];
    if (pa.reservoir) continue;
    for (std::size_t b = 0; b < prm.phases.size(); ++b) {
      if (a == b) continue;
      const Phase& pb = prm.phases[b];
      const double dp = std::fabs(eos_pressure(pa, pa.rho0) - eos_pressure(pb, pb.rho0));
      double speed = std::sqrt(2.0 * dp / pa.rho0);
      if (prm.implicit_viscosity.enabled) {
        const double eta = std::max(pa.rho0 * pa.viscosity, pb.rho0 * pb.viscosity);
        if (eta > 0) speed = std::min(speed, dp * extent / (4.0 * eta));
      }
      const double mach = speed / pa.sound_speed;
      if (mach > worst_mach)
        worst_mach = mach, worst_dp = dp, worst_speed = speed, worst = a, worst_other = pb.name;
    }
  }
  if (worst_mach > 0.3) {
    const Phase& pa = prm.phases[worst];
    char text[512];
    std::snprintf(
        text, sizeof text,
        ": phase '%s': the pressure difference of %.6g Pa to phase '%s' drives speeds up to "
        "%.4g m/s (sqrt(2 dp / rho0), or dp L / (4 eta) in a creeping melt), Mach %.3g at "
        "sound_speed %.4g m/s; weakly compressible "
        "SPH needs Mach < 0.3 (sound_speed >= %.4g m/s, or a smaller difference)",
        pa.name.c_str(), worst_dp, worst_other.c_str(), worst_speed, worst_mach, pa.sound_speed,
        worst_speed / 0.3);
    throw InputError(source + text);
  }
}

namespace {
// What params.yaml says of the particles, checked before the run (exit 2) rather than met in
// its first step (a fluid particle outside the domain was a breakdown, exit 3): each phase's
// fluid particle count, and every fluid particle inside the domain (along the axes that are
// not periodic, within half a spacing).
void check_against_params(const Params& prm, const ParticleSet& p, const std::string& params_file,
                          const std::string& particle_file) {
  std::vector<std::size_t> fluid(prm.phases.size(), 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p.kind[i] != static_cast<std::uint8_t>(ParticleKind::Fluid)) continue;
    const int ph = p.phase[i];
    if (ph >= 0 && static_cast<std::size_t>(ph) < fluid.size())
      ++fluid[static_cast<std::size_t>(ph)];
    const double x[3] = {p.x[i], p.y[i], p.z[i]};
    for (int a = 0; a < 3; ++a) {
      if (prm.dimension == 2 && a == 1) continue;
      const auto k = static_cast<std::size_t>(a);
      if (prm.periodic[k]) continue;
      const double tolerance = 0.5 * prm.spacing;
      if (x[a] < prm.domain_min[k] - tolerance || x[a] > prm.domain_max[k] + tolerance) {
        char text[256];
        std::snprintf(text, sizeof text,
                      ": fluid particle %zu (phase %s) lies at %c = %.9g m, outside the domain "
                      "(%.9g to %.9g m along %c in params.yaml)",
                      i, prm.phases[static_cast<std::size_t>(ph)].name.c_str(), "xyz"[a], x[a],
                      prm.domain_min[k], prm.domain_max[k], "xyz"[a]);
        throw InputError(particle_file + text);
      }
    }
  }
  for (std::size_t k = 0; k < fluid.size(); ++k)
    if (fluid[k] != prm.phases[k].fluid_particles)
      throw InputError(params_file + ": phase '" + prm.phases[k].name + "' has fluid_particles: " +
                       std::to_string(prm.phases[k].fluid_particles) + ", but " + particle_file +
                       " holds " + std::to_string(fluid[k]) + " fluid particles of it");
}
} // namespace

RunInput load_run(const std::string& run_dir) {
  RunInput in;
  const fs::path dir(run_dir);
  if (!fs::is_directory(dir)) throw InputError(run_dir + ": run directory not found");
  if (fs::exists(dir / "params.yaml")) {
    in.source = (dir / "params.yaml").string();
    in.params = read_params(in.source);
    const std::string particle_file = (dir / in.params.particle_file).string();
    in.particles = read_particles_vtu(particle_file, in.params.dimension);
    in.sphysics_clock = in.params.sphysics.present;
    if (in.particles.size() != in.params.total_particles)
      throw InputError(
          particle_file + ": holds " + std::to_string(in.particles.size()) +
          " particles, params.yaml says total = " + std::to_string(in.params.total_particles));
    check_against_params(in.params, in.particles, in.source, particle_file);
  } else if (fs::exists(dir / "INDAT")) {
    in.source = (dir / "INDAT").string();
    const sphysics::Indat indat = sphysics::read_indat(in.source);
    const int dimension = sphysics::indat_dimension(indat);
    in.params = sphysics::params_from_indat(indat, dimension, in.source);
    in.particles = sphysics::read_part(
        (dir / "IPART").string(), dimension, in.params.total_particles,
        in.params.fixed_boundary_particles + in.params.moving_boundary_particles,
        in.params.fixed_boundary_particles);
    sphysics::apply_periodic_window(in.params, in.particles);
    in.sphysics_clock = true;
  } else {
    throw InputError(run_dir + ": neither params.yaml (intusph-gen) nor INDAT (SPHysics) found");
  }
  if (in.params.moving_boundary_particles > 0)
    throw InputError(in.source + ": moving boundary particles are not supported yet (" +
                     std::to_string(in.params.moving_boundary_particles) + " given)");
  const auto nphases = static_cast<int>(in.params.phases.size());
  for (std::size_t i = 0; i < in.particles.size(); ++i) {
    const int ph = in.particles.phase[i];
    if (ph < 0 || ph >= nphases)
      throw InputError(in.source + ": particle " + std::to_string(i) + " has phase id " +
                       std::to_string(ph) + ", but only phases 0.." + std::to_string(nphases - 1) +
                       " are defined");
    for (double value : {in.particles.x[i], in.particles.y[i], in.particles.z[i],
                         in.particles.rho[i], in.particles.mass[i]})
      if (!std::isfinite(value))
        throw InputError(in.source + ": particle " + std::to_string(i) + " has a non-finite field");
    if (!(in.particles.rho[i] > 0) || !(in.particles.mass[i] > 0))
      throw InputError(in.source + ": particle " + std::to_string(i) +
                       " has non-positive density or mass");
  }
  const ViscosityModel model = in.params.phases.front().viscosity_model;
  for (const auto& ph : in.params.phases)
    if (ph.viscosity_model != model)
      throw InputError(
          in.source + ": phase '" + ph.name +
          "' uses another viscosity model; all phases must share one (artificial or laminar)");
  check_weak_compressibility(in.params, in.source);
  return in;
}

} // namespace intusph
