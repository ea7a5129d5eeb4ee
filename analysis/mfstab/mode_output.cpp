#include "mfstab/mode_output.hpp"

#include "mfstab/atomic_file.hpp"
#include "mfstab/vtk_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

namespace mfstab {

void write_modes(const std::string& dir, const ModesResult<2>& r, const Configuration<2>& c) {
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  csv << "mode,omega2_re,omega2_im,omega2_over_omega0sq,kind\n";
  for (std::size_t m = 0; m < r.modes.size(); ++m) {
    const Mode& md = r.modes[m];
    csv << m << ',' << fmt(md.omega2.real()) << ',' << fmt(md.omega2.imag()) << ','
        << fmt(md.omega2.real() / r.omega0_sq) << ',' << md.kind << '\n';
    std::vector<Eigen::Vector3d> pts;
    VtkField re{"mode_real", 3, {}}, im{"mode_imag", 3, {}};
    for (std::size_t I = 0; I < c.x.size(); ++I) {
      pts.emplace_back(c.x[I](0), c.x[I](1), 0.0);
      for (int a = 0; a < 3; ++a) {
        re.values.push_back(a < 2 ? md.shape(2 * I + a).real() : 0.0);
        im.values.push_back(a < 2 ? md.shape(2 * I + a).imag() : 0.0);
      }
    }
    char name[64];
    std::snprintf(name, sizeof name, "/mode_%03zu.vtu", m);
    write_vtu(dir + name, pts, {re, im});
  }
  write_file_atomically(dir + "/modes.csv", csv.str());
}

} // namespace mfstab
