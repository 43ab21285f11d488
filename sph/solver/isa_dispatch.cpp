#include "sph/solver/isa_dispatch.hpp"

#include "sph/io/error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <system_error>
#include <unistd.h>
#include <vector>

extern char** environ;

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

namespace {
// A level build started with this variable set exits at once with kProbeStatus: the
// portable build's check that the sibling it is about to exec really runs (a truncated or
// damaged file would otherwise take the run down with SIGSEGV and no message).
constexpr const char* kProbeVariable = "INTUSPH_ISA_PROBE";
constexpr int kProbeStatus = 73;
} // namespace

#ifndef INTUSPH_ISA
namespace {
// How the sibling answered the probe: "" when it runs, else what went wrong.
std::string probe(const std::filesystem::path& sibling) {
  std::vector<std::string> variables;
  for (char** e = environ; *e; ++e)
    variables.emplace_back(*e);
  variables.push_back(std::string(kProbeVariable) + "=1");
  std::vector<char*> envp;
  for (auto& v : variables)
    envp.push_back(v.data());
  envp.push_back(nullptr);
  std::string path = sibling.string();
  char* args[] = {path.data(), nullptr};
  pid_t pid = 0;
  const int spawned = ::posix_spawn(&pid, path.c_str(), nullptr, nullptr, args, envp.data());
  if (spawned != 0) return std::string("cannot start: ") + std::strerror(spawned);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return "cannot wait for it";
  if (WIFEXITED(status) && WEXITSTATUS(status) == kProbeStatus) return "";
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  return "exit status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1);
}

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
  if (std::getenv(kProbeVariable)) std::_Exit(kProbeStatus);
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
    const std::string broken = probe(sibling);
    if (!broken.empty()) {
      if (!wanted.empty())
        throw InputError("INTUSPH_ISA=" + wanted + ": " + sibling.string() + " does not run (" +
                         broken + ")");
      std::fprintf(stderr,
                   "intusph-sph: warning: %s does not run (%s), truncated or damaged? Running "
                   "the portable build; rebuild or reinstall to get the faster one back\n",
                   sibling.c_str(), broken.c_str());
      return;
    }
    ::execv(sibling.c_str(), argv);
    // execv returns only on failure: go on with the portable build.
    return;
  }
#endif
}

bool prefer_passive_waiting() {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return false;
  if (std::getenv(kProbeVariable)) return false; // (a probe exits before any thread starts)
  return ::setenv("OMP_WAIT_POLICY", "passive", 1) == 0;
}

void restart_with_settings(char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return; // no /proc: go on with the runtime's own policy
  ::execv(self.c_str(), argv);
  // execv returns only on failure: go on as we are.
}

} // namespace intusph
