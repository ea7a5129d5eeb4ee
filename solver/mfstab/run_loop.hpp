// The integration loop of a run, one method per step of the algorithm:
//   start or resume     fresh: initial accelerations, energy reference E0, first record and output;
//                       from output_dir/checkpoint.bin: state, accumulators, series, bit for bit;
//   per step            stop request -> checkpoint and return `interrupted`; advance one leapfrog
//                       step; a non-finite state or a degenerate discretisation is a fault: roll
//                       back to the last good state, write it, checkpoint and return `fault`;
//                       accumulate the external work; record; output and checkpoint on schedule;
//   summarise           status, energy balance, the observer's measurement and timings into the
//                       LoopResult (run_scene writes summary.json from it), the observer's files.
// Energy balance: E_kin + E_stored - W_ext = E0 with W_ext the trapezoidal integral of
// (f_ext + R) . v dt; its largest deviation is reported against the largest energy term.
#pragma once

#include "mfstab/leapfrog.hpp"
#include "mfstab/loop_scene.hpp"
#include "mfstab/observers.hpp"
#include "mfstab/run_output.hpp"
#include "mfstab/scene_settings.hpp"
#include "mfstab/scene_setup.hpp"

#include <string>

namespace mfstab {

template <int dim>
class RunLoop {
public:
  /// dir exists; fingerprint identifies the scene and settings a checkpoint must belong to.
  RunLoop(SceneSetup<dim>& setup, const RunSettings& settings, std::string dir,
          std::string fingerprint, const RunOptions& options);
  /// Integrates to the end time (or the observer's end) and fills `result`.
  void run(LoopResult& result);

private:
  SceneSetup<dim>& setup_;
  ParticleSystem<dim>& sys_;
  Observer<dim>& obs_;
  const RunSettings& settings_;
  const RunOptions& options_;
  const std::string dir_, fingerprint_, checkpoint_path_;
  const Leapfrog integrator_;
  double step_dt_; // the step being taken: setup.dt, or its adaptive value
  LeapfrogState s_;
  double work_ = 0.0, power_prev_ = 0.0, energy0_ = 0.0, max_energy_error_ = 0.0,
         energy_scale_ = 0.0;
  std::string csv_;
  FrameSeries particle_series_, stress_series_;
  long frame_ = 0;

  double kinetic() const;
  void start();
  void resume();
  void save_checkpoint() const;
  void write_output();
  std::string advance(); // one step; a fault description, or empty
  void accumulate_work();
  void summarise(LoopResult& result, long steps, double wall, double t_step, double t_out) const;
};

} // namespace mfstab
