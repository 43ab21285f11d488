// The original SPHysics text formats: INDAT, IPART / PART_nnnn / EPART, matlabin, DT, ENERGY.
//
// Replaces SPHysicsGen's INDAT/IPART writers and SPHysics getdata's readers. Formatting
// copies gfortran's output exactly (list-directed integers and REAL*4, es13.7, 7e16.8 /
// 9e16.8), so files written here can be compared with the originals byte by byte.
#pragma once

#include "sph/io/params.hpp"
#include "sph/io/particles.hpp"

#include <string>
#include <vector>

namespace intusph::sphysics {

// gfortran list-directed `write(*,*)` of one default INTEGER (12 columns).
std::string list_int(long long value);
// gfortran list-directed `write(*,*)` of one REAL*4 (17 columns, 9 significant digits).
std::string list_real4(float value);
// Fortran `es13.7` (8 significant digits, scientific with one leading digit).
std::string es13_7(double value);
// Fortran `e16.8` (0.dddddddd mantissa).
std::string e16_8(double value);

// INDAT as the 2-D generator writes it: 47 values. Entry kinds say how each is printed.
struct Indat {
  static constexpr int entries = 47;
  std::vector<double> value = std::vector<double>(entries, 0.0);
  std::vector<double> extra_3d; // lines 48.. of a 3-D INDAT (meaning not confirmed)

  double& operator[](int one_based) { return value.at(static_cast<std::size_t>(one_based - 1)); }
  double operator[](int one_based) const {
    return value.at(static_cast<std::size_t>(one_based - 1));
  }
  int integer(int one_based) const { return static_cast<int>((*this)[one_based]); }

  // Where each entry came from, for error messages: an INDAT line is its entry number; an
  // SPHysicsGen answer file records the answer line that set (or produced) the entry.
  std::vector<int> source_line = std::vector<int>(entries, 0);
  int line_of(int one_based) const {
    const int line = source_line.at(static_cast<std::size_t>(one_based - 1));
    return line > 0 ? line : one_based;
  }
};

// 1-based line numbers of INDAT entries.
namespace indat {
enum : int {
  kernel = 1,
  algorithm,
  density_filter,
  viscosity,
  boundary_type,
  periodic_x,
  periodic_y,
  periodic_z,
  lattice,
  eos,
  h_swl,
  B,
  gamma,
  coef,
  eps,
  rho0,
  viscosity_value,
  visc_wall,
  vlx,
  vly,
  vlz,
  dx,
  dy,
  dz,
  h,
  np,
  nb,
  nbf,
  variable_dt,
  dt,
  tmax,
  out,
  trec_ini,
  dtrec_det,
  t_sta_det,
  t_end_det,
  restart,
  cfl,
  te0,
  kernel_correction,
  riemann,
  tvd,
  beta_lim,
  vorticity,
  verlet_interval,
  filter_interval,
  dbc_interval
};
bool is_integer_entry(int one_based);
} // namespace indat

std::string format_indat(const Indat& data);
void write_indat(const Indat& data, const std::string& file);
Indat read_indat(const std::string& file);

// IPART-style rows: 2-D `7e16.8` (x z u w rho p m), 3-D `9e16.8` (x y z u v w rho p m).
void write_part(const ParticleSet& particles, int dimension, const std::string& file);
// Reads np rows; kinds come from nbf/nb (rows 1..nbf fixed, nbf+1..nb moving, rest fluid).
ParticleSet read_part(const std::string& file, int dimension, std::size_t np, std::size_t nb,
                      std::size_t nbf);

void write_matlabin(const Indat& data, const std::string& file);

// INDAT -> native parameters (documented mapping; see README "SPHysics input").
Params params_from_indat(const Indat& data, int dimension, const std::string& source);

// The original's periodic window along x (getdata_2D): from the smallest boundary-particle x
// to the largest plus vnorm_mass dx (vnorm_mass 1 on SC, 0.5 on BCC), in REAL*4 as the
// original computes it. On SC that is a period of LX + dx/2, on BCC LX shifted by dx/2, not
// the domain's [0, LX). Sets prm.domain_min/max along x when x is periodic; `particles` are
// the run's (boundary particles first or not: the kind says which).
void apply_periodic_window(Params& prm, const ParticleSet& particles);
// Native parameters -> INDAT, for the options SPHysics has.
Indat indat_from_params(const Params& params);

// Finds the dimension of an INDAT (2-D: vly == 0 and 47 lines; 3-D otherwise).
int indat_dimension(const Indat& data);

} // namespace intusph::sphysics
