#include "mfstab/taylor_bar_mesh.hpp"

#include "mfstab/io/process.hpp"

#include <cstdio>
#include <filesystem>

#include <unistd.h>

namespace mfstab {

namespace fs = std::filesystem;

double taylor_bar_element_size(const std::string& resolution) {
  if (resolution == "coarse") return 1.5e-3;
  if (resolution == "paper") return 0.56e-3;
  if (resolution == "fine") return 0.40e-3;
  throw InvalidInput("taylor.resolution = '" + resolution + "': allowed are coarse, paper, fine");
}

std::string scene_relative_path(const Scene& s, const std::string& path) {
  if (path.empty() || fs::path(path).is_absolute()) return path;
  const fs::path dir = fs::path(s.name()).parent_path();
  if (!dir.empty() && fs::exists(dir / path)) return (dir / path).string();
  return path;
}

// `gmsh -3` of the .geo at element size h into the cache folder, unless the file is there;
// written under a temporary name and renamed, so that an interrupted generation leaves nothing.
// Gmsh runs without a shell (io/process.hpp), its output in <mesh>.log.
std::string generate_taylor_bar_mesh(const std::string& gmsh, const std::string& geo, double h,
                                     bool quarter, const std::string& cache) {
  if (!fs::exists(geo))
    throw InvalidInput("mesh.geo = '" + geo +
                       "': no such file (the shipped one is "
                       "solver/meshes/taylor_bar.geo)");
  char name[96];
  std::snprintf(name, sizeof name, "taylor_bar_%s_h%.0fum.msh", quarter ? "quarter" : "full",
                h * 1e6);
  fs::create_directories(cache);
  const std::string target = (fs::path(cache) / name).string();
  if (fs::exists(target)) return target;
  const std::string part = target + ".part" + std::to_string(::getpid()) + ".msh";
  char size[32];
  std::snprintf(size, sizeof size, "%.9g", h);
  ProcessRequest r;
  r.argv = {gmsh, "-3", "-setnumber", "h",  size, "-setnumber", "quarter", quarter ? "1" : "0",
            geo,  "-o", part,         "-v", "2"};
  r.log = target + ".log";
  ProcessResult done;
  try {
    done = run_process(r);
  } catch (const ProcessError& e) {
    throw InvalidInput("mesh.gmsh = '" + gmsh + "': " + e.what());
  }
  if (!done.succeeded() || !fs::exists(part)) {
    fs::remove(part);
    require_success(done, r, "mesh generation of " + geo);
    throw std::runtime_error("mesh generation of " + geo + ": gmsh wrote no mesh; see " + r.log);
  }
  fs::rename(part, target);
  return target;
}

} // namespace mfstab
