#include "sph/solver/isa_dispatch.hpp"

#include "sph/io/error.hpp"

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <unistd.h>

namespace intusph {

#ifdef INTUSPH_ISA
const char* build_isa() {
  return INTUSPH_ISA;
}
#else
const char* build_isa() {
  return "x86-64";
}
#endif

#ifndef INTUSPH_ISA
namespace {
// What the CPU runs, by the features each level's -march adds that matter to the solver.
bool cpu_has(const std::string& level) {
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
  __builtin_cpu_init();
  const bool v3 = __builtin_cpu_supports("avx") && __builtin_cpu_supports("avx2") &&
                  __builtin_cpu_supports("fma") && __builtin_cpu_supports("bmi") &&
                  __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("popcnt");
  if (level == "x86-64-v3") return v3;
#else
  (void)level;
#endif
  return false;
}
} // namespace
#endif

void exec_best_isa(char** argv) {
#ifdef INTUSPH_ISA
  (void)argv; // a level build: it is the one chosen
#else
  const char* asked = std::getenv("INTUSPH_ISA");
  const std::string wanted = asked ? asked : "";
  if (wanted == "baseline" || wanted == "x86-64") return;
  if (!wanted.empty() && wanted != "x86-64-v3")
    throw InputError("INTUSPH_ISA: expected baseline or x86-64-v3, got '" + wanted + "'");
  if (!wanted.empty() && !cpu_has(wanted))
    throw InputError("INTUSPH_ISA=" + wanted + ": this CPU lacks the instructions of that level");
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return;                           // no /proc: run the portable build
  for (const char* level : {"x86-64-v3"}) { // widest first, as more levels are added
    if (!wanted.empty() && wanted != level) continue;
    if (!cpu_has(level)) continue;
    const std::filesystem::path sibling =
        self.parent_path() / ("intusph-sph-" + std::string(level));
    if (!std::filesystem::is_regular_file(sibling, ec)) {
      if (!wanted.empty())
        throw InputError("INTUSPH_ISA=" + wanted + ": " + sibling.string() + " was not built");
      continue;
    }
    ::execv(sibling.c_str(), argv);
    // execv returns only on failure: go on with the portable build.
    return;
  }
#endif
}

} // namespace intusph
