#include "mfstab/lammps_driver.hpp"

#include "mfstab/io/process.hpp"
#include "mfstab/timing.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace mfstab {

namespace {

std::string g17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

int type_of(AtomGroup g) {
  switch (g) {
  case AtomGroup::interior:
    return 1;
  case AtomGroup::bottom:
    return 2;
  case AtomGroup::top:
    return 3;
  case AtomGroup::lower_face:
    return 4;
  default:
    return 5;
  }
}

void read_frame(const std::string& path, std::size_t n, LammpsFrame& f) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("LAMMPS wrote no dump '" + path + "'");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("ITEM: ATOMS", 0) == 0) break;
  f.x.assign(n, Vec<2>::Zero());
  f.atom_energy.assign(n, 0.0);
  f.atom_virial.assign(n, Mat<2>::Zero());
  std::size_t count = 0;
  long id;
  double x, y, pe, sxx, syy, sxy;
  while (in >> id >> x >> y >> pe >> sxx >> syy >> sxy) {
    if (id < 1 || std::size_t(id) > n)
      throw std::runtime_error("dump '" + path + "': atom id " + std::to_string(id));
    f.x[id - 1] = Vec<2>(x, y);
    f.atom_energy[id - 1] = pe;
    f.atom_virial[id - 1] << sxx, sxy, sxy, syy;
    ++count;
  }
  if (count != n)
    throw std::runtime_error("dump '" + path + "': " + std::to_string(count) + " atoms, expected " +
                             std::to_string(n));
}

} // namespace

void LammpsLoading::validate() const {
  for (double d : top_displacement)
    if (!std::isfinite(d))
      throw InvalidInput("top displacement = " + num(d) + ": must be a finite number");
  if (!(force_tolerance > 0.0))
    throw InvalidInput("minimize force tolerance = " + num(force_tolerance) + ": must be > 0");
  if (max_iterations < 1)
    throw InvalidInput("minimize iterations = " + std::to_string(max_iterations) +
                       ": must be >= 1");
}

bool lammps_available(const std::string& lmp) {
  return !lmp.empty() && ::access(lmp.c_str(), X_OK) == 0;
}

LammpsRun run_lammps_plate(const std::string& lmp, const std::string& work_dir,
                           const AtomicPlate& plate, const LennardJones& potential,
                           const LammpsLoading& loading) {
  potential.check();
  loading.validate();
  namespace fs = std::filesystem;
  fs::create_directories(work_dir);
  const std::size_t n = plate.x.size();
  const double margin = 0.2 * plate.height() + 5.0 * potential.cutoff;
  const bool crack = plate.crack_length > 0.0;
  {
    std::ofstream d(work_dir + "/plate.data");
    d << "# mfstab atomic plate " << plate.nx << " x " << plate.ny << ", spacing "
      << g17(plate.spacing) << ", crack " << g17(plate.crack_length) << "\n\n"
      << n << " atoms\n5 atom types\n\n"
      << g17(-margin) << " " << g17(plate.width() + margin) << " xlo xhi\n"
      << g17(-margin) << " " << g17(plate.height() + margin) << " ylo yhi\n"
      << "-0.5 0.5 zlo zhi\n\nMasses\n\n1 1\n2 1\n3 1\n4 1\n5 1\n\nAtoms # atomic\n\n";
    for (std::size_t i = 0; i < n; ++i)
      d << i + 1 << " " << type_of(plate.group[i]) << " " << g17(plate.x[i](0)) << " "
        << g17(plate.x[i](1)) << " 0\n";
  }
  std::ostringstream s;
  s << "# written by mfstab (lammps_driver.cpp)\nunits lj\ndimension 2\nboundary f f p\n"
       "atom_style atomic\natom_modify map array\nread_data plate.data\n"
       "pair_style lj/cut "
    << g17(potential.cutoff) << "\npair_coeff * * " << g17(potential.epsilon) << " "
    << g17(potential.sigma) << "\n"
    << "group bottom type 2\ngroup top type 3\ngroup lower type 4\ngroup upper type 5\n"
    << "neighbor 0.3 bin\nneigh_modify delay 0 every 1 check yes\n"
    << (crack ? "neigh_modify exclude group lower upper\n" : "")
    << "compute pe all pe/atom\ncompute st all stress/atom NULL\n"
       "fix hold_bottom bottom setforce 0.0 0.0 0.0\nfix hold_top top setforce 0.0 0.0 0.0\n"
       "fix plane all enforce2d\nthermo_style custom step pe fnorm\nthermo_modify norm no\n"
       "thermo 1000\nmin_style "
    << loading.min_style
    << "\n"
    // the force-based line search: the energy's round-off (1e-16 of 2.6e5 epsilon on the full
    // plate) stalls the default backtracking search ("linesearch alpha is zero")
    << "min_modify line quadratic\n";
  double previous = 0.0;
  const int steps = static_cast<int>(loading.top_displacement.size());
  for (int k = 0; k <= steps; ++k) {
    const double u = k == 0 ? 0.0 : loading.top_displacement[k - 1];
    // the increment as a homogeneous stretch of the whole plate (bottom row 0, top row u - u_prev),
    // the minimiser's start: moving the top row alone would tear it off at the first step
    if (k > 0)
      s << "displace_atoms all ramp y 0.0 " << g17(u - previous) << " y 0.0 "
        << g17(plate.height() + previous) << " units box\n";
    previous = u;
    s << "minimize 0.0 " << g17(loading.force_tolerance) << " " << loading.max_iterations << " "
      << 10 * loading.max_iterations << "\n"
      << "dump d all custom 1 frame_" << k << ".txt id x y c_pe c_st[1] c_st[2] c_st[4]\n"
      << "dump_modify d format float %.17g sort id\nrun 0\nundump d\n"
      << "print \"MFSTAB_FRAME " << k << " $(pe:%.17g)\"\n";
  }
  {
    std::ofstream in(work_dir + "/in.plate");
    in << s.str();
  }
  // no shell: the work folder and the program's path reach LAMMPS as they are
  ProcessRequest lammps;
  lammps.argv = {lmp, "-in", "in.plate", "-log", "log.lammps", "-screen", "none"};
  lammps.working_dir = work_dir;
  lammps.log = work_dir + "/lmp_stdout.txt";
  const auto t0 = Clock::now();
  const ProcessResult rc = run_process(lammps);
  LammpsRun run;
  run.seconds = seconds_since(t0);
  if (!rc.succeeded())
    throw std::runtime_error("LAMMPS failed in '" + work_dir + "': '" + lmp + "' " + rc.status() +
                             "; last lines of log.lammps:\n" +
                             file_tail(work_dir + "/log.lammps", 15) + "last lines of " +
                             lammps.log + ":\n" + file_tail(lammps.log, 5));
  std::ifstream log(work_dir + "/log.lammps");
  std::vector<double> energies(steps + 1, std::nan(""));
  std::vector<int> iterations(steps + 1, 0);
  int minimisation = 0; // the minimiser's statistics come once per frame, in order
  for (std::string line; std::getline(log, line);) {
    if (line.rfind("MFSTAB_FRAME ", 0) == 0) {
      std::istringstream is(line.substr(13));
      int k;
      double e;
      if (is >> k >> e && k >= 0 && k <= steps) energies[k] = e;
    }
    const auto at = line.find("Iterations, force evaluations = ");
    if (at != std::string::npos && minimisation <= steps)
      iterations[minimisation++] = std::atoi(line.c_str() + at + 32);
  }
  for (int k = 0; k <= steps; ++k) {
    LammpsFrame f;
    f.top_displacement = k == 0 ? 0.0 : loading.top_displacement[k - 1];
    f.energy = energies[k];
    f.iterations = iterations[k];
    if (!std::isfinite(f.energy))
      throw std::runtime_error("LAMMPS log '" + work_dir + "/log.lammps' has no energy of frame " +
                               std::to_string(k));
    read_frame(work_dir + "/frame_" + std::to_string(k) + ".txt", n, f);
    run.frames.push_back(std::move(f));
  }
  return run;
}

} // namespace mfstab
