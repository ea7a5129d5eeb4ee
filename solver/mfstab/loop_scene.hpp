// The scene kinds the run loop integrates (run_loop.hpp): periodic_patch, bar, plate, taylor_bar.
// A LoopScene holds what its kind read (the run settings, a builder of its set-up) and runs the
// loop; its typed result is a LoopResult: how far the run went, its energy balance, its timings
// and what the scene's observer measured.
#pragma once

#include "mfstab/scene_kind.hpp"
#include "mfstab/scene_setup.hpp"

#include <functional>
#include <memory>
#include <optional>

namespace mfstab {

/// What a run of the loop returns.
struct LoopResult : SceneResult {
  long steps = 0;          // at the end of the run
  double final_time = 0.0; // s
  // E_kin + E_stored - W_ext - E0 over the run (J)
  double energy0 = 0.0, energy_scale = 0.0, max_energy_error = 0.0;
  // this session (a resumed run counts from its resumption)
  double wall = 0.0, integration = 0.0, output = 0.0, particle_steps_per_s = 0.0; // s, 1/s
  long session_steps = 0;
  nlohmann::json measured = nlohmann::json::object(); // the observer's summary
  std::string measured_report;                        // the observer's line, or ""
  std::optional<PerturbationGrowth> growth;           // a periodic patch's fit

  void write_summary(nlohmann::json& summary) const override;
  /// "run: ... steps to t = ...", the lines of the measurement, the energy balance, the folder.
  std::string report(const std::string& dir) const override;

protected:
  /// The lines between the run's and the energy balance's.
  virtual std::string detail_lines() const { return measured_report; }
};

template <int dim>
class LoopScene : public PreparedScene {
public:
  /// The scene's set-up (system, observer, initial state, dt, end time); records its set-up in
  /// info (time step, model size).
  using Build = std::function<SceneSetup<dim>(nlohmann::json& info)>;
  /// The scene's particle system alone at its homogeneous state (no time step, no perturbation):
  /// for the preflight and the modes; empty for a kind that offers neither.
  using BuildSystem = std::function<std::unique_ptr<ParticleSystem<dim>>()>;

  LoopScene(RunSettings run, Build build, BuildSystem system = {}, DiscretisationSpec spec = {},
            Material material = PaperHyperelastic{});
  std::string output_dir() const override { return run_.output; }
  void describe(nlohmann::json& info) override;
  std::unique_ptr<SceneResult> run(const RunTarget& target, const RunOptions& options,
                                   nlohmann::json& info) override;
  SceneStates initial_states() override;
  SceneBody2D modes_body() override;

protected:
  /// The result the loop fills (a kind may extend LoopResult).
  virtual std::unique_ptr<LoopResult> new_result() const { return std::make_unique<LoopResult>(); }
  /// After the loop: what the kind adds to its result (the patch's twin check).
  virtual void after_run(LoopResult&) const {}

private:
  RunSettings run_;
  Build build_;
  BuildSystem system_;
  DiscretisationSpec spec_;
  Material material_;
};

} // namespace mfstab
