// Observers: what a scene measures while it runs. The run loop calls record() after every step,
// asks done() whether the measurement is complete, appends csv_row() to the time series, keeps the
// recorded series in checkpoints (save/load), merges summary() into summary.json and report()
// into what a front end prints.
//
//   PatchObserver  RMS perturbation |x - F X - mean| and the exponential fit of its growth;
//   BarObserver    position of the right-going velocity pulse and the measured wave speed;
//   PlateObserver  mean displacement of the pulled edge.
#pragma once

#include "mfstab/checkpoint.hpp"
#include "mfstab/leapfrog.hpp"
#include "mfstab/particle_system.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mfstab {

/// What a periodic patch measured: the fit of log(amplitude) against t over the exponential phase
/// (from 100 x the seed amplitude to a tenth of the peak).
struct PerturbationGrowth {
  double fit_slope = 0.0; // 1/s, least-squares slope (0 with fewer than 3 samples)
  int fit_samples = 0;
  bool grew = false; // the peak exceeded 100 x the seed amplitude
  /// s: the times of the first and last fitted sample (with fewer than 3, the whole run): where a
  /// drifting state is linearised (the plastic flow's twin, plastic_flow.hpp)
  double window_start = 0.0, window_end = 0.0;
};

template <int dim>
struct Observer {
  virtual ~Observer() = default;
  virtual void record(const LeapfrogState&, const ParticleSystem<dim>&) {}
  virtual bool done(const LeapfrogState&) const { return false; }
  virtual std::string csv_header() const { return ""; }
  virtual std::string csv_row(const LeapfrogState&, const ParticleSystem<dim>&) const { return ""; }
  virtual void save(Checkpoint&) const {}
  virtual void load(const Checkpoint&) {}
  virtual nlohmann::json summary() const { return nlohmann::json::object(); }
  /// The line a front end prints of the measurement ("" for none), ending in a newline.
  virtual std::string report() const { return ""; }
  virtual std::optional<PerturbationGrowth> growth() const { return std::nullopt; }
  /// Files the measurement adds to the run's folder at the end: (name, contents).
  virtual std::vector<std::pair<std::string, std::string>> files() const { return {}; }
};

/// RMS perturbation |x - x_hom - mean| over the particles (m).
template <int dim>
double perturbation_amplitude(const Eigen::VectorXd& x, const Eigen::VectorXd& x_hom);

/// Least-squares slope of log(y) against t over the samples with y in [lo, hi], and their number
/// (slope 0 with fewer than 3).
std::pair<double, int> log_slope(const std::vector<double>& t, const std::vector<double>& y,
                                 double lo, double hi);

template <int dim>
struct PatchObserver : Observer<dim> {
  Eigen::VectorXd x_hom;
  double amplitude0 = 0.0, stop_amplitude = 0.0;
  std::vector<double> t, amp;

  void record(const LeapfrogState& s, const ParticleSystem<dim>&) override;
  bool done(const LeapfrogState&) const override {
    return !amp.empty() && amp.back() > stop_amplitude;
  }
  std::string csv_header() const override { return ",perturbation_m"; }
  std::string csv_row(const LeapfrogState&, const ParticleSystem<dim>&) const override;
  void save(Checkpoint& c) const override { c.series = {t, amp}; }
  void load(const Checkpoint& c) override;
  nlohmann::json summary() const override;
  std::optional<PerturbationGrowth> growth() const override;

private:
  double peak() const;
};

struct BarObserver : Observer<1> {
  std::vector<double> X; // reference positions
  double x_source = 0.0, width = 0.0, length = 0.0, continuum_speed = 0.0;
  std::vector<double> t, peak;

  void record(const LeapfrogState& s, const ParticleSystem<1>&) override;
  void save(Checkpoint& c) const override { c.series = {t, peak}; }
  void load(const Checkpoint& c) override;
  nlohmann::json summary() const override;
  std::string report() const override; // the wave speed against the continuum's
  /// The speed of the pulse fitted to its peak positions well inside the bar (m/s, 0 with fewer
  /// than 3), and the number of positions fitted.
  std::pair<double, int> measured_speed() const;
};

template <int dim>
struct PlateObserver : Observer<dim> {
  std::vector<int> pulled;
  std::vector<double> X;
  double displacement = 0.0;
  void record(const LeapfrogState& s, const ParticleSystem<dim>&) override;
  std::string csv_header() const override { return ",pull_displacement_m"; }
  std::string csv_row(const LeapfrogState&, const ParticleSystem<dim>&) const override {
    return "," + fmt(displacement);
  }
  nlohmann::json summary() const override { return {{"final_pull_displacement_m", displacement}}; }
};

} // namespace mfstab
