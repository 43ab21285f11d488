// Reads an original SPHysicsGen_2D answer file (CaseN.txt, one answer per line) and makes
// the same particles the original generator makes, value for value.
//
// Supported subset: geometry 1 (BOX), floor slope 0, no added walls, obstacles, wavemakers,
// gates or floating bodies, initial condition 2 (filled rectangular regions, any number),
// any kernel / algorithm / filter / viscosity / EoS / boundary answers. The arithmetic copies
// the original's mixed REAL*4 / REAL*8 evaluation (SPHYSICSgen_2D.f, subroutines box,
// boundaries_left/right/bottom, fill_part, pressure, p_boundaries, correct_p_boundaries), so
// the INDAT and IPART written from it match the original files to the printed digit.
#pragma once

#include "sph/io/particles.hpp"
#include "sph/io/sphysics_format.hpp"

#include <string>

namespace intusph::gen {

struct SphysicsCase {
  sphysics::Indat indat;
  ParticleSet particles;
  Params params;
  // Fluid particles at the very position of another: the original fills every region from
  // the floor up, so regions that overlap hold particles twice. It runs them (as intusph
  // does), but their separation then starts from round-off, and with a kernel whose gradient
  // does not vanish at r = 0 (quadratic) the two codes part from the first steps.
  std::size_t coincident = 0;
};

// max_particles: refuse (naming the spacing line) a box estimated above this many particles.
SphysicsCase read_sphysics_answers(const std::string& file, std::size_t max_particles = 50'000'000);

} // namespace intusph::gen
