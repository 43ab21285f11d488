// Particle placement (SPHysicsGen's box, fill_part, drop and boundaries_* routines made
// general): lattices (simple cubic, BCC), fluid regions painted in order, container walls and
// plates of two staggered layers of fixed boundary particles, initial density and pressure.
#pragma once

#include "case_spec.hpp"
#include "particles.hpp"

namespace intusph::gen {

// Places all particles (boundary rows first, then fluid), fills in the derived values of
// spec.params (masses, counts) and returns the particle set.
ParticleSet build_particles(CaseSpec& spec);

} // namespace intusph::gen
