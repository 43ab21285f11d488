// Particle data as the tools exchange it (the IPART analogue), structure-of-arrays.
//
// Physical axes are always x, y, z; a 2-D case lives in the x-z plane with y = 0, as in
// SPHysics 2-D. Rows keep the SPHysics order: fixed boundary, moving boundary, then fluid.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace intusph {

enum class ParticleKind : std::uint8_t { Fluid = 0, FixedBoundary = 1, MovingBoundary = 2 };

struct ParticleSet {
  int dimension = 3;
  std::vector<double> x, y, z;
  std::vector<double> u, v, w;
  std::vector<double> rho, p, mass;
  std::vector<std::int32_t> phase;
  std::vector<std::uint8_t> kind;
  std::vector<std::int64_t> id; // original row, so reordered output can be matched back

  std::size_t size() const { return x.size(); }
  void reserve(std::size_t n);
  void push_back(double px, double py, double pz, double vx, double vy, double vz, double density,
                 double pressure, double particle_mass, int phase_id, ParticleKind particle_kind);
  std::size_t count(ParticleKind k) const;
  std::size_t count_phase(int phase_id, ParticleKind k) const;
};

} // namespace intusph
