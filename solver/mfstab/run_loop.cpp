#include "mfstab/run_loop.hpp"

#include "mfstab/io/atomic_file.hpp"
#include "mfstab/timing.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace mfstab {

template <int dim>
RunLoop<dim>::RunLoop(SceneSetup<dim>& setup, const RunSettings& settings, std::string dir,
                      std::string fingerprint, const RunOptions& options)
    : setup_(setup), sys_(*setup.system), obs_(*setup.observer), settings_(settings),
      options_(options), dir_(std::move(dir)), fingerprint_(std::move(fingerprint)),
      checkpoint_path_(dir_ + "/checkpoint.bin"), integrator_(setup.dt), step_dt_(setup.dt),
      s_(setup.initial), csv_("step,time_s,kinetic_J,stored_J,external_work_J,energy_balance_J" +
                              obs_.csv_header() + "\n") {}

template <int dim>
double RunLoop<dim>::kinetic() const {
  return 0.5 * s_.v.cwiseProduct(sys_.mass()).dot(s_.v);
}

template <int dim>
void RunLoop<dim>::start() {
  integrator_.start(sys_, s_);
  sys_.accept_step();
  power_prev_ = sys_.external_power(s_.v);
  energy0_ = kinetic() + sys_.stored_energy();
  obs_.record(s_, sys_);
  write_output();
}

template <int dim>
void RunLoop<dim>::resume() {
  const Checkpoint c = load_checkpoint(checkpoint_path_);
  if (c.fingerprint != fingerprint_)
    throw InvalidInput("checkpoint '" + checkpoint_path_ +
                       "' belongs to a different scene or settings; remove it "
                       "or choose another output folder");
  if (c.x.size() != s_.x.size() || c.v.size() != s_.x.size() || c.a.size() != s_.x.size() ||
      c.scalars.size() < 6 || c.texts.size() < 3)
    throw InvalidInput("checkpoint '" + checkpoint_path_ + "' holds " + std::to_string(c.x.size()) +
                       " coordinates, " + std::to_string(c.scalars.size()) + " scalars and " +
                       std::to_string(c.texts.size()) + " texts; this scene expects " +
                       std::to_string(s_.x.size()) + ", 6 and 3");
  s_.step = c.step, s_.t = c.t, s_.x = c.x, s_.v = c.v, s_.a = c.a;
  work_ = c.scalars.at(0), power_prev_ = c.scalars.at(1), energy0_ = c.scalars.at(2);
  max_energy_error_ = c.scalars.at(3), frame_ = static_cast<long>(c.scalars.at(4));
  energy_scale_ = c.scalars.at(5);
  csv_ = c.texts.at(0);
  particle_series_ = split_series(c.texts.at(1));
  stress_series_ = split_series(c.texts.at(2));
  obs_.load(c);
  sys_.set_committed_history(c.history);
  Eigen::VectorXd a_check;
  sys_.acceleration(s_.t, s_.x, a_check); // refresh the system's fields at x; a is kept as saved
  if (options_.log)
    options_.log("resumed from " + checkpoint_path_ + " at step " + std::to_string(s_.step));
}

template <int dim>
void RunLoop<dim>::save_checkpoint() const {
  Checkpoint c;
  c.fingerprint = fingerprint_;
  c.step = s_.step, c.t = s_.t, c.dt = setup_.dt, c.x = s_.x, c.v = s_.v, c.a = s_.a;
  c.scalars = {work_, power_prev_, energy0_, max_energy_error_, double(frame_), energy_scale_};
  c.texts = {csv_, join_series(particle_series_), join_series(stress_series_)};
  c.history = sys_.committed_history();
  obs_.save(c);
  mfstab::save_checkpoint(checkpoint_path_, c);
}

template <int dim>
void RunLoop<dim>::write_output() {
  const double E = kinetic() + sys_.stored_energy() - work_;
  max_energy_error_ = std::max(max_energy_error_, std::abs(E - energy0_));
  energy_scale_ =
      std::max({energy_scale_, kinetic(), std::abs(sys_.stored_energy()), std::abs(work_)});
  csv_ += std::to_string(s_.step) + "," + fmt(s_.t) + "," + fmt(kinetic()) + "," +
          fmt(sys_.stored_energy()) + "," + fmt(work_) + "," + fmt(E - energy0_) +
          obs_.csv_row(s_, sys_) + "\n";
  write_file_atomically(dir_ + "/time_series.csv", csv_);
  if (settings_.vtk)
    write_vtk_frame<dim>(dir_, frame_, s_, sys_, particle_series_, stress_series_,
                         settings_.vtk_binary);
  if (options_.frame_hook) {
    const auto& qps = sys_.force().model().quadrature;
    std::vector<Mat3> F;
    std::vector<double> volume;
    F.reserve(qps.size());
    for (std::size_t q = 0; q < qps.size(); ++q) {
      F.push_back(embed_in_3d<dim, double>(sys_.quadrature_F()[q]));
      volume.push_back(qps[q].volume);
    }
    options_.frame_hook(frame_, s_.t, F, volume);
  }
  ++frame_;
}

template <int dim>
std::string RunLoop<dim>::advance() {
  try {
    if (settings_.adaptive_dt)
      integrator_.advance(sys_, s_, step_dt_);
    else
      integrator_.advance(sys_, s_);
    if (!s_.x.allFinite() || !s_.a.allFinite()) {
      Eigen::Index bad = 0;
      for (; bad < s_.a.size(); ++bad)
        if (!std::isfinite(s_.a(bad)) || !std::isfinite(s_.x(bad))) break;
      return "non-finite position or acceleration at particle " + std::to_string(bad / dim);
    }
  } catch (const DegenerateDiscretisation& e) {
    return e.what();
  }
  return "";
}

template <int dim>
void RunLoop<dim>::accumulate_work() {
  const double power = sys_.external_power(s_.v);
  work_ += 0.5 * step_dt_ * (power + power_prev_); // trapezoidal rule
  power_prev_ = power;
}

template <int dim>
void RunLoop<dim>::run(LoopResult& result) {
  if (options_.resume && std::filesystem::exists(checkpoint_path_))
    resume();
  else
    start();

  const auto t_start = Clock::now();
  double t_step = 0.0, t_out = 0.0;
  const long steps_at_start = s_.step;
  // in double first: a long end time over a short step must not overflow the cast
  const long last_step =
      settings_.adaptive_dt
          ? settings_.max_steps
          : static_cast<long>(std::min<double>(double(settings_.max_steps),
                                               std::ceil(setup_.end_time / setup_.dt - 1e-9)));
  // an adaptive step ends at the end time exactly
  auto at_end = [&] {
    return s_.step >= last_step || (settings_.adaptive_dt && s_.t >= setup_.end_time);
  };
  LeapfrogState good = s_;
  while (!at_end() && !obs_.done(s_)) {
    if (settings_.adaptive_dt) // from the F_q of the last evaluation, at x_n
      step_dt_ =
          std::min(setup_.dt * std::min(1.0, sys_.smallest_stretch()), setup_.end_time - s_.t);
    if (options_.stop && options_.stop->load()) {
      save_checkpoint();
      result.status = RunResult::Status::interrupted;
      result.message = "interrupted at step " + std::to_string(s_.step) + ", t = " + num(s_.t) +
                       " s; checkpoint written to " + checkpoint_path_ + ": run again to resume";
      result.steps = s_.step;
      result.final_time = s_.t;
      return;
    }
    const auto t0 = Clock::now();
    good.step = s_.step, good.t = s_.t, good.x = s_.x, good.v = s_.v, good.a = s_.a;
    const std::string fault = advance();
    if (!fault.empty()) { // roll back to the last good state, write it and stop
      result.status = RunResult::Status::fault;
      result.message = "fault at step " + std::to_string(good.step + 1) +
                       ", t = " + num(good.t + step_dt_) + " s: " + fault +
                       "; the last good state (step " + std::to_string(good.step) + ") was written";
      s_ = good;
      sys_.acceleration(s_.t, s_.x, s_.a);
      write_output();
      save_checkpoint();
      break;
    }
    sys_.accept_step(); // the step is good: commit the quadrature points' history
    accumulate_work();
    obs_.record(s_, sys_);
    t_step += seconds_since(t0);
    if (s_.step % settings_.output_every == 0 || at_end() || obs_.done(s_)) {
      const auto t1 = Clock::now();
      write_output();
      t_out += seconds_since(t1);
    }
    if (s_.step % settings_.checkpoint_every == 0) save_checkpoint();
    if (options_.progress && s_.step % 64 == 0)
      options_.progress(settings_.adaptive_dt ? s_.t / setup_.end_time
                                              : double(s_.step) / double(last_step));
  }
  if (options_.progress) options_.progress(1.0);
  summarise(result, s_.step - steps_at_start, seconds_since(t_start), t_step, t_out);
}

template <int dim>
void RunLoop<dim>::summarise(LoopResult& result, long steps, double wall, double t_step,
                             double t_out) const {
  const double n_particles = double(sys_.force().model().num_particles());
  if (result.status != RunResult::Status::fault) {
    result.status = RunResult::Status::finished;
    std::filesystem::remove(checkpoint_path_);
  }
  result.steps = s_.step;
  result.final_time = s_.t;
  result.energy0 = energy0_;
  result.energy_scale = energy_scale_;
  result.max_energy_error = max_energy_error_;
  result.measured = obs_.summary();
  result.measured_report = obs_.report();
  result.wall = wall;
  result.integration = t_step;
  result.output = t_out;
  result.session_steps = steps;
  result.particle_steps_per_s = wall > 0 ? n_particles * steps / wall : 0.0;
  for (const auto& [name, text] : obs_.files())
    write_file_atomically(dir_ + "/" + name, text);
  result.growth = obs_.growth();
}

template class RunLoop<1>;
template class RunLoop<2>;
template class RunLoop<3>;

} // namespace mfstab
