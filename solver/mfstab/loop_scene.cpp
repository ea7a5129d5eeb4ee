#include "mfstab/loop_scene.hpp"

#include "mfstab/run_loop.hpp"

namespace mfstab {

void LoopResult::write_summary(nlohmann::json& s) const {
  s["status"] = status == RunResult::Status::interrupted ? "interrupted"
                : status == RunResult::Status::fault     ? "fault"
                                                         : "finished";
  s["steps"] = steps;
  s["final_time_s"] = final_time;
  if (status == RunResult::Status::interrupted) return; // resumed later, summarised then
  if (status == RunResult::Status::fault) s["fault"] = message;
  s["energy"] = {
      {"initial_J", energy0},
      {"largest_term_J", energy_scale},
      {"max_abs_balance_error_J", max_energy_error},
      {"relative_balance_error", energy_scale > 0.0 ? max_energy_error / energy_scale : 0.0}};
  for (auto it = measured.begin(); it != measured.end(); ++it)
    s[it.key()] = it.value();
  s["timing"] = {{"wall_s_this_session", wall},
                 {"integration_s", integration},
                 {"output_s", output},
                 {"steps_this_session", session_steps},
                 {"particle_steps_per_s", particle_steps_per_s}};
}

std::string LoopResult::report(const std::string& dir) const {
  return "run: " + std::to_string(steps) + " steps to t = " + fmt(final_time) + " s; " +
         fmt(particle_steps_per_s) + " particle-steps/s; wall " + fmt(wall) + " s (integration " +
         fmt(integration) + " s, output " + fmt(output) + " s)\n" + detail_lines() +
         "energy balance: max |E - E0| / largest energy term = " +
         fmt(energy_scale > 0.0 ? max_energy_error / energy_scale : 0.0) + "\nwrote " + dir +
         "/summary.json\n";
}

template <int dim>
LoopScene<dim>::LoopScene(RunSettings run, Build build, BuildSystem system, DiscretisationSpec spec,
                          Material material)
    : run_(std::move(run)), build_(std::move(build)), system_(std::move(system)),
      spec_(std::move(spec)), material_(std::move(material)) {}

template <int dim>
void LoopScene<dim>::describe(nlohmann::json& info) {
  const SceneSetup<dim> setup = build_(info);
  info["time_step"]["end_time_s"] = setup.end_time;
}

template <int dim>
std::unique_ptr<SceneResult> LoopScene<dim>::run(const RunTarget& target, const RunOptions& options,
                                                 nlohmann::json& info) {
  SceneSetup<dim> setup = build_(info);
  info["time_step"]["end_time_s"] = setup.end_time;
  setup.system->set_threads(int(run_.threads)); // the force assembly of every step
  info["threads"] = setup.system->threads();
  target.prepare();
  std::unique_ptr<LoopResult> result = new_result();
  RunLoop<dim>(setup, run_, target.dir, target.fingerprint, options).run(*result);
  after_run(*result);
  return result;
}

template <int dim>
SceneStates LoopScene<dim>::initial_states() {
  if (!system_) return PreparedScene::initial_states();
  const std::unique_ptr<ParticleSystem<dim>> sys = system_();
  SceneStates out;
  out.dim = dim;
  out.spec = spec_;
  out.material = material_;
  const Eigen::VectorXd x = sys->homogeneous_positions();
  Eigen::VectorXd a(x.size());
  sys->acceleration(0.0, x, a); // fills the quadrature points' F
  const auto& qps = sys->force().model().quadrature;
  for (std::size_t q = 0; q < qps.size(); ++q) {
    out.F.push_back(embed_in_3d<dim, double>(sys->quadrature_F()[q]));
    out.volume.push_back(qps[q].volume);
  }
  return out;
}

template <int dim>
SceneBody2D LoopScene<dim>::modes_body() {
  if constexpr (dim != 2) {
    return PreparedScene::modes_body();
  } else {
    if (!system_) return PreparedScene::modes_body();
    SceneBody2D b;
    b.system = system_();
    b.configuration = b.system->configuration(b.system->homogeneous_positions()); // unperturbed
    b.fixed = b.system->prescribed();
    b.density = spec_.density;
    return b;
  }
}

template class LoopScene<1>;
template class LoopScene<2>;
template class LoopScene<3>;

} // namespace mfstab
