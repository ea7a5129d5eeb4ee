#include "shipped_files.hpp"

#include "mfstab/types.hpp"

#include <filesystem>
#include <system_error>

namespace mfstab::cli {

namespace {

// The installed data folder of the running program: <folder of the executable>/MFSTAB_BIN_TO_DATA
// (e.g. ../share/mfstab), or "" where the executable's path is unknown.
std::string installed_data_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "";
  return (exe.parent_path() / MFSTAB_BIN_TO_DATA).lexically_normal().string();
}

} // namespace

std::string shipped_path(const std::string& relative, const std::string& option) {
  if (std::filesystem::exists(relative)) return relative;
  const std::string data = installed_data_dir();
  const std::string installed = data.empty() ? "" : data + "/" + relative;
  if (!installed.empty() && std::filesystem::exists(installed)) return installed;
  const std::string in_source = std::string(MFSTAB_SOURCE_DIR) + "/" + relative;
  if (std::filesystem::exists(in_source)) return in_source;
  throw InvalidInput("'" + relative + "' is neither in the current folder, nor installed (" +
                     (data.empty() ? std::string("program folder unknown") : data) +
                     "), nor in the source tree " + MFSTAB_SOURCE_DIR +
                     ": run from the top of a checkout or give " + option);
}

} // namespace mfstab::cli
