#include "shipped_files.hpp"

#include "mfstab/types.hpp"

#include <filesystem>

namespace mfstab::cli {

std::string shipped_path(const std::string& relative, const std::string& option) {
  if (std::filesystem::exists(relative)) return relative;
  const std::string in_source = std::string(MFSTAB_SOURCE_DIR) + "/" + relative;
  if (std::filesystem::exists(in_source)) return in_source;
  throw InvalidInput("'" + relative + "' is neither in the current folder nor in the source tree " +
                     MFSTAB_SOURCE_DIR + ": run from the top of a checkout or give " + option);
}

} // namespace mfstab::cli
