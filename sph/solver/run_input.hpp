// What a run directory holds: native (params.yaml + particles.vtu from intusph-gen) or an
// original SPHysics run (INDAT + IPART). Loading validates counts and phase ids before the
// first step, so bad input fails with one line naming the file.
#pragma once

#include "sph/io/params.hpp"
#include "sph/io/particles.hpp"

#include <string>

namespace intusph {

struct RunInput {
  Params params;
  ParticleSet particles;
  bool sphysics_clock = false; // follow SPHysics's clock and output quirks (see README)
  std::string source;          // file the parameters came from
};

RunInput load_run(const std::string& run_dir);

// Refuses phases whose pressure differences imply a Mach number above 0.3 (see README).
void check_weak_compressibility(const Params& params, const std::string& source);

} // namespace intusph
