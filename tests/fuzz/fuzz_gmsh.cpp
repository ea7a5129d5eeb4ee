// libFuzzer target: a Gmsh .msh file through the reader (both dimensions). Bad input must end in
// InvalidInput; anything else is a finding. The reader takes a path: the input is written to a
// file of this process first.
#include "mfstab/io/gmsh_reader.hpp"
#include "mfstab/types.hpp"

#include <cstdint>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mfstab;
  static const std::string path = "/tmp/mfstab_fuzz_gmsh_" + std::to_string(::getpid()) + ".msh";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), long(size));
  try {
    if (gmsh_dimension(path) == 3)
      read_gmsh<3>(path);
    else
      read_gmsh<2>(path);
  } catch (const InvalidInput&) {
  }
  return 0;
}
