// mfstab nanoplate: the meshfree Cauchy-Born nanoplate against molecular mechanics on LAMMPS, side
// by side in one run (paper section 4.2, Figures 9-11; nanoplate_comparison.hpp). Reads the scene
// (solver/scenes/nanoplate.toml: material constants, discretisation, plate, loading), runs LAMMPS
// on the atomic plate and the meshfree models for each --particles count, and writes into
// --output-dir: energy.csv, l2_error.csv, convergence.csv, stress_yy_step<k>.csv, nanoplate.json,
// the figures fig9_energy, fig10_l2_error, fig11_stress_yy (the last step) and, when MM's crack
// has advanced before it, fig11_stress_yy_intact (the last step before) (.png, .svg, .gp), rows into
// --paper-numbers (the rows of other runs are kept; this run's label replaces its own rows).
//
//   mfstab nanoplate --nx 90 --ny 108 --output-dir figures/nanoplate/quick   (a minute)
//   mfstab nanoplate --output-dir figures/nanoplate                          (the paper's plate)
#include "command.hpp"
#include "output.hpp"
#include "shipped_files.hpp"

#include "mfstab/io/atomic_file.hpp"
#include "mfstab/nanoplate_comparison.hpp"
#include "nanoplate_plots.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace mfstab::cli {

namespace {

// Least squares of log e = log C + rate log N over the points with e > 0.
std::pair<double, double> power_fit(const std::vector<double>& N, const std::vector<double>& e) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t i = 0; i < N.size(); ++i) {
    if (!(e[i] > 0.0)) continue;
    const double x = std::log(N[i]), y = std::log(e[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++n;
  }
  if (n < 2) return {std::nan(""), std::nan("")};
  const double rate = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return {std::exp((sy - rate * sx) / n), rate};
}

class NanoplateCommand : public Command {
public:
  NanoplateCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("nanoplate",
                                   "the meshfree Cauchy-Born nanoplate against molecular "
                                   "mechanics on LAMMPS, side by side (paper Figures 9-11)"),
                inv) {
    app_->add_option("--scene", scene_, "the nanoplate scene")->capture_default_str();
    app_->add_option("--set", sets_, "override a scene key: section.key=value (repeatable)");
    app_->add_option("--nx", nx_, "atoms per row (0: the scene's plate.atoms_x)");
    app_->add_option("--ny", ny_, "rows of atoms (0: the scene's plate.atoms_y)");
    app_->add_option("--steps", steps_, "load steps (0: the scene's loading.steps)");
    app_->add_option("--particles", particles_, "meshfree particles per side, comma separated")
        ->delimiter(',')
        ->capture_default_str();
    app_->add_option("--crack-rules", rules_,
                     "the meshfree models' crack rules, comma separated: visibility, diffraction "
                     "(default: the scene's plate.crack_rule, then the other one); the first "
                     "gives Figure 10's fit and Figure 11")
        ->delimiter(',');
    app_->add_option("--stress-particles", stress_particles_,
                     "the meshfree model (particles per side) of Figure 11")
        ->capture_default_str();
    app_->add_option("--stress-radius", stress_radius_,
                     "MM stress: average the virials over this radius (lattice spacings)")
        ->capture_default_str();
    app_->add_option("--ftol", ftol_, "LAMMPS minimize force tolerance (epsilon/sigma)")
        ->capture_default_str();
    app_->add_option("--lmp", lmp_, "LAMMPS executable")->capture_default_str();
    app_->add_option("--work-dir", work_, "folder for LAMMPS' files")->capture_default_str();
    app_->add_option("--output-dir", dir_, "folder for the CSVs, JSON and figures")
        ->capture_default_str();
    app_->add_option(
        "--paper-numbers", paper_numbers_,
        "the paper_numbers.json to add rows to (default <output-dir>/paper_numbers.json)");
  }

  int run() override {
    if (scene_ == "solver/scenes/nanoplate.toml") scene_ = shipped_path(scene_, "--scene FILE");
    Scene scene = Scene::from_file(scene_);
    for (const std::string& a : sets_)
      scene.set(a);
    if (nx_ < 0 || ny_ < 0 || steps_ < 0)
      throw InvalidInput("--nx, --ny, --steps: must be >= 0 (0: the scene's value)");
    if (nx_ > 0) scene.set("plate.atoms_x=" + std::to_string(nx_));
    if (ny_ > 0) scene.set("plate.atoms_y=" + std::to_string(ny_));
    if (steps_ > 0) scene.set("loading.steps=" + std::to_string(steps_));
    const std::string kind = scene.text("scene.kind", "nanoplate");
    if (kind != "nanoplate" || scene.integer("scene.dimension", 2, 1, 3) != 2)
      throw InvalidInput("--scene '" + scene_ + "': scene.kind = '" + kind +
                         "', allowed a 2D nanoplate scene");
    const NanoplateSettings p = read_nanoplate_settings(scene);
    scene.reject_unused();
    NanoplateComparisonOptions o;
    o.particles = particles_;
    if (rules_.empty()) {
      o.rules = {p.crack_rule, p.crack_rule == CrackRule::visibility ? CrackRule::diffraction
                                                                     : CrackRule::visibility};
    } else {
      for (const std::string& r : rules_) {
        try {
          o.rules.push_back(crack_rule_from_string(r));
        } catch (const InvalidInput&) {
          throw InvalidInput("--crack-rules '" + r + "': allowed are visibility, diffraction");
        }
        if (std::count(o.rules.begin(), o.rules.end(), o.rules.back()) > 1)
          throw InvalidInput("--crack-rules lists '" + r + "' twice");
      }
    }
    o.lmp = lmp_, o.work_dir = work_, o.force_tolerance = ftol_;
    o.stress_radius = stress_radius_, o.stress_particles = stress_particles_;
    if (std::find(particles_.begin(), particles_.end(), stress_particles_) == particles_.end())
      throw InvalidInput("--stress-particles = " + std::to_string(stress_particles_) +
                         ": must be one of --particles");
    o.validate();
    // a model's name in the CSV columns and figures: pm<N>_<rule>
    auto column = [](const MeshfreeComparison& m) {
      return "pm" + std::to_string(m.run.particles) + "_" + to_string(m.rule);
    };
    const std::string numbers =
        paper_numbers_.empty() ? dir_ + "/paper_numbers.json" : paper_numbers_;
    nlohmann::json table;
    if (std::filesystem::exists(numbers)) {
      std::ifstream in(numbers);
      try {
        table = nlohmann::json::parse(in);
      } catch (const std::exception& e) {
        throw InvalidInput("--paper-numbers '" + numbers + "': not JSON (" + e.what() + ")");
      }
    }

    const NanoplateComparison c = compare_nanoplate(p, o);
    std::filesystem::create_directories(dir_);
    const std::size_t steps = c.mm.frames.size();
    const bool paper_size = p.atoms_x == 270 && p.atoms_y == 322;
    const std::string label =
        paper_size
            ? "paper-size plate, " + std::to_string(c.plate.x.size()) + " atoms"
            : "quick plate " + std::to_string(p.atoms_x) + " x " + std::to_string(p.atoms_y) +
                  " = " + std::to_string(c.plate.x.size()) + " atoms, not the paper's size";
    // the last step before MM's crack advances (a bond of the unloaded plate passes the cutoff)
    const std::size_t intact = c.last_intact;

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
    write_file_atomically(dir_ + "/energy.csv", e.str());
    write_file_atomically(dir_ + "/l2_error.csv", l2.str());

    // convergence.csv at the last intact step; the fit is the first rule's
    std::vector<double> N, err;
    std::ostringstream cv;
    cv << "crack_rule,particles,l2_error_step_" << intact
       << ",l2_error_last_step,stress_points,seconds\n";
    for (const MeshfreeComparison& m : c.meshfree) {
      if (m.rule == o.rules.front())
        N.push_back(m.run.particles), err.push_back(m.l2_error[intact]);
      cv << to_string(m.rule) << "," << m.run.particles << "," << fmt(m.l2_error[intact]) << ","
         << fmt(m.l2_error.back()) << "," << m.run.stress_points << "," << fmt(m.run.seconds)
         << "\n";
    }
    write_file_atomically(dir_ + "/convergence.csv", cv.str());
    const auto [C, rate] = power_fit(N, err);

    // stress_yy_step<k>.csv: the atoms of every s-th even row and s-th column (at most ~3,000
    // points), at each stress step
    const MeshfreeComparison* ms = nullptr;
    for (const MeshfreeComparison& m : c.meshfree)
      if (!m.stress_at_atoms.empty()) ms = &m;
    int stride = 1;
    while (double(p.atoms_x / stride) * (p.atoms_y / stride) > 3000.0)
      ++stride;
    const int row_stride = stride % 2 ? stride + 1 : stride; // even rows only: a regular grid
    std::vector<std::string> stress_csv;
    std::vector<double> lo_hi;
    std::size_t points = 0;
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
      stress_csv.push_back(dir_ + "/stress_yy_step" + std::to_string(c.stress_steps[t]) + ".csv");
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

    // figures
    // Figure 9 as the paper's: the 400- and 900-particle models (all, if neither was run); one
    // colour per particle count, the second rule dashed
    const bool paper_counts =
        std::any_of(c.meshfree.begin(), c.meshfree.end(), [](const MeshfreeComparison& m) {
          return m.run.particles == 400 || m.run.particles == 900;
        });
    std::vector<figures::EnergyCurve> curves;
    for (std::size_t k = 0; k < c.meshfree.size(); ++k) {
      const MeshfreeComparison& m = c.meshfree[k];
      if (paper_counts && m.run.particles != 400 && m.run.particles != 900) continue;
      curves.push_back(
          {int(5 + k),
           "meshfree, " + std::to_string(m.run.particles) + " particles, " + to_string(m.rule),
           int(k % particles_.size()), m.rule != o.rules.front()});
    }
    figures::plot_nanoplate_energy(dir_ + "/energy.csv", curves,
                                   "Figure 9: strain energy, " + label, dir_ + "/fig9_energy");
    // fig10_points.csv: particles, then one l2 column per rule (the particle counts are shared)
    std::vector<std::string> rule_names;
    for (CrackRule r : o.rules)
      rule_names.push_back(to_string(r));
    write_file_atomically(dir_ + "/fig10_points.csv", [&] {
      std::ostringstream f;
      f << "particles";
      for (const std::string& r : rule_names)
        f << ",l2_error_" << r;
      f << "\n";
      const std::size_t n = particles_.size();
      for (std::size_t k = 0; k < n; ++k) {
        f << c.meshfree[k].run.particles;
        for (std::size_t r = 0; r < rule_names.size(); ++r)
          f << "," << fmt(c.meshfree[r * n + k].l2_error[intact]);
        f << "\n";
      }
      return f.str();
    }());
    figures::plot_nanoplate_convergence(dir_ + "/fig10_points.csv", rule_names, C, rate,
                                        "Figure 10: l2 error at strain " +
                                            fmt(c.mm.frames[intact].top_displacement / p.height()) +
                                            ", " + label,
                                        dir_ + "/fig10_l2_error");
    const double ps = std::max(0.15, 70.0 / std::sqrt(double(points)));
    for (std::size_t t = 0; t < c.stress_steps.size(); ++t) {
      const std::size_t k = c.stress_steps[t];
      const bool last = k + 1 == c.mm.frames.size();
      figures::plot_nanoplate_stress(
          stress_csv[t], lo_hi[2 * t], lo_hi[2 * t + 1], ps,
          "MM: virial over " + fmt(o.stress_radius) + " a discs",
          "meshfree, " + std::to_string(stress_particles_ * stress_particles_) + " particles, " +
              to_string(o.rules.front()),
          "Figure 11: sigma_{yy} (epsilon/sigma^2) at strain " +
              fmt(c.mm.frames[k].top_displacement / p.height()) +
              (k == intact ? (last ? "" : " (last step before MM's crack advances)")
                           : " (MM's crack has run)") +
              "\\n" + label,
          dir_ + (k == intact && !last ? "/fig11_stress_yy_intact" : "/fig11_stress_yy"));
    }

    // nanoplate.json
    nlohmann::json j = provenance(invocation_.argc, invocation_.argv);
    j["what"] = "meshfree Cauchy-Born nanoplate against molecular mechanics (LAMMPS)";
    j["label"] = label;
    j["atoms"] = c.plate.x.size();
    j["atoms_x"] = p.atoms_x, j["atoms_y"] = p.atoms_y;
    j["width_sigma"] = p.width(), j["height_sigma"] = p.height();
    j["crack_length_sigma"] = p.crack_length();
    j["steps"] = steps - 1;
    j["lammps_seconds"] = c.mm_seconds;
    j["last_intact_step"] = intact;
    j["mm_broken_bonds"] = c.mm_broken_bonds;
    j["stress_radius_spacings"] = o.stress_radius;
    j["crack_rules"] = rule_names;
    j["diffraction_exponent"] = p.diffraction_exponent;
    j["fit"] = {{"C", C}, {"rate", rate}, {"step", intact}};
    for (const MeshfreeComparison& m : c.meshfree) {
      double worst = 0.0, worst_intact = 0.0;
      for (std::size_t k = 1; k < steps; ++k) {
        const double w = m.run.steps[k].energy - m.run.steps[0].energy;
        const double r = std::abs(w / c.mm_strain_energy[k] - 1.0);
        worst = std::max(worst, r);
        if (k <= intact) worst_intact = std::max(worst_intact, r);
      }
      int newton = 0;
      for (const NanoplateStep& s : m.run.steps)
        newton += s.newton.iterations;
      j["meshfree"].push_back({{"crack_rule", to_string(m.rule)},
                               {"particles", m.run.particles},
                               {"stress_points", m.run.stress_points},
                               {"seconds", m.run.seconds},
                               {"probe_seconds", m.probe_seconds},
                               {"speed_up", c.mm_seconds / m.run.seconds},
                               {"newton_iterations", newton},
                               {"l2_error_intact", m.l2_error[intact]},
                               {"l2_error_last", m.l2_error.back()},
                               {"max_energy_difference", worst},
                               {"max_energy_difference_intact", worst_intact}});
    }
    write_file_atomically(dir_ + "/nanoplate.json", j.dump(2) + "\n");

    // paper_numbers.json: this run's rows (by label) replaced, the others kept; the paper's
    // numbers stand beside ours for the paper-size plate only
    if (!table.is_object()) table = nlohmann::json::object();
    if (!table.contains("source"))
      table["source"] = "Xiao & Yang 2006, section 4.2 (cracked nanoplate)";
    nlohmann::json rows = nlohmann::json::array();
    const std::string tag = " [" + label + "]";
    if (table.contains("rows"))
      for (const auto& r : table["rows"])
        if (r.value("quantity", "").find(tag) == std::string::npos) rows.push_back(r);
    auto row = [&](const std::string& q, const std::string& unit, nlohmann::json paper, double ours,
                   const std::string& note) {
      rows.push_back({{"quantity", q + tag},
                      {"unit", unit},
                      {"paper", paper},
                      {"ours", ours},
                      {"note", note}});
    };
    row("molecular mechanics time, side by side", "s",
        paper_size ? nlohmann::json(2400) : nlohmann::json(), c.mm_seconds,
        "LAMMPS serial, " + std::to_string(steps - 1) +
            " load steps, in the same run as the meshfree models");
    for (const MeshfreeComparison& m : c.meshfree) {
      const bool primary = m.rule == o.rules.front();
      const std::string n = std::to_string(m.run.particles) + " particles, " + to_string(m.rule);
      const bool p400 = m.run.particles == 400, p900 = m.run.particles == 900;
      // the other rules: their 900-particle accuracy only (the table stays readable)
      if (!primary && !p900) continue;
      if (primary) {
        row("meshfree time, " + n, "s", p400 && paper_size ? nlohmann::json(10) : nlohmann::json(),
            m.run.seconds, "model construction and every Newton solve (exact tangent, CHOLMOD)");
        row("speed-up MM / meshfree, " + n, "1",
            p400 && paper_size ? nlohmann::json(240) : nlohmann::json(),
            c.mm_seconds / m.run.seconds, "issue 12 target: >= 240");
      }
      row("l2 displacement error (eq. 20), " + n, "1", nlohmann::json(), m.l2_error[intact],
          "at strain " + fmt(c.mm.frames[intact].top_displacement / p.height()) +
              (p900 ? "; issue 12 target: < 0.05" : ""));
      double worst = 0.0;
      for (std::size_t k = 1; k <= intact; ++k)
        worst = std::max(worst, std::abs((m.run.steps[k].energy - m.run.steps[0].energy) /
                                             c.mm_strain_energy[k] -
                                         1.0));
      row("max relative strain-energy difference to MM, " + n, "1", nlohmann::json(), worst,
          "over steps 1-" + std::to_string(intact) + (p900 ? "; issue 12 target: < 0.03" : ""));
    }
    row("l2 error rate in N (Figure 10 fit), " + rule_names.front(), "1", nlohmann::json(), rate,
        "least squares of log error on log N at strain " +
            fmt(c.mm.frames[intact].top_displacement / p.height()));
    if (intact + 1 < steps)
      row("strain at which MM's crack advances (a bond passes the cutoff)", "1", nlohmann::json(),
          c.mm.frames[intact + 1].top_displacement / p.height(),
          "nearest-neighbour LJ cut at the cutoff (unshifted); the paper reports no fracture up "
          "to 2 %; the comparison ends at the step before");
    table["rows"] = rows;
    write_file_atomically(numbers, table.dump(2) + "\n");

    std::cout << "nanoplate (" << label << "): LAMMPS " << fmt(c.mm_seconds) << " s";
    for (const MeshfreeComparison& m : c.meshfree)
      std::cout << "; " << m.run.particles << " particles, " << to_string(m.rule) << " "
                << fmt(m.run.seconds) << " s (x" << fmt(c.mm_seconds / m.run.seconds)
                << "), l2 error " << fmt(m.l2_error[intact]);
    std::cout << "\n  l2 error (" << rule_names.front() << ") ~ N^" << fmt(rate) << " at step "
              << intact << "; MM "
              << (intact + 1 == steps ? "intact to the last step"
                                      : "crack advances at step " + std::to_string(intact + 1) +
                                            " (" + std::to_string(c.mm_broken_bonds[intact + 1]) +
                                            " bonds past the cutoff)")
              << "\nwrote " << dir_ << "/energy.csv, l2_error.csv, convergence.csv, "
              << "stress_yy_step*.csv, nanoplate.json, fig9_energy, fig10_l2_error, "
              << "fig11_stress_yy*; " << numbers << "\n";
    return 0;
  }

private:
  std::string scene_ = "solver/scenes/nanoplate.toml";
  std::vector<std::string> sets_, rules_;
  int nx_ = 0, ny_ = 0, steps_ = 0, stress_particles_ = 30;
  std::vector<int> particles_ = {20, 30, 40, 60};
  double stress_radius_ = 2.0, ftol_ = 1e-6;
  std::string lmp_ = "/usr/bin/lmp", work_ = "build/nanoplate", dir_ = "figures/nanoplate",
              paper_numbers_;
};

} // namespace

std::unique_ptr<Command> add_nanoplate_command(CLI::App& app, Invocation inv) {
  return std::make_unique<NanoplateCommand>(app, inv);
}

} // namespace mfstab::cli
