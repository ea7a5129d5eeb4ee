#include "mfstab/nanoplate_study.hpp"

#include "mfstab/io/atomic_file.hpp"
#include "mfstab/line_fit.hpp"
#include "mfstab/nanoplate_study_parts.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mfstab {

namespace nanoplate_study {

void Outputs::prepare() {
  Scene scene = Scene::from_file(os.scene);
  for (const std::string& a : os.sets)
    scene.set(a);
  if (os.nx < 0 || os.ny < 0 || os.steps < 0)
    throw InvalidInput("--nx, --ny, --steps: must be >= 0 (0: the scene's value)");
  if (os.nx > 0) scene.set("plate.atoms_x=" + std::to_string(os.nx));
  if (os.ny > 0) scene.set("plate.atoms_y=" + std::to_string(os.ny));
  if (os.steps > 0) scene.set("loading.steps=" + std::to_string(os.steps));
  const std::string kind = scene.text("scene.kind", "nanoplate");
  if (kind != "nanoplate" || scene.integer("scene.dimension", 2, 1, 3) != 2)
    throw InvalidInput("--scene '" + os.scene + "': scene.kind = '" + kind +
                       "', allowed a 2D nanoplate scene");
  p = read_nanoplate_settings(scene);
  scene.reject_unused();
  o.particles = os.particles;
  if (os.rules.empty()) {
    o.rules = {p.crack_rule, p.crack_rule == CrackRule::visibility ? CrackRule::diffraction
                                                                   : CrackRule::visibility};
  } else {
    for (const std::string& r : os.rules) {
      o.rules.push_back(parse_enum<CrackRule>(r, "--crack-rules"));
      if (std::count(o.rules.begin(), o.rules.end(), o.rules.back()) > 1)
        throw InvalidInput("--crack-rules lists '" + r + "' twice");
    }
  }
  o.lmp = os.lmp, o.work_dir = os.work, o.force_tolerance = os.ftol;
  o.stress_radius = os.stress_radius, o.stress_particles = os.stress_particles;
  if (std::find(os.particles.begin(), os.particles.end(), os.stress_particles) ==
      os.particles.end())
    throw InvalidInput("--stress-particles = " + std::to_string(os.stress_particles) +
                       ": must be one of --particles");
  o.validate();
  numbers = os.paper_numbers.empty() ? os.dir + "/paper_numbers.json" : os.paper_numbers;
  if (std::filesystem::exists(numbers)) {
    std::ifstream in(numbers);
    try {
      table = nlohmann::json::parse(in);
    } catch (const std::exception& e) {
      throw InvalidInput("--paper-numbers '" + numbers + "': not JSON (" + e.what() + ")");
    }
  }
}

namespace {

// A model's name in the CSV columns and figures: pm<N>_<rule>.
std::string column(const MeshfreeComparison& m) {
  return "pm" + std::to_string(m.run.particles) + "_" + to_string(m.rule);
}

} // namespace

void Outputs::write_tables() {
  const std::string& dir = os.dir;
  // energy.csv, l2_error.csv
  std::ostringstream e, l2;
  e << "step,top_displacement_sigma,strain,mm_strain_energy_epsilon";
  l2 << "step,top_displacement_sigma,strain";
  for (const MeshfreeComparison& m : c.meshfree)
    e << "," << column(m) << "_strain_energy_epsilon", l2 << "," << column(m);
  for (const MeshfreeComparison& m : c.meshfree)
    e << "," << column(m) << "_relative_difference";
  e << ",mm_minimiser_iterations,mm_broken_bonds\n";
  l2 << "\n";
  for (std::size_t k = 0; k < steps; ++k) {
    const double d = c.mm.frames[k].top_displacement;
    e << k << "," << fmt(d) << "," << fmt(d / p.height()) << "," << fmt(c.mm_strain_energy[k]);
    l2 << k << "," << fmt(d) << "," << fmt(d / p.height());
    for (const MeshfreeComparison& m : c.meshfree)
      e << "," << fmt(m.run.steps[k].energy - m.run.steps[0].energy),
          l2 << "," << fmt(m.l2_error[k]);
    for (const MeshfreeComparison& m : c.meshfree) {
      const double w = m.run.steps[k].energy - m.run.steps[0].energy;
      e << "," << (k == 0 ? "0" : fmt(w / c.mm_strain_energy[k] - 1.0));
    }
    e << "," << c.mm.frames[k].iterations << "," << c.mm_broken_bonds[k] << "\n";
    l2 << "\n";
  }
  write_file_atomically(dir + "/energy.csv", e.str());
  write_file_atomically(dir + "/l2_error.csv", l2.str());

  // convergence.csv at the last intact step; the fit is the first rule's
  std::vector<double> N, err;
  std::ostringstream cv;
  cv << "crack_rule,particles,l2_error_step_" << intact
     << ",l2_error_last_step,stress_points,seconds\n";
  for (const MeshfreeComparison& m : c.meshfree) {
    if (m.rule == o.rules.front()) N.push_back(m.run.particles), err.push_back(m.l2_error[intact]);
    cv << to_string(m.rule) << "," << m.run.particles << "," << fmt(m.l2_error[intact]) << ","
       << fmt(m.l2_error.back()) << "," << m.run.stress_points << "," << fmt(m.run.seconds) << "\n";
  }
  write_file_atomically(dir + "/convergence.csv", cv.str());
  const LineFit fit = fit_log_log(N, err); // e = C N^rate over the points with e > 0
  C = std::exp(fit.intercept), rate = fit.slope;

  // stress_yy_step<k>.csv: the atoms of every s-th even row and s-th column (at most ~3,000
  // points), at each stress step
  const MeshfreeComparison* ms = nullptr;
  for (const MeshfreeComparison& m : c.meshfree)
    if (!m.stress_at_atoms.empty()) ms = &m;
  int stride = 1;
  while (double(p.atoms_x / stride) * (p.atoms_y / stride) > 3000.0)
    ++stride;
  const int row_stride = stride % 2 ? stride + 1 : stride; // even rows only: a regular grid
  for (std::size_t t = 0; t < c.stress_steps.size(); ++t) {
    std::ostringstream st;
    st << "x_sigma,y_sigma,mm_sigma_yy,pm_sigma_yy\n";
    std::vector<double> mm_values, pm_values;
    for (int j = 0; j < p.atoms_y; j += row_stride)
      for (int i = 0; i < p.atoms_x; i += stride) {
        const std::size_t a = std::size_t(j) * p.atoms_x + i;
        st << fmt(c.plate.x[a](0)) << "," << fmt(c.plate.x[a](1)) << ","
           << fmt(c.mm_stress[t][a](1, 1)) << "," << fmt(ms->stress_at_atoms[t][a](1, 1)) << "\n";
        mm_values.push_back(c.mm_stress[t][a](1, 1));
        pm_values.push_back(ms->stress_at_atoms[t][a](1, 1));
      }
    stress_csv.push_back(dir + "/stress_yy_step" + std::to_string(c.stress_steps[t]) + ".csv");
    write_file_atomically(stress_csv.back(), st.str());
    // one colour range for both: from the lower of their 1st to the higher of their 99th
    // percentiles (the tip's peak would wash out the rest; after MM's fracture its stresses
    // vanish and the meshfree model's set the range)
    auto percentile = [](std::vector<double> v, double f) {
      std::sort(v.begin(), v.end());
      return v[std::size_t(f * double(v.size() - 1))];
    };
    lo_hi.push_back(std::min(percentile(mm_values, 0.01), percentile(pm_values, 0.01)));
    lo_hi.push_back(std::max(percentile(mm_values, 0.99), percentile(pm_values, 0.99)));
    points = mm_values.size();
  }
}

std::string Outputs::report() const {
  std::ostringstream s;
  s << "nanoplate (" << label << "): LAMMPS " << fmt(c.mm_seconds) << " s";
  for (const MeshfreeComparison& m : c.meshfree)
    s << "; " << m.run.particles << " particles, " << to_string(m.rule) << " " << fmt(m.run.seconds)
      << " s (x" << fmt(c.mm_seconds / m.run.seconds) << "), l2 error " << fmt(m.l2_error[intact]);
  s << "\n  l2 error (" << rule_names.front() << ") ~ N^" << fmt(rate) << " at step " << intact
    << "; MM "
    << (intact + 1 == steps
            ? "intact to the last step"
            : "crack advances at step " + std::to_string(intact + 1) + " (" +
                  std::to_string(c.mm_broken_bonds[intact + 1]) + " bonds past the cutoff)")
    << "\nwrote " << os.dir << "/energy.csv, l2_error.csv, convergence.csv, "
    << "stress_yy_step*.csv, nanoplate.json, fig9_energy, fig10_l2_error, "
    << "fig11_stress_yy*; " << numbers << "\n";
  return s.str();
}

} // namespace nanoplate_study

using namespace nanoplate_study;

NanoplateStudy run_nanoplate_study(const NanoplateStudyOptions& options) {
  Outputs out;
  out.os = options;
  out.prepare();
  const NanoplateSettings& p = out.p;
  out.c = compare_nanoplate(p, out.o);
  const NanoplateComparison& c = out.c;
  std::filesystem::create_directories(options.dir);
  out.steps = c.mm.frames.size();
  out.paper_size = p.atoms_x == 270 && p.atoms_y == 322;
  out.label = out.paper_size
                  ? "paper-size plate, " + std::to_string(c.plate.x.size()) + " atoms"
                  : "quick plate " + std::to_string(p.atoms_x) + " x " + std::to_string(p.atoms_y) +
                        " = " + std::to_string(c.plate.x.size()) + " atoms, not the paper's size";
  // the last step before MM's crack advances (a bond of the unloaded plate passes the cutoff)
  out.intact = c.last_intact;
  for (CrackRule r : out.o.rules)
    out.rule_names.push_back(to_string(r));
  out.write_tables();
  out.draw_figures();
  out.write_nanoplate_json();
  out.write_paper_numbers();
  return NanoplateStudy{out.report()};
}

} // namespace mfstab
