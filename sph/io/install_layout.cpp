#include "sph/io/install_layout.hpp"

#include <cstdlib>
#include <system_error>

namespace intusph {

namespace fs = std::filesystem;

namespace {
fs::path executable_dir() {
  std::error_code ec;
  // Linux names the running executable in /proc; elsewhere there is no installed layout to
  // find and the build-tree paths apply.
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}
} // namespace

bool running_from_build_tree() {
  std::error_code ec;
  const fs::path dir = executable_dir();
  return dir.empty() || fs::equivalent(dir, INTUSPH_BUILD_BIN_DIR, ec);
}

fs::path installed_share_dir() {
  if (const char* env = std::getenv("INTUSPH_SHARE"); env && *env) return fs::path(env);
  const fs::path dir = executable_dir();
  if (dir.empty() || running_from_build_tree()) return {};
  const fs::path share = dir.parent_path() / "share" / "intusph";
  std::error_code ec;
  return fs::is_directory(share, ec) ? share : fs::path();
}

const char* intusph_version() {
  return INTUSPH_VERSION;
}

} // namespace intusph
