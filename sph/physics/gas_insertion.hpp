// Gas insertion (mass transfer into a bubble): the thesis's change to SPHysics's
// step_predictor_corrector (6.6), made a routine of its own that runs between steps.
//
// A prescribed gas mass rate (kg/s; kg/(m s) in 2-D) accrues between start and end; at
// every insertion interval the mass owed becomes whole particles of the gas phase, each
// with the mass of that phase's particles (rho0 dx^d), the remainder carried to the next
// event. Placement, from a seeded generator so runs repeat:
//   centre     uniformly in a ball of radius spread R_b about the bubble's centre of mass
//              (6.6, "at the bubble centre with a random jitter");
//   interface  half a spacing inside a randomly chosen gas particle of the interface
//              (a gas particle with another phase within 1.5 dx), towards the centre,
//              jittered by a quarter spacing: where mass transfer physically happens.
// A candidate closer than min_distance dx to any particle is rejected and another drawn
// (up to 200 tries; what cannot be placed stays owed).
// Densities: a continuity density is the time integral of the kernel sum's rate, so a
// particle that appears must add what the sum would gain: every neighbour j within 2h gets
// rho_j V_n W_jn (the multiphase form 5.34; m_n W_jn for the standard form 5.33), and the
// new particle takes the number-density value m_n sum_j W_nj (self included). Without this
// the added mass would raise no density and no pressure, and the bubble would not grow
// (the thesis needed shifting to make its bubble grow at all, Figure 6.22). The new
// particle takes the velocity of its nearest gas particle.
#pragma once

#include "sph/io/params.hpp"
#include "sph/physics/bubble_tracking.hpp"
#include "sph/physics/free_surface.hpp"
#include "sph/physics/particle_state.hpp"
#include "sph/physics/phase_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace intusph {

struct InsertionState {
  double owed_mass = 0;      // accrued, not yet inserted
  double accrued_until = -1; // time up to which the rate has been accrued (-1: not started)
  double next_event = 0;
  std::uint64_t inserted = 0;
  double inserted_mass = 0;
  std::mt19937_64 rng;

  std::string serialise() const {
    std::ostringstream out;
    out.precision(17);
    out << owed_mass << ' ' << accrued_until << ' ' << next_event << ' ' << inserted << ' '
        << inserted_mass << ' ' << rng;
    return out.str();
  }
  // False (and the state unchanged) for text that is not a state serialise() wrote.
  bool deserialise(const std::string& text) {
    std::istringstream in(text);
    InsertionState read;
    in >> read.owed_mass >> read.accrued_until >> read.next_event >> read.inserted >>
        read.inserted_mass >> read.rng;
    if (!in || !(in >> std::ws).eof() || !std::isfinite(read.owed_mass) ||
        !std::isfinite(read.accrued_until) || !std::isfinite(read.next_event) ||
        !(read.inserted_mass >= 0) || !std::isfinite(read.inserted_mass))
      return false;
    *this = read;
    return true;
  }
};

// Inserts what is owed at `time` if an insertion event is due; returns the number of
// particles added (appended at the end of every array in use, ids from next_id on).
template <int Dim, class Kernel, class Real>
std::size_t insert_gas(ParticleState<Dim, Real>& s, CellList<Dim>& cells, const PhaseTable& phases,
                       const Kernel& kernel, ContinuityForm continuity,
                       const Params::Insertion& ins, double dx, double time, InsertionState& st,
                       std::int64_t& next_id) {
  if (time + 1e-15 < st.next_event) return 0;
  while (st.next_event <= time + 1e-15)
    st.next_event += ins.interval;
  const double from = std::max(st.accrued_until < 0 ? ins.start : st.accrued_until, ins.start);
  const double to = std::min(time, ins.end);
  if (to > from) st.owed_mass += ins.mass_rate * (to - from);
  st.accrued_until = std::max(st.accrued_until, to);

  const std::size_t n0 = s.size();
  const PhaseMoments<Dim> gas = phase_moments<Dim>(s, ins.phase);
  if (gas.mass <= 0) return 0; // no bubble to feed
  const std::array<double, Dim>& centre = gas.centre;
  const double particle_mass = gas.particle_mass;
  const int wanted = static_cast<int>(std::floor(st.owed_mass / particle_mass + 1e-9));
  if (wanted <= 0) return 0;
  const double radius = volume_equivalent_radius<Dim>(gas.volume);

  // Particles near the bubble: the only ones a candidate can come close to.
  const double support = 2.0 * kernel.h;
  const double reach = radius + 2.0 * dx + support,
               min2 = ins.min_distance * ins.min_distance * dx * dx;
  std::vector<std::size_t> near, interface;
  if (ins.at_interface) {
    std::vector<std::uint8_t> flags;
    cells.rebuild(s); // reorders s, so it comes before any index is kept
    flag_phase_interface<Dim>(s, cells, ins.phase, dx, kernel.h, flags);
    for (std::size_t i = 0; i < n0; ++i)
      if (flags[i]) interface.push_back(i);
  }
  for (std::size_t i = 0; i < n0; ++i) {
    if (s.kind[i] == kInactive) continue;
    double r2 = 0;
    for (int d = 0; d < Dim; ++d)
      r2 += (s.x[d][i] - centre[d]) * (s.x[d][i] - centre[d]);
    if (r2 < reach * reach) near.push_back(i);
  }
  if (ins.at_interface && interface.empty()) return 0;
  // Id order: the random draws pick the same particles whatever the order in memory.
  const auto by_id = [&](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; };
  std::sort(interface.begin(), interface.end(), by_id);
  std::sort(near.begin(), near.end(), by_id);

  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto in_ball = [&](double r, double* out) {
    double q2;
    do {
      q2 = 0;
      for (int d = 0; d < Dim; ++d)
        out[d] = unit(st.rng), q2 += out[d] * out[d];
    } while (q2 > 1.0);
    for (int d = 0; d < Dim; ++d)
      out[d] *= r;
  };
  std::size_t added = 0;
  for (int k = 0; k < wanted; ++k) {
    double x[Dim];
    bool placed = false;
    for (int attempt = 0; attempt < 200 && !placed; ++attempt) {
      double jitter[Dim];
      if (ins.at_interface) {
        std::uniform_int_distribution<std::size_t> pick(0, interface.size() - 1);
        const std::size_t i = interface[pick(st.rng)];
        double inward[Dim], length = 0;
        for (int d = 0; d < Dim; ++d)
          inward[d] = centre[d] - s.x[d][i], length += inward[d] * inward[d];
        length = std::max(std::sqrt(length), 1e-300);
        in_ball(0.25 * dx, jitter);
        for (int d = 0; d < Dim; ++d)
          x[d] = s.x[d][i] + 0.5 * dx * inward[d] / length + jitter[d];
      } else {
        in_ball(ins.spread * radius, jitter);
        for (int d = 0; d < Dim; ++d)
          x[d] = centre[d] + jitter[d];
      }
      placed = true;
      for (std::size_t j : near) {
        double r2 = 0;
        for (int d = 0; d < Dim; ++d)
          r2 += (x[d] - s.x[d][j]) * (x[d] - s.x[d][j]);
        if (r2 < min2) {
          placed = false;
          break;
        }
      }
    }
    if (!placed) break; // stays owed
    // The nearest gas particle lends its velocity; the densities take the new kernel terms.
    std::size_t nearest = near.front();
    double best = 1e300, number_density = kernel.w(0.0);
    std::vector<std::pair<std::size_t, double>> touched;
    for (std::size_t j : near) {
      double r2 = 0;
      for (int d = 0; d < Dim; ++d)
        r2 += (x[d] - s.x[d][j]) * (x[d] - s.x[d][j]);
      if (r2 < support * support) {
        const double w = kernel.w(std::sqrt(r2));
        number_density += w;
        if (s.kind[j] == kFluid) touched.emplace_back(j, w);
      }
      if (s.kind[j] == kFluid && s.phase[j] == ins.phase && r2 < best) best = r2, nearest = j;
    }
    const double rho_new = particle_mass * number_density, volume_new = particle_mass / rho_new;
    if (continuity != ContinuityForm::Summation)
      for (const auto& [j, w] : touched) {
        s.rho[j] += continuity == ContinuityForm::Multiphase ? s.rho[j] * volume_new * w
                                                             : particle_mass * w;
        phases.refresh_pressure(s, j);
      }
    const std::size_t n = s.size();
    s.for_each_array([n](auto& a) {
      if (a.size() == n) a.resize(n + 1); // fields of options not in use stay empty
    });
    for (int d = 0; d < Dim; ++d) {
      s.x[d][n] = s.x_old[d][n] = x[d];
      s.v[d][n] = s.v_old[d][n] = s.v[d][nearest];
    }
    s.rho[n] = s.rho_old[n] = rho_new;
    s.mass[n] = particle_mass;
    s.phase[n] = ins.phase;
    if (s.thermal()) // the new gas takes the temperature of the gas it joins
      s.temperature[n] = s.temperature_old[n] = s.temperature[nearest], s.dtemp[n] = 0,
      s.conduction_scale[n] = s.conduction_scale[nearest], s.thermal_group[n] = -1,
      s.thermal_class[n] = s.thermal_class[nearest];
    if (!s.nu.empty()) s.nu[n] = s.nu[nearest];
    phases.refresh_pressure(s, n);
    s.kind[n] = kFluid;
    s.id[n] = next_id++;
    near.push_back(n);
    st.owed_mass -= particle_mass;
    st.inserted += 1;
    st.inserted_mass += particle_mass;
    ++added;
  }
  return added;
}

} // namespace intusph
