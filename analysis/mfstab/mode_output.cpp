#include "mfstab/mode_output.hpp"

#include "mfstab/io/atomic_file.hpp"
#include "mfstab/io/vtk_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

namespace mfstab {

void write_modes(const std::string& dir, const ModesResult<2>& r, const Configuration<2>& c,
                 const VtkCells& cells) {
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  csv << "mode,omega2_re,omega2_im,omega2_over_omega0sq,kind\n";
  std::vector<std::pair<double, std::string>> steps; // modes.pvd: mode index as the time
  for (std::size_t m = 0; m < r.modes.size(); ++m) {
    const Mode& md = r.modes[m];
    csv << m << ',' << fmt(md.omega2.real()) << ',' << fmt(md.omega2.imag()) << ','
        << fmt(md.omega2.real() / r.omega0_sq) << ',' << md.kind << '\n';
    std::vector<Eigen::Vector3d> pts;
    VtkField re{"mode_real", 3, {}}, im{"mode_imag", 3, {}}, id{"particle_id", 1, {}};
    for (std::size_t I = 0; I < c.x.size(); ++I) {
      pts.emplace_back(c.x[I](0), c.x[I](1), 0.0);
      id.values.push_back(static_cast<double>(I));
      for (int a = 0; a < 3; ++a) {
        re.values.push_back(a < 2 ? md.shape(2 * I + a).real() : 0.0);
        im.values.push_back(a < 2 ? md.shape(2 * I + a).imag() : 0.0);
      }
    }
    char name[64];
    std::snprintf(name, sizeof name, "/mode_%03zu.vtu", m);
    write_vtu_cells(dir + name, pts, {re, im, id}, cells,
                    {{"mode", static_cast<double>(m)},
                     {"omega2_re_rad2_s2", md.omega2.real()},
                     {"omega2_im_rad2_s2", md.omega2.imag()},
                     {"omega2_over_omega0_sq", md.omega2.real() / r.omega0_sq}});
    steps.emplace_back(static_cast<double>(m), name + 1);
  }
  write_pvd(dir + "/modes.pvd", steps);
  write_file_atomically(dir + "/modes.csv", csv.str());
}

} // namespace mfstab
