#include "sph/io/particles.hpp"

#include <algorithm>

namespace intusph {

void ParticleSet::reserve(std::size_t n) {
  for (auto* field : {&x, &y, &z, &u, &v, &w, &rho, &p, &mass})
    field->reserve(n);
  phase.reserve(n);
  kind.reserve(n);
  id.reserve(n);
}

void ParticleSet::push_back(double px, double py, double pz, double vx, double vy, double vz,
                            double density, double pressure, double particle_mass, int phase_id,
                            ParticleKind particle_kind) {
  id.push_back(static_cast<std::int64_t>(x.size()));
  x.push_back(px), y.push_back(py), z.push_back(pz);
  u.push_back(vx), v.push_back(vy), w.push_back(vz);
  rho.push_back(density), p.push_back(pressure), mass.push_back(particle_mass);
  phase.push_back(phase_id);
  kind.push_back(static_cast<std::uint8_t>(particle_kind));
}

std::size_t ParticleSet::count(ParticleKind k) const {
  return static_cast<std::size_t>(
      std::count(kind.begin(), kind.end(), static_cast<std::uint8_t>(k)));
}

std::size_t ParticleSet::count_phase(int phase_id, ParticleKind k) const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < size(); ++i)
    if (phase[i] == phase_id && kind[i] == static_cast<std::uint8_t>(k)) ++n;
  return n;
}

} // namespace intusph
