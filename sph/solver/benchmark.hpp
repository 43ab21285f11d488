// `intusph-sph --benchmark`: fixed dam-break cases in 2-D and 3-D, timed without output.
#pragma once

namespace intusph {
int run_benchmark(bool quick);
}
