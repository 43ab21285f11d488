// Where an intusph executable finds the data it ships (analytic material data, cases,
// reference data) and who built it: the installed layout PREFIX/bin beside
// PREFIX/share/intusph, found at run time from the executable's own path, so an installed
// or packaged toolkit is relocatable. Executables run from the build tree use the source
// tree instead. $INTUSPH_SHARE overrides both.
#pragma once

#include <filesystem>
#include <string>

namespace intusph {

// PREFIX/share/intusph for an installed executable, $INTUSPH_SHARE if set, or empty when the
// executable runs from the build tree (or its share folder is missing).
std::filesystem::path installed_share_dir();

// True when this executable is the one in the build tree (build/bin).
bool running_from_build_tree();

// The toolkit's version (CMake's project version) and the git commit it was built from.
const char* intusph_version();
const char* intusph_commit();

} // namespace intusph
