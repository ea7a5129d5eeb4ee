#include "mfstab/nanoplate_kind.hpp"

#include "mfstab/io/atomic_file.hpp"

#include <algorithm>
#include <sstream>

namespace mfstab {

void NanoplateSceneResult::write_summary(nlohmann::json& summary) const {
  nlohmann::json j;
  j["particles"] = particles;
  j["stress_points"] = stress_points;
  j["width_sigma"] = width, j["height_sigma"] = height;
  j["crack_length_sigma"] = crack_length;
  j["crack_rule"] = to_string(crack_rule);
  if (crack_rule == CrackRule::diffraction) j["diffraction_exponent"] = diffraction_exponent;
  j["seconds"] = seconds;
  j["unloaded_energy_epsilon"] = unloaded_energy;
  j["final_strain_energy_epsilon"] = final_strain_energy;
  j["newton_converged_every_step"] = newton_converged_every_step;
  j["output_dir"] = output_dir;
  summary["result"] = j;
}

std::string NanoplateSceneResult::report(const std::string& dir) const {
  return "nanoplate: " + std::to_string(particles) + " particles, " +
         std::to_string(stress_points) + " stress points, quasi-static in " + fmt(seconds) +
         " s; final strain energy " + fmt(final_strain_energy) + " epsilon" +
         (newton_converged_every_step ? "" : " (Newton did NOT converge)") + "\nwrote " + dir +
         "/energy.csv, summary.json\n";
}

NanoplateSceneResult run_nanoplate_scene(const NanoplateSettings& p,
                                         const std::string& output_dir) {
  const NanoplateModel m = build_nanoplate(p, p.particles);
  const NanoplateRun r = run_nanoplate(m, p, load_path(p));
  std::ostringstream csv;
  csv << "step,top_displacement_sigma,strain,strain_energy_epsilon,newton_iterations,"
         "final_residual\n";
  for (std::size_t k = 0; k < r.steps.size(); ++k) {
    const NanoplateStep& s = r.steps[k];
    csv << k << "," << fmt(s.top_displacement) << "," << fmt(s.top_displacement / p.height()) << ","
        << fmt(s.energy - r.steps.front().energy) << "," << s.newton.iterations << ","
        << fmt(s.newton.residuals.empty() ? 0.0 : s.newton.residuals.back()) << "\n";
  }
  write_file_atomically(output_dir + "/energy.csv", csv.str());
  NanoplateSceneResult out;
  out.particles = r.particles;
  out.stress_points = r.stress_points;
  out.width = p.width(), out.height = p.height(), out.crack_length = p.crack_length();
  out.crack_rule = p.crack_rule;
  out.diffraction_exponent = p.diffraction_exponent;
  out.seconds = r.seconds;
  out.unloaded_energy = r.steps.front().energy;
  out.final_strain_energy = r.steps.back().energy - r.steps.front().energy;
  for (const NanoplateStep& s : r.steps)
    out.newton_converged_every_step =
        out.newton_converged_every_step && (s.newton.converged || s.newton.residuals.size() <= 1);
  out.output_dir = output_dir;
  return out;
}

namespace {

class NanoplateScene final : public PreparedScene {
public:
  explicit NanoplateScene(NanoplateSettings p) : p_(std::move(p)) {}
  std::string output_dir() const override { return p_.output; }
  void describe(nlohmann::json&) override {} // quasi-static: no time step to choose
  std::unique_ptr<SceneResult> run(const RunTarget& target, const RunOptions&,
                                   nlohmann::json&) override {
    target.prepare();
    return std::make_unique<NanoplateSceneResult>(run_nanoplate_scene(p_, target.dir));
  }
  // the cracked Cauchy-Born plate at the end of its load path, in equilibrium (Newton on the
  // exact tangent), its bottom and top rows held; mass one atom per lattice area V0 (reduced
  // units: the modes' omega in 1/tau)
  SceneBody2D modes_body() override {
    NanoplateModel m = build_nanoplate(p_, p_.particles);
    const NanoplateRun run = run_nanoplate(m, p_, load_path(p_));
    SceneBody2D b;
    b.force = std::make_unique<InternalForce<2>>(std::move(*m.force));
    b.configuration.x = run.steps.back().x;
    b.fixed = m.fixed;
    b.density = 1.0 / p_.material.reference_volume();
    b.kernel = p_.kernel;
    b.loaded_strain = p_.strain;
    b.omega2_unit = "1/tau^2";
    return b;
  }

private:
  NanoplateSettings p_;
};

} // namespace

SceneKind nanoplate_kind() {
  SceneKind k;
  k.name = "nanoplate";
  k.dimensions = {2};
  k.files = {"energy.csv"};
  k.modes = true;
  k.read = [](Scene& s, int, const RunSettings&) -> std::unique_ptr<PreparedScene> {
    return std::make_unique<NanoplateScene>(read_nanoplate_settings(s));
  };
  return k;
}

} // namespace mfstab
