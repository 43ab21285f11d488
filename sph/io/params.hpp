// Run parameters shared by intusph-gen (writer) and intusph-sph (reader): the INDAT analogue.
//
// Every value the solver needs is explicit here, derived values included (B, particle mass,
// counts, cell size), so a run directory is self-describing. Per-phase constants live in a
// small table indexed by phase id.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace YAML {
class Emitter;
}

namespace intusph {

class YamlValue;
class YamlMap;

enum class KernelType { Gaussian, Quadratic, CubicSpline, Wendland };
enum class TimeScheme { PredictorCorrector, Symplectic };
enum class EosType { Tait, Morris, IdealGas };
enum class ViscosityModel { Artificial, Laminar };
enum class DensityFilterType { None, Shepard, Mls };
enum class ContinuityForm { Standard, Multiphase, Summation }; // thesis 5.33 / 5.34 / 5.30
enum class LatticeType { SimpleCubic, BodyCentredCubic };
enum class Precision { Double, Float }; // of the particle fields (positions stay double)

std::string to_string(KernelType v);
std::string to_string(TimeScheme v);
std::string to_string(EosType v);
std::string to_string(ViscosityModel v);
std::string to_string(DensityFilterType v);
std::string to_string(ContinuityForm v);
std::string to_string(LatticeType v);
std::string to_string(Precision v);

struct Phase {
  std::string name;
  EosType eos = EosType::Tait;
  double rho0 = 1000.0;
  double sound_speed = 10.0;
  double gamma = 7.0;
  double B = 0.0; // Tait: rho0 c0^2 / gamma; Morris: c0^2 (used as p = c0^2 (rho - rho0))
  double background_pressure = 0.0;
  bool reservoir = false;          // held at reservoir_pressure while its particles move
  double reservoir_pressure = 0.0; // Pa
  ViscosityModel viscosity_model = ViscosityModel::Artificial;
  double viscosity = 0.1; // alpha (artificial) or kinematic viscosity nu (laminar), m^2/s
  // Laminar only: the dynamic viscosity eta(T) in Pa s against temperature in C (CSV, the
  // format of analytic/data/viscosity.csv); nu = eta(T) / rho0 per particle. Empty: nu constant.
  std::string viscosity_table;
  double particle_mass = 0.0; // reference mass rho0 * dV (hydrostatic rows may differ)
  std::size_t fluid_particles = 0;
  // Thermal runs (Params::thermal): conductivity k, W/(m K), and specific heat c, J/(kg K).
  double conductivity = 0.0;
  double heat_capacity = 0.0;
};

struct SurfaceTensionPair {
  int phase_a = 0;
  int phase_b = 0;
  double sigma = 0.0; // N/m (with a table: its value at the initial temperature)
  std::string table;  // sigma(T) in N/m against temperature in C (CSV); empty: constant
};

// A prescribed temperature against time (C): constant, a linear heating rate from a start
// value, or a fire or furnace curve (materials::FireCurve: iso834, hydrocarbon, smouldering,
// or a time_s,temperature_C CSV such as the thesis's slow and fast furnace curves).
struct TemperatureHistorySpec {
  enum class Type { Constant, Rate, Fire } type = Type::Constant;
  double value = 20.0;    // constant: the temperature; rate: the start temperature (C)
  double rate = 0.0;      // C/min
  std::string curve;      // fire: a curve name, or the path of a CSV
  bool hold_last = false; // fire, a CSV: held at its last temperature after its end (else the
                          // run must end within it)
};

// Walls held at a temperature history: the container faces and plates it names (a bit mask,
// kWallFace(axis, upper) and kPlateWalls; every wall by default).
inline constexpr unsigned kWallFace(int axis, bool upper) {
  return 1u << (2 * axis + (upper ? 1 : 0));
}
inline constexpr unsigned kPlateWalls = 1u << 6;
inline constexpr unsigned kAllWalls = 0x7fu;
struct WallTemperature {
  unsigned faces = kAllWalls;
  TemperatureHistorySpec history;
};

// Heat conduction (Cleary & Monaghan 1999) and the thermal boundaries. Temperatures in C.
struct ThermalOptions {
  bool enabled = false;
  enum class Solver { Implicit, Explicit, QuasiSteady } solver = Solver::Implicit;
  double initial_temperature = 20.0; // C, every particle
  double tolerance = 1e-9;           // implicit: CG relative residual
  int max_iterations = 5000;
  // explicit: the most steps one evaluation of the conduction rates is held over (never
  // beyond the explicit limit: N dt <= 0.1 rho c h^2 / k); 1 evaluates them every step
  int rate_interval = 10;
  // implicit: the largest change of a fluid particle's temperature in one step (K); the next
  // step is shortened to keep to it (backward Euler is stable at any step, not accurate)
  double max_temperature_step = 10.0;
  // Walls held at a temperature, each entry its faces (the first that names a wall holds it);
  // walls no entry names are adiabatic. quasi_steady's bottom is the first entry.
  std::vector<WallTemperature> walls;
  struct Surface { // free-surface particles: convection and radiation
    bool enabled = false;
    double h_c = 0.0, emissivity = 0.0; // W/(m^2 K), -
    TemperatureHistorySpec gas;
  } surface;
  struct QuasiSteady { // the thesis's profile through the layer (Section 3.4.1, Fig. 3.7)
    int exponent = 1;  // T = Tb + (Tt - Tb) xi^n: 1 linear, 2 realistic, 4 lower
    TemperatureHistorySpec top;
    std::optional<TemperatureHistorySpec> bottom; // none: the first thermal.walls entry's
  } quasi_steady;
};

// Values of the original SPHysics INDAT that have no native meaning; kept so that
// `--format sphysics` can write an INDAT the original solver accepts.
struct SphysicsExtras {
  bool present = false;
  double h_swl = 0.0;
  double coef = 0.0;
  int restart = 0;
  int kernel_correction = 0;
  int riemann_solver = 0;
  int tvd = 0;
  double beta_lim = 0.0;
  int vorticity = 0;
  int verlet_interval = 0;
  double te0 = 0.0;
  double detail_interval = 0.0, detail_start = 0.0, detail_end = 0.0;
  double visc_wall = 0.0;
  int boundary_type = 2; // 1 repulsive, 2 dynamic
};

struct Params {
  std::string case_name = "unnamed";
  int dimension = 3;
  KernelType kernel = KernelType::Wendland;
  Precision precision = Precision::Double;
  // A distributed run rebalances its slabs when the largest holds more than (1 + this)
  // times the mean particle count (issue 17; unused in one process).
  double rebalance_threshold = 0.1;
  double h = 0.0;
  double h_coefficient = 1.3; // h over dx (or over the lattice diagonal)
  double spacing = 0.0;       // particle spacing dx (equal on every axis)
  LatticeType lattice = LatticeType::SimpleCubic;
  std::array<double, 3> domain_min{0, 0, 0};
  std::array<double, 3> domain_max{0, 0, 0};
  std::array<bool, 3> periodic{false, false, false};
  std::array<double, 3> gravity{0, 0, 0};
  std::vector<Phase> phases;
  std::vector<SurfaceTensionPair> surface_tension;
  bool surface_tension_wu = false; // stress with d = 1 (Wu et al.) instead of the dimension
  double no_penetration_xi = 0.0;  // Das & Das (2009) constant of 5.86, N m; 0 = off
  int bubble_phase = -1;           // phase tracked as a bubble (thesis 6.8); -1: none
  double free_surface_threshold =
      0.0; // div r below it marks a surface particle (5.71); 0: 1.5 / 2.5
  // A run has broken down (exit 3) when a liquid particle's density leaves
  // [density_min, density_max] rho0 of its phase, or it moves faster than speed times the
  // largest phase sound speed. Gas and reservoir phases are not checked; nor are runs on the
  // SPHysics clock (the original has no such check).
  struct BreakdownChecks {
    double density_min = 0.5, density_max = 2.0, speed = 5.0;
  } breakdown;

  struct Time {
    TimeScheme scheme = TimeScheme::PredictorCorrector;
    double dt_initial = 1e-5;
    bool variable_dt = true;
    double cfl = 0.2;
    double end = 1.0;
    double output_interval = 0.01;
    double first_output = 0.0;
  } time;

  struct Filter {
    DensityFilterType type = DensityFilterType::None;
    int interval = 30; // steps between passes
  } density_filter;

  struct Boundary {
    int phase = 0;                   // phase whose EoS the boundary particles follow
    int density_update_interval = 1; // SPHysics ndt_DBCPerform
  } boundary;

  ContinuityForm continuity = ContinuityForm::Standard;
  bool kernel_gradient_correction = false; // Bonet & Lok (SPHysics i_kernelcorrection = 2)

  struct Shifting {
    bool enabled = false;
    double coefficient = 2.0;         // A of 5.67, 1..6
    double low_velocity_floor = 0.01; // D0 / h^2 of 6.7 (at least Dmin = 0.001)
    bool taylor_correction = true;    // correct v and rho to first order after the shift
    // difference: grad C = sum (C_j - C_i) V_j grad W (5.69, Mokos 2013, the thesis's form);
    // sum: grad C = sum V_j grad W (Lind et al. 2012), which also sees an uneven spacing
    // that the densities have followed (a strained lattice), where the difference is zero.
    bool gradient_sum = false;
    double surface_alpha = 0.1; // alpha_n of 5.70: the normal share kept at a surface
    double max_shift = 0.2;     // the largest shift in one step, in h
  } shifting;
  // Gas insertion (mass transfer, thesis 6.6): a gas mass rate turned into new particles of
  // `phase` every `interval` seconds between start and end; one entry per fed bubble phase.
  struct Insertion {
    int phase = -1;
    double mass_rate = 0.0;        // kg/s (kg/(m s) in 2-D)
    double start = 0.0, end = 0.0; // s
    double interval = 1e-3;        // s between insertion events
    bool at_interface = false;     // centre (6.6) | interface (gas side of the interface)
    double min_distance = 0.5;     // fraction of dx kept from every existing particle
    double spread = 0.5;           // centre mode: sampling ball radius / bubble radius
  };
  std::vector<Insertion> insertions;
  double xsph_epsilon = 0.0;
  std::uint64_t seed = 1;

  ThermalOptions thermal;
  // Backward-Euler laminar viscosity, solved by conjugate gradients
  // (sph/physics/implicit_solver.hpp).
  struct ImplicitViscosity {
    bool enabled = false;
    double tolerance = 1e-8; // CG relative residual
    int max_iterations = 5000;
    // The laminar operator renormalised as conduction's is (heat_conduction.hpp): SPHysics's
    // form is 3.7 % weak on a lattice at h = 1.3 dx. Off: exactly the explicit path's operator.
    bool renormalised = true;
    // CG's preconditioner: two-level smoothed aggregation (true) or Jacobi.
    bool aggregation = false;
  } implicit_viscosity;

  // The bubble-pressure model of a coating's gas (sph/physics/bubble_gas.hpp): the gas is
  // not resolved by particles; each void in the melt is a bubble of uniform pressure
  // p = m R T / (M V) acting on its interface, fed by the melt's TGA conversion.
  struct BubbleGas {
    bool enabled = false;
    double molar_mass = 0.030;          // kg/mol of the released gas
    double ambient_pressure = 101325.0; // Pa: the atmosphere and the melt's zero gauge
    double initial_pressure = 0.0;      // Pa, absolute, of the nuclei; 0: ambient + Laplace
    std::string tga_table;              // temperature_C,fraction_converted; "": no gas made
    double gas_retained = 1.0;          // fraction of the converted mass kept by the bubbles
    double sigma = 0.0;                 // N/m: the bubble's Laplace pressure (D-1) sigma / R
    double grid = 0.5;                  // census node spacing / dx
    double min_volume = 1.0;            // smallest bubble, in dx^D (smaller voids are melt)
    double volume_step = 0.05;          // largest relative bubble-volume change per step
    bool partial_ghosts = true;         // ghosts of density 1 - C (else whole void nodes)
    double background_factor = 0.0;     // > 0: the melt's background pressure follows f P_max
    double film_rupture = 0.0;          // dx: films thinner than this join their voids; 0: never
  } bubble_gas;

  // Derived, written for the reader's convenience and checked on load.
  double cell_size = 0.0;
  std::size_t total_particles = 0;
  std::size_t fluid_particles = 0;
  std::size_t fixed_boundary_particles = 0;
  std::size_t moving_boundary_particles = 0;
  std::string particle_file = "particles.vtu";

  SphysicsExtras sphysics;

  int phase_id(const std::string& name) const; // -1 when absent
};

// The thermal map's structured keys (walls, surface, quasi_steady) and a temperature history,
// read alike from a case file and from params.yaml; `path_of` turns a file name given in the
// file into the path to open (relative to the case's folder, or to the run directory).
using PathOf = std::function<std::string(const YamlValue&)>;
TemperatureHistorySpec read_temperature_history(const YamlValue& value, const PathOf& path_of);
void read_thermal_structure(const YamlMap& thermal, Params& params, const PathOf& path_of);
// A thermal key (conductivity, heat_capacity, eta_table, sigma_table) on a run without the
// thermal map, or a thermal run whose phases lack conductivity or heat capacity: one line
// naming the key (the caller's `where` says which file).
void check_thermal_keys(const Params& params, const std::string& where);
// The files a run reads besides params.yaml: the tables and the tabulated fire curves, as
// (description, pointer to the path member): intusph-gen copies them into the run directory.
std::vector<std::pair<std::string, std::string*>> table_files(Params& params);

// params.yaml round trip. read_params throws InputError naming file, line and key.
void write_params(const Params& params, const std::string& file);
// The `insertion` map, or a list of them (phases must be read first): total_mass over
// [start, end], or mass_rate.
void read_insertions(const YamlValue& value, Params& params);
void write_insertion(YAML::Emitter& out, const Params& params);
Params read_params(const std::string& file);

} // namespace intusph
