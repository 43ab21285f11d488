// Run-time instruction-set dispatch (issue 16). The solver is built once for the portable
// x86-64 baseline (SSE2: intusph-sph) and, on x86-64 with GCC or Clang, again for the
// x86-64-v3 level (AVX2, FMA) as intusph-sph-x86-64-v3 beside it. At start-up the baseline
// executable replaces itself (execv, before MPI or OpenMP start) with that build where the
// CPU runs it, so the force loop uses the vector width the machine has. A separate
// executable rather than clones inside one: it is compiled whole for its level, and no inline
// function built for AVX2 can be linked into code that runs on an older CPU. (An AVX-512
// build, x86-64-v4, measured slower than the AVX2 one here, so none is made.)
//
// INTUSPH_ISA=baseline keeps the portable build (a run is bit-identical only within one
// build: the vector width groups the sums, and FMA rounds once); INTUSPH_ISA=x86-64-v3 asks
// for that level, refused with one line if the CPU lacks it or it was not built.
#pragma once

namespace intusph {

// The level this executable was compiled for: "x86-64" (baseline) or "x86-64-v3".
const char* build_isa();

// In the baseline executable: execs the chosen sibling build and does not return, or returns
// when this build is the one to run (no wider level, no sibling built or installed, or
// INTUSPH_ISA=baseline). Throws InputError for an unknown INTUSPH_ISA or one the CPU lacks.
void exec_best_isa(char** argv);

// The OpenMP wait policy. Threads that spin while they wait take the core a thread with work
// needs on a busy machine (2-D dam break, 2 threads beside a busy process: 4.5 s spinning,
// 3.3 s sleeping, against 1.6 s on an idle machine either way), so intusph-sph waits
// passively unless the user chose (OMP_WAIT_POLICY or GOMP_SPINCOUNT set). The runtime reads
// its settings as the program loads, so the setting takes a fresh start:
// prefer_passive_waiting sets the variable and says whether it did; exec_best_isa then
// passes it to the sibling it execs, and restart_with_settings, called where no sibling took
// over, execs this same program again (once: the variable is set then).
bool prefer_passive_waiting();
void restart_with_settings(char** argv);

} // namespace intusph
