#include "gen/geometry.hpp"

#include "sph/io/error.hpp"
#include "sph/physics/equation_of_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>

namespace intusph::gen {

namespace {

// A lattice site: the simple-cubic sublattice sits at min + (i + 1/2) dx, the offset
// sublattice (the BCC centres, and the staggered second wall layer) at min + i dx.
struct Site {
  std::array<double, 3> c{0, 0, 0};
  bool offset = false;
};

struct Axes {
  std::vector<int> active; // physical axes in use: {0, 2} in 2-D, {0, 1, 2} in 3-D
};

bool in_region(const FluidRegion& r, const std::array<double, 3>& c, const Axes& axes, double tol) {
  if (r.shape == FluidRegion::Shape::Box) {
    for (int a : axes.active)
      if (c[a] < r.min[a] - tol || c[a] > r.max[a] + tol) return false;
    return true;
  }
  double d2 = 0; // (distance / semi-axis)^2, summed over the axes
  for (int a : axes.active) {
    const double u = (c[a] - r.centre[a]) / (r.semi_axes[a] + tol);
    d2 += u * u;
  }
  return d2 <= 1.0;
}

bool in_plate(const Plate& plate, const std::array<double, 3>& c, const Axes& axes, double tol) {
  const double n = c[plate.normal_axis];
  if (!(n > plate.from + tol && n <= plate.to + tol)) return false;
  if (!plate.has_hole) return true;
  double d2 = 0;
  for (int a : axes.active)
    if (a != plate.normal_axis) d2 += (c[a] - plate.hole_centre[a]) * (c[a] - plate.hole_centre[a]);
  const double radius = plate.hole_radius + tol;
  return d2 > radius * radius; // sites on the rim (within round-off) belong to the hole
}

// Squared distance from a to b, the minimum image along periodic axes.
double distance2(const std::array<double, 3>& a, const std::array<double, 3>& b, const Axes& axes,
                 const Params& prm) {
  double d2 = 0;
  for (int ax : axes.active) {
    double u = a[ax] - b[ax];
    if (prm.periodic[ax]) {
      const double length = prm.domain_max[ax] - prm.domain_min[ax];
      u -= length * std::round(u / length);
    }
    d2 += u * u;
  }
  return d2;
}

// The coating's nuclei (case.yaml 'coating'), checked against the lattice's resolution: each
// cell (S0 = (1/(pi N))^(1/2) in 2-D, (3/(4 pi N))^(1/3) in 3-D) at least 2 spacings, the layer
// at least 4, a nucleus at least 1.5 spacings and inside the layer with a spacing of melt round
// it. On a lattice: n sites along each axis, n = round(length / N^(-1/D)), centred in their
// cells; at random: round(N V) sites, uniform, at least 2 (R0 + dx) apart (seeded).
void place_nuclei(CoatingSpec& c, const Params& prm, const Axes& axes) {
  const int D = prm.dimension;
  const double dx = prm.spacing, N = c.density;
  const std::string at = c.where + ": ";
  const double S0 = D == 2 ? std::sqrt(1.0 / (std::numbers::pi * N))
                           : std::cbrt(3.0 / (4.0 * std::numbers::pi * N));
  char text[320];
  if (S0 < 2.0 * dx) {
    std::snprintf(text, sizeof text,
                  "'nucleation.density': cells of radius S0 = %.3g m are smaller than 2 particle "
                  "spacings (%.3g m); lower the density or the spacing",
                  S0, 2.0 * dx);
    throw InputError(at + text);
  }
  if (c.dft < 4.0 * dx - 1e-9 * dx) {
    std::snprintf(text, sizeof text,
                  "'dft': %.3g m is below 4 particle spacings (%.3g m); the layer cannot be "
                  "resolved",
                  c.dft, 4.0 * dx);
    throw InputError(at + text);
  }
  if (c.radius < 1.5 * dx) {
    std::snprintf(text, sizeof text,
                  "'nucleation.radius': %.3g m is below 1.5 particle spacings (%.3g m); the "
                  "census could not see the nucleus",
                  c.radius, 1.5 * dx);
    throw InputError(at + text);
  }
  if (c.radius >= S0) {
    std::snprintf(text, sizeof text,
                  "'nucleation.radius': %.3g m is not smaller than its cell (S0 = %.3g m)",
                  c.radius, S0);
    throw InputError(at + text);
  }
  double volume = c.dft;
  for (int a : axes.active)
    if (a != 2) volume *= prm.domain_max[a] - prm.domain_min[a];
  const double expected = N * volume;
  if (expected < 0.5) {
    std::snprintf(text, sizeof text,
                  "'nucleation.density': %.3g per m^%d leaves no site in the layer (%.3g sites "
                  "expected in %.3g m^%d)",
                  N, D, expected, volume, D);
    throw InputError(at + text);
  }
  const double skin = c.radius + dx; // the melt kept round a nucleus, to the layer's faces
  const double z0 = prm.domain_min[2];
  c.sites.clear();
  if (!c.random) {
    const double a = std::pow(N, -1.0 / D);
    std::array<long, 3> n{1, 1, 1};
    for (int ax : axes.active) {
      const double length = ax == 2 ? c.dft : prm.domain_max[ax] - prm.domain_min[ax];
      n[ax] = std::max(1L, std::lround(length / a));
    }
    for (long i = 0; i < n[0]; ++i)
      for (long j = 0; j < n[1]; ++j)
        for (long k = 0; k < n[2]; ++k) {
          std::array<double, 3> p{0, 0, 0};
          const long idx[3] = {i, j, k};
          for (int ax : axes.active) {
            const double lo = prm.domain_min[ax];
            const double length = ax == 2 ? c.dft : prm.domain_max[ax] - lo;
            p[ax] = lo + (double(idx[ax]) + 0.5) * length / double(n[ax]);
          }
          c.sites.push_back(p);
        }
    const double gap = c.dft / double(n[2]);
    if (0.5 * gap < skin) {
      std::snprintf(text, sizeof text,
                    "'nucleation.radius': nuclei of %.3g m in layers %.3g m apart leave no "
                    "melt round them (need R0 + dx <= %.3g m)",
                    c.radius, gap, 0.5 * gap);
      throw InputError(at + text);
    }
    for (int ax : axes.active)
      if (ax != 2 && 0.5 * (prm.domain_max[ax] - prm.domain_min[ax]) / double(n[ax]) < skin)
        throw InputError(at + "'nucleation.radius': neighbouring nuclei touch; lower the "
                              "radius or the density");
  } else {
    const long count = std::max(1L, std::lround(expected));
    if (c.dft < 2.0 * skin)
      throw InputError(at + "'nucleation.radius': the layer is too thin for nuclei of this "
                            "radius with a spacing of melt round them");
    std::mt19937_64 rng(c.seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (long k = 0; k < count; ++k) {
      bool placed = false;
      for (int attempt = 0; attempt < 10000 && !placed; ++attempt) {
        std::array<double, 3> p{0, 0, 0};
        for (int ax : axes.active) {
          const double lo = ax == 2 ? z0 + skin : prm.domain_min[ax];
          const double hi = ax == 2 ? z0 + c.dft - skin : prm.domain_max[ax];
          p[ax] = lo + (hi - lo) * unit(rng);
        }
        placed = std::none_of(c.sites.begin(), c.sites.end(), [&](const auto& q) {
          return distance2(p, q, axes, prm) < 4.0 * skin * skin;
        });
        if (placed) c.sites.push_back(p);
      }
      if (!placed) {
        std::snprintf(text, sizeof text,
                      "'nucleation': only %zu of %ld nuclei fit without touching; lower the "
                      "density or the radius",
                      c.sites.size(), count);
        throw InputError(at + text);
      }
    }
  }
  c.placed_density = double(c.sites.size()) / volume;
}

} // namespace

ParticleSet build_particles(CaseSpec& spec, std::size_t max_particles) {
  Params& prm = spec.params;
  const int d = prm.dimension;
  const double dx = prm.spacing;
  const double tol = 1e-9 * dx;
  Axes axes;
  axes.active = d == 2 ? std::vector<int>{0, 2} : std::vector<int>{0, 1, 2};
  const char* axis_name = "xyz";

  std::array<long, 3> n{1, 1, 1};
  for (int a : axes.active) {
    const double length = prm.domain_max[a] - prm.domain_min[a];
    n[a] = std::lround(length / dx);
    if (n[a] < 1 || std::fabs(n[a] * dx - length) > 1e-6 * dx)
      throw InputError(spec.source + ": 'domain': length along " + std::string(1, axis_name[a]) +
                       " (" + std::to_string(length) + ") is not a whole number of spacings (" +
                       std::to_string(dx) + ")");
  }

  // An upper bound on the particle count before anything is allocated: the domain's lattice
  // sites (two per cell on the BCC lattice) plus two wall layers on every side.
  double estimate = prm.lattice == LatticeType::BodyCentredCubic ? 2.0 : 1.0;
  for (int a : axes.active)
    estimate *= static_cast<double>(n[a] + 3 + 2 * spec.wall_depth);
  if (estimate > static_cast<double>(max_particles)) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "'spacing': %g m gives up to %.3g particles, more than the limit of %.3g "
                  "(raise it with --max-particles)",
                  dx, estimate, static_cast<double>(max_particles));
    throw InputError(spec.source + ": " + text);
  }

  if (spec.coating.present) {
    if (!spec.container[2][0])
      throw InputError(spec.coating.where +
                       ": a coating lies on the z- wall (the substrate): add z- to "
                       "walls.container");
    place_nuclei(spec.coating, prm, axes);
  }
  const auto in_nucleus = [&](const std::array<double, 3>& c) {
    const double r2 = spec.coating.radius * spec.coating.radius;
    for (const auto& site : spec.coating.sites)
      if (distance2(c, site, axes, prm) < r2) return true;
    return false;
  };

  // Every region and plate must lie inside the domain.
  for (const auto& r : spec.fluid) {
    for (int a : axes.active) {
      const double lo =
          r.shape == FluidRegion::Shape::Box ? r.min[a] : r.centre[a] - r.semi_axes[a];
      const double hi =
          r.shape == FluidRegion::Shape::Box ? r.max[a] : r.centre[a] + r.semi_axes[a];
      if (lo < prm.domain_min[a] - tol || hi > prm.domain_max[a] + tol)
        throw InputError(r.where + ": region lies partly outside the domain along " +
                         std::string(1, axis_name[a]) + " (" + std::to_string(lo) + ".." +
                         std::to_string(hi) + " not within " + std::to_string(prm.domain_min[a]) +
                         ".." + std::to_string(prm.domain_max[a]) + ")");
    }
  }
  for (const auto& plate : spec.plates) {
    const int a = plate.normal_axis;
    if (plate.from < prm.domain_min[a] - tol || plate.to > prm.domain_max[a] + tol)
      throw InputError(plate.where + ": plate lies outside the domain");
  }

  // Index ranges per sublattice, extended by `wall_depth` layers where a container wall stands
  // (1: SPHysics's two staggered layers, dx/2 and dx out).
  const long depth = spec.wall_depth;
  auto index_range = [&](int a, bool offset) {
    long lo, hi;
    if (prm.periodic[a]) {
      lo = 0, hi = n[a] - 1;
    } else if (!offset) {
      lo = spec.container[a][0] ? -depth : 0;
      hi = spec.container[a][1] ? n[a] - 1 + depth : n[a] - 1;
    } else {
      lo = spec.container[a][0] ? -depth : 0;
      hi = spec.container[a][1] ? n[a] + depth : n[a];
    }
    return std::pair<long, long>(lo, hi);
  };

  std::vector<Site> wall_sites, fluid_sites;
  for (int sub = 0; sub < 2; ++sub) {
    const bool offset = sub == 1;
    std::array<std::pair<long, long>, 3> range{{{0, 0}, {0, 0}, {0, 0}}};
    for (int a : axes.active)
      range[a] = index_range(a, offset);
    for (long i = range[0].first; i <= range[0].second; ++i)
      for (long j = range[1].first; j <= range[1].second; ++j)
        for (long k = range[2].first; k <= range[2].second; ++k) {
          Site s;
          s.offset = offset;
          const long idx[3] = {i, j, k};
          bool outside = false, on_face = false, on_wall_face = false;
          for (int a : axes.active) {
            s.c[a] = prm.domain_min[a] + (double(idx[a]) + (offset ? 0.0 : 0.5)) * dx;
            if (s.c[a] < prm.domain_min[a] - tol || s.c[a] > prm.domain_max[a] + tol) {
              outside = true;
            } else if (!prm.periodic[a] &&
                       (s.c[a] < prm.domain_min[a] + tol || s.c[a] > prm.domain_max[a] - tol)) {
              on_face = true;
              on_wall_face = on_wall_face || spec.container[a][s.c[a] > prm.domain_min[a] + tol];
            }
          }
          if (outside || (on_wall_face && spec.wall_face_layer)) {
            // container wall: first layer dx/2 out, staggered second at dx (and, for a wall
            // held at a temperature, the staggered sites on its face)
            wall_sites.push_back(s);
            continue;
          }
          bool plate = false;
          for (const auto& p : spec.plates)
            plate = plate || in_plate(p, s.c, axes, tol);
          if (plate) {
            wall_sites.push_back(s);
            continue;
          }
          if (offset && (on_face || prm.lattice != LatticeType::BodyCentredCubic)) continue;
          fluid_sites.push_back(s);
        }
  }

  // Regions are painted in order; a later region may lie inside an earlier one (a drop in
  // a pool) or apart from it, never partly across it.
  for (std::size_t j = 0; j < spec.fluid.size(); ++j)
    for (std::size_t i = 0; i < j; ++i) {
      if (spec.fluid[i].phase == spec.fluid[j].phase) continue;
      std::size_t both = 0, only_j = 0;
      for (const auto& s : fluid_sites) {
        if (!in_region(spec.fluid[j], s.c, axes, -tol)) continue;
        (in_region(spec.fluid[i], s.c, axes, -tol) ? both : only_j)++;
      }
      if (both > 0 && only_j > 0)
        throw InputError(
            spec.fluid[j].where + ": region partly overlaps " + spec.fluid[i].where +
            " of another phase; a region must lie wholly inside an earlier one or apart from it");
    }

  const double cell_volume = std::pow(dx, d);
  const double lattice_factor = prm.lattice == LatticeType::BodyCentredCubic ? 0.5 : 1.0;
  int up_axis = 2;
  double g_magnitude = 0;
  for (int a : axes.active)
    if (std::fabs(prm.gravity[a]) > g_magnitude)
      g_magnitude = std::fabs(prm.gravity[a]), up_axis = a;

  ParticleSet out;
  out.dimension = d;
  out.reserve(wall_sites.size() + fluid_sites.size());
  const Phase& wall_phase = prm.phases.at(static_cast<std::size_t>(prm.boundary.phase));
  for (const auto& s : wall_sites)
    out.push_back(s.c[0], s.c[1], s.c[2], 0, 0, 0, wall_phase.rho0, wall_phase.background_pressure,
                  0.5 * wall_phase.rho0 * cell_volume, prm.boundary.phase,
                  ParticleKind::FixedBoundary);

  for (auto& ph : prm.phases)
    ph.fluid_particles = 0;
  for (const auto& s : fluid_sites) {
    int region = -1;
    for (std::size_t r = 0; r < spec.fluid.size(); ++r)
      if (in_region(spec.fluid[r], s.c, axes, tol)) region = static_cast<int>(r);
    if (region < 0 || in_nucleus(s.c)) continue;
    const FluidRegion& fr = spec.fluid[static_cast<std::size_t>(region)];
    if (fr.phase < 0) continue; // a void region
    Phase& ph = prm.phases[static_cast<std::size_t>(fr.phase)];
    double rho = ph.rho0;
    double u[3] = {0, 0, 0};
    if (fr.hydrostatic_surface) {
      if (g_magnitude == 0)
        throw InputError(fr.where + ": 'hydrostatic_surface' needs a non-zero gravity");
      const double depth = *fr.hydrostatic_surface - s.c[up_axis];
      rho = eos_density(ph, ph.background_pressure + ph.rho0 * g_magnitude * depth);
    }
    if (spec.initial_velocity.type == InitialVelocity::Type::TaylorGreen) {
      if (d != 2) throw InputError(spec.source + ": 'initial_velocity': taylor_green is 2-D only");
      const double length = prm.domain_max[0] - prm.domain_min[0];
      const double k = 2.0 * std::numbers::pi / length, U = spec.initial_velocity.amplitude;
      const double x = s.c[0] - prm.domain_min[0], z = s.c[2] - prm.domain_min[2];
      u[0] = U * std::sin(k * x) * std::cos(k * z);
      u[2] = -U * std::cos(k * x) * std::sin(k * z);
      const double p = ph.background_pressure +
                       0.25 * ph.rho0 * U * U * (std::cos(2 * k * x) + std::cos(2 * k * z));
      rho = eos_density(ph, p);
    }
    out.push_back(s.c[0], s.c[1], s.c[2], u[0], u[1], u[2], rho, eos_pressure(ph, rho),
                  lattice_factor * rho * cell_volume, fr.phase, ParticleKind::Fluid);
    ph.fluid_particles++;
  }

  for (auto& ph : prm.phases)
    ph.particle_mass = lattice_factor * ph.rho0 * cell_volume;
  prm.total_particles = out.size();
  prm.fixed_boundary_particles = wall_sites.size();
  prm.moving_boundary_particles = 0;
  prm.fluid_particles = out.size() - wall_sites.size();
  if (prm.fluid_particles == 0)
    throw InputError(spec.source + ": 'fluid': no fluid particle lies in any region");
  return out;
}

} // namespace intusph::gen
