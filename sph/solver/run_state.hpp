// The particle state a run starts from, and the periodic box it lives in (SPHysics getdata's
// set-up, made two small pieces of the driver).
#pragma once

#include "sph/io/params.hpp"
#include "sph/io/particles.hpp"
#include "sph/io/run_outputs.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/phase_table.hpp"

#include <array>
#include <vector>

namespace intusph {

// The file's particles in solver axes; pressure and sound speed always follow the EoS, as
// SPHysics's getdata does. The set is consumed field by field (positions moved, the rest
// converted and freed), so a run never holds both in full: that peak, not the run, set the
// memory per particle.
template <int Dim, class Real>
ParticleState<Dim, Real>
state_from_particles(ParticleSet&& p, const typename ParticleState<Dim, Real>::Optional& fields,
                     const PhaseTable& phases) {
  const auto ax = physical_axes<Dim>();
  const std::size_t n = p.size();
  ParticleState<Dim, Real> s;
  const std::array<std::vector<double>*, 3> pos = {&p.x, &p.y, &p.z}, vel = {&p.u, &p.v, &p.w};
  const auto take = [](std::vector<double>& from, auto& to) {
    to.assign(from.begin(), from.end());
    std::vector<double>().swap(from);
  };
  std::vector<double>().swap(p.p); // recomputed from the density
  for (int d = 0; d < Dim; ++d) {
    s.x[d] = std::move(*pos[static_cast<std::size_t>(ax[d])]);
    take(*vel[static_cast<std::size_t>(ax[d])], s.v[d]);
  }
  take(p.rho, s.rho);
  take(p.mass, s.mass);
  s.phase = std::move(p.phase), s.kind = std::move(p.kind), s.id = std::move(p.id);
  p = ParticleSet{};
  s.resize(n, fields);
  for (std::size_t i = 0; i < n; ++i)
    phases.refresh_pressure(s, i);
  return s;
}

// The domain in solver axes, and the periodic wrap across it.
template <int Dim> struct PeriodicBox {
  std::array<bool, Dim> periodic{};
  std::array<double, Dim> lower{}, upper{};

  explicit PeriodicBox(const Params& prm) {
    const auto ax = physical_axes<Dim>();
    for (int d = 0; d < Dim; ++d) {
      const auto a = static_cast<std::size_t>(ax[d]);
      periodic[d] = prm.periodic[a];
      lower[d] = prm.domain_min[a], upper[d] = prm.domain_max[a];
    }
  }

  // The longest axis, which a distributed run cuts into slabs.
  int longest_axis() const {
    int axis = 0;
    for (int d = 1; d < Dim; ++d)
      if (upper[d] - lower[d] > upper[axis] - lower[axis]) axis = d;
    return axis;
  }

  // A deactivated particle stays where check_limits put it (the trash point), as in the
  // original, which never moves it again.
  template <class State> void wrap(State& s) const {
    for (int d = 0; d < Dim; ++d) {
      if (!periodic[d]) continue;
      const double lo = lower[d], length = upper[d] - lower[d];
      auto& x = s.x[d];
      for (std::size_t i = 0; i < x.size(); ++i) {
        if (s.kind[i] == kInactive) continue;
        if (x[i] < lo)
          x[i] += length;
        else if (x[i] >= lo + length)
          x[i] -= length;
      }
    }
  }
};

} // namespace intusph
