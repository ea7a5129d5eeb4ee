#include "mfstab/observers.hpp"

#include "mfstab/line_fit.hpp"

#include <algorithm>
#include <cmath>

namespace mfstab {

template <int dim>
double perturbation_amplitude(const Eigen::VectorXd& x, const Eigen::VectorXd& x_hom) {
  const Eigen::Index n = x.size() / dim;
  Vec<dim> mean = Vec<dim>::Zero();
  for (Eigen::Index I = 0; I < n; ++I)
    mean += (x - x_hom).template segment<dim>(I * dim);
  mean /= double(n);
  double s = 0.0;
  for (Eigen::Index I = 0; I < n; ++I)
    s += ((x - x_hom).template segment<dim>(I * dim) - mean).squaredNorm();
  return std::sqrt(s / double(n));
}

std::pair<double, int> log_slope(const std::vector<double>& t, const std::vector<double>& y,
                                 double lo, double hi) {
  std::vector<double> t_in, y_in;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (y[i] >= lo && y[i] <= hi) t_in.push_back(t[i]), y_in.push_back(y[i]);
  const LineFit f = fit_log_linear(t_in, y_in);
  return {f.points >= 3 && f.ok ? f.slope : 0.0, f.points};
}

// ---- periodic patch ---------------------------------------------------------------------------

template <int dim>
void PatchObserver<dim>::record(const LeapfrogState& s, const ParticleSystem<dim>&) {
  t.push_back(s.t);
  amp.push_back(perturbation_amplitude<dim>(s.x, x_hom));
}

template <int dim>
std::string PatchObserver<dim>::csv_row(const LeapfrogState&, const ParticleSystem<dim>&) const {
  return "," + fmt(amp.empty() ? 0.0 : amp.back());
}

template <int dim>
void PatchObserver<dim>::load(const Checkpoint& c) {
  t = c.series.at(0);
  amp = c.series.at(1);
}

template <int dim>
double PatchObserver<dim>::peak() const {
  double peak = 0.0;
  for (double a : amp)
    peak = std::max(peak, a);
  return peak;
}

template <int dim>
std::optional<PerturbationGrowth> PatchObserver<dim>::growth() const {
  // Fit the exponential phase: from 100 x the seed to a tenth of the largest amplitude reached.
  const double top = peak();
  const double lo = 100.0 * amplitude0, hi = 0.1 * top;
  auto [slope, samples] = log_slope(t, amp, lo, hi);
  PerturbationGrowth g{slope, samples, top > lo};
  if (!t.empty()) g.window_start = t.front(), g.window_end = t.back();
  if (samples >= 3) {
    std::vector<double> fitted;
    for (std::size_t i = 0; i < t.size(); ++i)
      if (amp[i] >= lo && amp[i] <= hi) fitted.push_back(t[i]);
    g.window_start = fitted.front(), g.window_end = fitted.back();
  }
  return g;
}

template <int dim>
nlohmann::json PatchObserver<dim>::summary() const {
  const double top = peak();
  const PerturbationGrowth g = *growth();
  nlohmann::json j;
  j["measured"] = {
      {"initial_amplitude_m", amplitude0},     {"peak_amplitude_m", top},
      {"peak_over_initial", top / amplitude0}, {"growth_rate_per_s", g.grew ? g.fit_slope : 0.0},
      {"fit_samples", g.fit_samples},          {"behaviour", g.grew ? "grew" : "bounded"}};
  return j;
}

// ---- bar --------------------------------------------------------------------------------------

void BarObserver::record(const LeapfrogState& s, const ParticleSystem<1>&) {
  // right-going pulse: largest velocity ahead of its last position (the pulse reflected at the
  // left end trails behind it), refined by a parabola
  const double from =
      std::max(x_source + 0.5 * width, peak.empty() ? 0.0 : peak.back() - 0.5 * width);
  int best = -1;
  for (std::size_t I = 0; I < X.size(); ++I)
    if (X[I] > from && (best < 0 || s.v(I) > s.v(best))) best = int(I);
  if (best <= 0 || best + 1 >= int(X.size())) return;
  const double ym = s.v(best - 1), y0 = s.v(best), yp = s.v(best + 1);
  const double den = ym - 2 * y0 + yp;
  const double shift = den != 0.0 ? 0.5 * (ym - yp) / den : 0.0;
  t.push_back(s.t);
  peak.push_back(X[best] + shift * (X[best + 1] - X[best]));
}

void BarObserver::load(const Checkpoint& c) {
  t = c.series.at(0);
  peak = c.series.at(1);
}

std::pair<double, int> BarObserver::measured_speed() const {
  // straight-line fit of the peak position while it is well inside the bar
  double st = 0, sx = 0, stt = 0, stx = 0;
  int n = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (peak[i] > x_source + 3 * width && peak[i] < length - 3 * width) {
      st += t[i], sx += peak[i], stt += t[i] * t[i], stx += t[i] * peak[i], ++n;
    }
  return {n >= 3 ? (n * stx - st * sx) / (n * stt - st * st) : 0.0, n};
}

nlohmann::json BarObserver::summary() const {
  const auto [speed, n] = measured_speed();
  return {{"measured_wave_speed_m_per_s", speed},
          {"continuum_wave_speed_m_per_s", continuum_speed},
          {"relative_error",
           continuum_speed > 0 ? std::abs(speed - continuum_speed) / continuum_speed : 0.0},
          {"fit_samples", n}};
}

std::string BarObserver::report() const {
  const double speed = measured_speed().first;
  const double error =
      continuum_speed > 0 ? std::abs(speed - continuum_speed) / continuum_speed : 0.0;
  return "wave speed: measured " + fmt(speed) + " m/s, continuum " + fmt(continuum_speed) +
         " m/s (relative error " + fmt(error) + ")\n";
}

// ---- plate ------------------------------------------------------------------------------------

template <int dim>
void PlateObserver<dim>::record(const LeapfrogState& s, const ParticleSystem<dim>&) {
  double u = 0.0;
  for (int I : pulled)
    u += s.x(dim * I) - X[I];
  displacement = pulled.empty() ? 0.0 : u / pulled.size();
}

template double perturbation_amplitude<1>(const Eigen::VectorXd&, const Eigen::VectorXd&);
template double perturbation_amplitude<2>(const Eigen::VectorXd&, const Eigen::VectorXd&);
template struct PatchObserver<1>;
template struct PatchObserver<2>;
template struct PlateObserver<2>;
template struct PlateObserver<3>;

} // namespace mfstab
