// libFuzzer target: a map tile (CSV rows) with its sidecar (JSON) through `mfstab merge`'s reader.
// The input is the sidecar, a line holding only "%%", then the CSV; both are written to files of
// this process and joined as a one-tile map. Bad input must end in InvalidInput; anything else is
// a finding.
#include "map_runs.hpp"
#include "output.hpp"

#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mfstab;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto cut = text.find("\n%%\n");
  const std::string sidecar = cut == std::string::npos ? text : text.substr(0, cut);
  const std::string csv = cut == std::string::npos ? "" : text.substr(cut + 4);
  static const std::string path = "/tmp/mfstab_fuzz_tile_" + std::to_string(::getpid()) + ".csv";
  std::ofstream(path, std::ios::binary) << csv;
  std::ofstream(path + ".json", std::ios::binary) << sidecar;
  try {
    join_tiles({path}, 1, cli::sidecar_readers());
  } catch (const InvalidInput&) {
  }
  return 0;
}
