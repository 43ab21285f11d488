// The mapping between an original SPHysics INDAT and intusph's native parameters, both ways
// (what SPHysics getdata reads, and what `intusph-gen --format sphysics` writes so the
// original solver accepts it); the file formats themselves are in sphysics_format.cpp.
#include "sph/io/error.hpp"
#include "sph/io/sphysics_format.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace intusph::sphysics {

void apply_periodic_window(Params& prm, const ParticleSet& particles) {
  if (!prm.periodic[0]) return;
  float lo = 3.0e38f, hi = -3.0e38f;
  bool any = false;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.kind[i] == static_cast<std::uint8_t>(ParticleKind::Fluid)) continue;
    const float x = static_cast<float>(particles.x[i]);
    lo = std::min(lo, x), hi = std::max(hi, x), any = true;
  }
  if (!any) return; // no boundary particles: the domain's own window stands
  const float vnorm_mass = prm.lattice == LatticeType::BodyCentredCubic ? 0.5f : 1.0f;
  prm.domain_min[0] = static_cast<double>(lo);
  prm.domain_max[0] = static_cast<double>(hi + vnorm_mass * static_cast<float>(prm.spacing));
}

int indat_dimension(const Indat& data) {
  return (data[indat::vly] == 0.0 && data[indat::dy] == 0.0) ? 2 : 3;
}

Params params_from_indat(const Indat& d, int dimension, const std::string& source) {
  auto unsupported = [&](int entry, const std::string& what) {
    throw InputError(source + ":" + std::to_string(d.line_of(entry)) + ": " + what +
                     " is not supported by intusph (docs/sph-guide.md lists every INDAT and "
                     "answer-file option)");
  };
  Params prm;
  prm.case_name = "sphysics";
  prm.dimension = dimension;
  switch (d.integer(indat::kernel)) {
  case 1:
    prm.kernel = KernelType::Gaussian;
    break;
  case 2:
    prm.kernel = KernelType::Quadratic;
    break;
  case 3:
    prm.kernel = KernelType::CubicSpline;
    break;
  case 5:
    prm.kernel = KernelType::Wendland;
    break;
  default:
    unsupported(indat::kernel, "kernel " + std::to_string(d.integer(indat::kernel)));
  }
  switch (d.integer(indat::algorithm)) {
  case 1:
    prm.time.scheme = TimeScheme::PredictorCorrector;
    break;
  case 3:
    prm.time.scheme = TimeScheme::Symplectic;
    break;
  default:
    unsupported(indat::algorithm,
                "time-stepping algorithm " + std::to_string(d.integer(indat::algorithm)));
  }
  switch (d.integer(indat::density_filter)) {
  case 0:
    prm.density_filter.type = DensityFilterType::None;
    break;
  case 1:
    prm.density_filter.type = DensityFilterType::Shepard;
    break;
  case 2:
    prm.density_filter.type = DensityFilterType::Mls;
    break;
  default:
    unsupported(indat::density_filter,
                "density filter " + std::to_string(d.integer(indat::density_filter)));
  }
  prm.density_filter.interval = d.integer(indat::filter_interval);
  Phase water;
  water.name = "water";
  switch (d.integer(indat::viscosity)) {
  case 1:
    water.viscosity_model = ViscosityModel::Artificial;
    break;
  case 2:
    water.viscosity_model = ViscosityModel::Laminar;
    break;
  default:
    unsupported(indat::viscosity,
                "viscosity treatment " + std::to_string(d.integer(indat::viscosity)));
  }
  water.viscosity = d[indat::viscosity_value];
  if (d.integer(indat::boundary_type) != 2)
    unsupported(indat::boundary_type, "boundary type " +
                                          std::to_string(d.integer(indat::boundary_type)) +
                                          " (only 2, dynamic boundary particles)");
  prm.periodic = {d.integer(indat::periodic_x) == 1, d.integer(indat::periodic_y) == 1,
                  d.integer(indat::periodic_z) == 1};
  prm.lattice =
      d.integer(indat::lattice) == 2 ? LatticeType::BodyCentredCubic : LatticeType::SimpleCubic;
  switch (d.integer(indat::eos)) {
  case 1:
    water.eos = EosType::Tait;
    break;
  case 2:
    water.eos = EosType::IdealGas;
    break;
  case 3: // the original sets cs0 only for Tait: under Morris its pressures are all 0
    unsupported(indat::eos, "equation of state 3 (Morris: the original sets no sound speed for "
                            "it, so its pressures are all 0)");
    break;
  default:
    unsupported(indat::eos, "equation of state " + std::to_string(d.integer(indat::eos)));
  }
  if (d.integer(indat::restart) == 1 || d.integer(indat::restart) == 3) // reads RESTART
    unsupported(indat::restart, "restart option " + std::to_string(d.integer(indat::restart)) +
                                    " (continuing an old run from its RESTART file; use "
                                    "intusph-sph --restart)");
  // Detailed recording writes DETPART_nnnn files between its start and end; intusph writes
  // none, so a window that meets the run is refused (the shipped answer files switch it off
  // with a start after the end).
  if (d[indat::t_sta_det] <= d[indat::t_end_det] && d[indat::t_sta_det] <= d[indat::tmax] &&
      d[indat::t_end_det] >= 0.0)
    unsupported(indat::t_sta_det, "detailed recording (DETPART_nnnn files; switch it off with a "
                                  "start after the end, e.g. 0.0005,1.0,-1.0)");
  if (d.integer(indat::vorticity) != 0) // the original's VORT_nnnn files: intusph writes none
    unsupported(indat::vorticity, "vorticity printing (VORT_nnnn files; 0)");
  water.rho0 = d[indat::rho0];
  water.gamma = d[indat::gamma];
  water.B = d[indat::B];
  water.sound_speed = std::sqrt(water.gamma * water.B / water.rho0);
  const double cell_volume =
      dimension == 2 ? d[indat::dx] * d[indat::dz] : d[indat::dx] * d[indat::dy] * d[indat::dz];
  water.particle_mass =
      water.rho0 * cell_volume * (prm.lattice == LatticeType::BodyCentredCubic ? 0.5 : 1.0);
  if (!(d.integer(indat::np) > 0 && d.integer(indat::nb) >= 0 &&
        d.integer(indat::nb) <= d.integer(indat::np) && d.integer(indat::nbf) >= 0 &&
        d.integer(indat::nbf) <= d.integer(indat::nb)))
    throw InputError(source + ":" + std::to_string(d.line_of(indat::np)) +
                     ": expected particle counts 0 <= nbf <= nb <= np and np > 0");
  const auto np = static_cast<std::size_t>(d.integer(indat::np));
  const auto nb = static_cast<std::size_t>(d.integer(indat::nb));
  const auto nbf = static_cast<std::size_t>(d.integer(indat::nbf));
  water.fluid_particles = np - nb;
  prm.phases.push_back(water);
  prm.xsph_epsilon = d[indat::eps];
  prm.domain_min = {0, 0, 0};
  prm.domain_max = {d[indat::vlx], d[indat::vly], d[indat::vlz]};
  prm.spacing = d[indat::dx];
  prm.h = d[indat::h];
  prm.h_coefficient = prm.h / std::sqrt(dimension == 2 ? 2 * prm.spacing * prm.spacing
                                                       : 3 * prm.spacing * prm.spacing);
  prm.cell_size = 2 * prm.h;
  prm.total_particles = np;
  prm.fluid_particles = np - nb;
  prm.fixed_boundary_particles = nbf;
  prm.moving_boundary_particles = nb - nbf;
  prm.time.variable_dt = d.integer(indat::variable_dt) == 1;
  prm.time.dt_initial = d[indat::dt];
  prm.time.end = d[indat::tmax];
  prm.time.output_interval = d[indat::out];
  prm.time.first_output = d[indat::trec_ini];
  prm.time.cfl = d[indat::cfl];
  prm.gravity = {0, 0, -9.81};
  prm.boundary.phase = 0;
  prm.boundary.density_update_interval = std::max(1, d.integer(indat::dbc_interval));
  prm.continuity = ContinuityForm::Standard;
  SphysicsExtras& x = prm.sphysics;
  x.present = true;
  x.h_swl = d[indat::h_swl];
  x.coef = d[indat::coef];
  x.restart = d.integer(indat::restart);
  x.kernel_correction = d.integer(indat::kernel_correction);
  x.riemann_solver = d.integer(indat::riemann);
  x.tvd = d.integer(indat::tvd);
  x.beta_lim = d[indat::beta_lim];
  x.vorticity = d.integer(indat::vorticity);
  x.verlet_interval = d.integer(indat::verlet_interval);
  x.te0 = d[indat::te0];
  x.detail_interval = d[indat::dtrec_det];
  x.detail_start = d[indat::t_sta_det];
  x.detail_end = d[indat::t_end_det];
  x.visc_wall = d[indat::visc_wall];
  x.boundary_type = d.integer(indat::boundary_type);
  if (x.kernel_correction == 1)
    unsupported(indat::kernel_correction, "kernel correction 1 (kernel, not gradient, correction)");
  prm.kernel_gradient_correction = x.kernel_correction == 2;
  if (x.riemann_solver != 0) unsupported(indat::riemann, "Riemann solver");
  return prm;
}

Indat indat_from_params(const Params& prm) {
  Indat d;
  const Phase& water = prm.phases.at(static_cast<std::size_t>(prm.boundary.phase));
  const int kernel_codes[] = {1, 2, 3, 5};
  d[indat::kernel] = kernel_codes[static_cast<int>(prm.kernel)];
  d[indat::algorithm] = prm.time.scheme == TimeScheme::PredictorCorrector ? 1 : 3;
  d[indat::density_filter] = static_cast<int>(prm.density_filter.type);
  d[indat::viscosity] = water.viscosity_model == ViscosityModel::Artificial ? 1 : 2;
  d[indat::boundary_type] = 2;
  d[indat::periodic_x] = prm.periodic[0];
  d[indat::periodic_y] = prm.periodic[1];
  d[indat::periodic_z] = prm.periodic[2];
  d[indat::lattice] = prm.lattice == LatticeType::BodyCentredCubic ? 2 : 1;
  d[indat::eos] = water.eos == EosType::Tait ? 1 : water.eos == EosType::IdealGas ? 2 : 3;
  const double g = 9.81;
  const double h_swl = prm.sphysics.present ? prm.sphysics.h_swl
                                            : water.sound_speed * water.sound_speed / (100.0 * g);
  d[indat::h_swl] = h_swl;
  d[indat::B] = water.B;
  d[indat::gamma] = water.gamma;
  d[indat::coef] =
      prm.sphysics.present ? prm.sphysics.coef : water.sound_speed / std::sqrt(g * h_swl);
  d[indat::eps] = prm.xsph_epsilon;
  d[indat::rho0] = water.rho0;
  d[indat::viscosity_value] = water.viscosity;
  d[indat::visc_wall] = prm.sphysics.visc_wall;
  d[indat::vlx] = prm.domain_max[0] - prm.domain_min[0];
  d[indat::vly] = prm.dimension == 3 ? prm.domain_max[1] - prm.domain_min[1] : 0.0;
  d[indat::vlz] = prm.domain_max[2] - prm.domain_min[2];
  d[indat::dx] = prm.spacing;
  d[indat::dy] = prm.dimension == 3 ? prm.spacing : 0.0;
  d[indat::dz] = prm.spacing;
  d[indat::h] = prm.h;
  d[indat::np] = static_cast<double>(prm.total_particles);
  d[indat::nb] = static_cast<double>(prm.fixed_boundary_particles + prm.moving_boundary_particles);
  d[indat::nbf] = static_cast<double>(prm.fixed_boundary_particles);
  d[indat::variable_dt] = prm.time.variable_dt ? 1 : 0;
  d[indat::dt] = prm.time.dt_initial;
  d[indat::tmax] = prm.time.end;
  d[indat::out] = prm.time.output_interval;
  d[indat::trec_ini] = prm.time.first_output;
  d[indat::dtrec_det] = prm.sphysics.detail_interval;
  d[indat::t_sta_det] = prm.sphysics.present ? prm.sphysics.detail_start : 1.0;
  d[indat::t_end_det] = prm.sphysics.present ? prm.sphysics.detail_end : -1.0;
  d[indat::restart] = prm.sphysics.restart;
  d[indat::cfl] = prm.time.cfl;
  d[indat::te0] = prm.sphysics.te0;
  d[indat::kernel_correction] = prm.kernel_gradient_correction ? 2 : 0;
  d[indat::riemann] = prm.sphysics.riemann_solver;
  d[indat::tvd] = prm.sphysics.tvd;
  d[indat::beta_lim] = prm.sphysics.beta_lim;
  d[indat::vorticity] = prm.sphysics.vorticity;
  d[indat::verlet_interval] = prm.sphysics.verlet_interval;
  d[indat::filter_interval] = prm.density_filter.interval;
  d[indat::dbc_interval] = prm.boundary.density_update_interval;
  return d;
}

} // namespace intusph::sphysics
