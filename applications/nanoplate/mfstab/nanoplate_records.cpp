#include "mfstab/io/atomic_file.hpp"
#include "mfstab/nanoplate_plots.hpp"
#include "mfstab/nanoplate_study_parts.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mfstab::nanoplate_study {

void Outputs::draw_figures() const {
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
         int(k % os.particles.size()), m.rule != o.rules.front()});
  }
  figures::plot_nanoplate_energy(os.dir + "/energy.csv", curves,
                                 "Figure 9: strain energy, " + label, os.dir + "/fig9_energy");
  // fig10_points.csv: particles, then one l2 column per rule (the particle counts are shared)
  write_file_atomically(os.dir + "/fig10_points.csv", [&] {
    std::ostringstream f;
    f << "particles";
    for (const std::string& r : rule_names)
      f << ",l2_error_" << r;
    f << "\n";
    const std::size_t n = os.particles.size();
    for (std::size_t k = 0; k < n; ++k) {
      f << c.meshfree[k].run.particles;
      for (std::size_t r = 0; r < rule_names.size(); ++r)
        f << "," << fmt(c.meshfree[r * n + k].l2_error[intact]);
      f << "\n";
    }
    return f.str();
  }());
  figures::plot_nanoplate_convergence(os.dir + "/fig10_points.csv", rule_names, C, rate,
                                      "Figure 10: l2 error at strain " +
                                          fmt(c.mm.frames[intact].top_displacement / p.height()) +
                                          ", " + label,
                                      os.dir + "/fig10_l2_error");
  const double ps = std::max(0.15, 70.0 / std::sqrt(double(points)));
  for (std::size_t t = 0; t < c.stress_steps.size(); ++t) {
    const std::size_t k = c.stress_steps[t];
    const bool last = k + 1 == c.mm.frames.size();
    figures::plot_nanoplate_stress(
        stress_csv[t], lo_hi[2 * t], lo_hi[2 * t + 1], ps,
        "MM: virial over " + fmt(o.stress_radius) + " a discs",
        "meshfree, " + std::to_string(os.stress_particles * os.stress_particles) + " particles, " +
            to_string(o.rules.front()),
        "Figure 11: sigma_{yy} (epsilon/sigma^2) at strain " +
            fmt(c.mm.frames[k].top_displacement / p.height()) +
            (k == intact ? (last ? "" : " (last step before MM's crack advances)")
                         : " (MM's crack has run)") +
            "\\n" + label,
        os.dir + (k == intact && !last ? "/fig11_stress_yy_intact" : "/fig11_stress_yy"));
  }
}

void Outputs::write_nanoplate_json() const {
  nlohmann::json j = os.provenance;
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
  write_file_atomically(os.dir + "/nanoplate.json", j.dump(2) + "\n");
}

void Outputs::write_paper_numbers() const {
  // this run's rows (by label) replaced, the others kept; the paper's
  // numbers stand beside ours for the paper-size plate only
  nlohmann::json table = this->table;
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
    rows.push_back(
        {{"quantity", q + tag}, {"unit", unit}, {"paper", paper}, {"ours", ours}, {"note", note}});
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
          p400 && paper_size ? nlohmann::json(240) : nlohmann::json(), c.mm_seconds / m.run.seconds,
          "issue 12 target: >= 240");
    }
    row("l2 displacement error (eq. 20), " + n, "1", nlohmann::json(), m.l2_error[intact],
        "at strain " + fmt(c.mm.frames[intact].top_displacement / p.height()) +
            (p900 ? "; issue 12 target: < 0.05" : ""));
    double worst = 0.0;
    for (std::size_t k = 1; k <= intact; ++k)
      worst = std::max(
          worst,
          std::abs((m.run.steps[k].energy - m.run.steps[0].energy) / c.mm_strain_energy[k] - 1.0));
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
}

} // namespace mfstab::nanoplate_study
