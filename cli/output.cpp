#include "output.hpp"

#include "version.hpp"

#include <chrono>
#include <ctime>

namespace mfstab::cli {

nlohmann::json provenance(int argc, char** argv) {
  nlohmann::json j;
  j["program"] = "mfstab";
  j["version"] = MFSTAB_VERSION;
  j["git_revision"] = MFSTAB_GIT_REVISION;
  std::string cmd;
  for (int i = 0; i < argc; ++i)
    cmd += (i ? " " : "") + std::string(argv[i]);
  j["command_line"] = cmd;
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  j["created_utc"] = buf;
  return j;
}

nlohmann::json run_provenance(int argc, char** argv) {
  const nlohmann::json p = provenance(argc, argv);
  nlohmann::json j;
  for (const char* key : {"program", "version", "git_revision", "command_line", "created_utc"})
    j[key] = p[key];
  return j;
}

} // namespace mfstab::cli
