// Particle placement (SPHysicsGen's box, fill_part, drop and boundaries_* routines made
// general): lattices (simple cubic, BCC), fluid regions painted in order, container walls and
// plates of two staggered layers of fixed boundary particles, initial density and pressure.
#pragma once

#include "gen/case_spec.hpp"
#include "sph/io/particles.hpp"

namespace intusph::gen {

// Places all particles (boundary rows first, then fluid), fills in the derived values of
// spec.params (masses, counts) and returns the particle set.
// Refuses (naming 'spacing') a case whose particle count, estimated from the domain before
// anything is allocated, exceeds max_particles (intusph-gen --max-particles).
inline constexpr std::size_t kDefaultMaxParticles = 50'000'000;
ParticleSet build_particles(CaseSpec& spec, std::size_t max_particles = kDefaultMaxParticles);

} // namespace intusph::gen
