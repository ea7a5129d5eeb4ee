// The scenes shipped in solver/scenes (and the meshes they name in solver/meshes), found from any
// working folder: first relative to the current folder (a checkout's top), then beside the running
// program where `cmake --install` put them (P/bin/mfstab -> P/share/mfstab/solver/...), then in the
// source tree this program was built from.
#pragma once

#include <string>

namespace mfstab::cli {

/// `relative` (e.g. "solver/scenes/taylor_bar.toml", a file or a folder) if it exists from here,
/// else the installed copy, else the same path under the source tree; throws InvalidInput naming
/// the places and the option that gives another (`option`, e.g. "--scene") when none exists.
std::string shipped_path(const std::string& relative, const std::string& option);

} // namespace mfstab::cli
