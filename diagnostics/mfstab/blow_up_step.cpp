#include "mfstab/blow_up_step.hpp"

#include "mfstab/amplification.hpp"
#include "mfstab/critical_step.hpp"
#include "mfstab/eigenvalues.hpp"
#include "mfstab/growth_rate.hpp"
#include "mfstab/leapfrog.hpp"
#include "mfstab/particle_system.hpp"
#include "mfstab/rate_integrators.hpp"
#include "mfstab/timing.hpp"
#include "mfstab/ulsph_system.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <random>

namespace mfstab {

void BlowUpSearch::validate() const {
  if (steps < 10) throw InvalidInput("steps = " + std::to_string(steps) + ": allowed >= 10");
  if (!(growth > 1.0)) throw InvalidInput("growth = " + num(growth) + ": allowed > 1");
  if (!(amplitude > 0.0 && amplitude <= 1e-3))
    throw InvalidInput("amplitude = " + num(amplitude) + ": allowed (0, 1e-3]");
  if (!(resolution > 0.0 && resolution <= 0.1))
    throw InvalidInput("resolution = " + num(resolution) + ": allowed (0, 0.1]");
  if (!(probe_fraction > 0.0 && probe_fraction <= 1.0))
    throw InvalidInput("probe_fraction = " + num(probe_fraction) + ": allowed (0, 1]");
  if (max_probe_steps < steps)
    throw InvalidInput("max_probe_steps = " + std::to_string(max_probe_steps) +
                       ": allowed >= steps (" + std::to_string(steps) + ")");
}

namespace {

using Trial = std::function<bool(double dt, long steps)>;

// Bisects the blow-up dt of `blows` about `predicted` (s) into out (bracket, bisected), widening
// the bracket [0.5, 2] x predicted first if it does not hold the limit.
void bisect_blow_up(double predicted, const BlowUpSearch& s, const Trial& blows, BlowUpStep& out) {
  double lo = 0.5 * predicted, hi = 2.0 * predicted;
  bool lo_blows = blows(lo, s.steps), hi_blows = false;
  for (; lo_blows && lo > 1e-3 * predicted; lo_blows = blows(lo, s.steps))
    hi = lo, lo *= 0.5, hi_blows = true;
  if (!hi_blows) hi_blows = blows(hi, s.steps);
  for (; !hi_blows && hi < 64.0 * predicted; hi_blows = blows(hi, s.steps))
    lo = hi, hi *= 2.0;
  out.bracketed = !lo_blows && hi_blows;
  if (!out.bracketed) { // no limit in [1e-3, 64] x predicted: said so, not bisected
    out.lo = lo, out.hi = hi;
    return;
  }
  while (hi - lo > s.resolution * predicted) {
    const double mid = 0.5 * (lo + hi);
    (blows(mid, s.steps) ? hi : lo) = mid;
  }
  out.lo = lo, out.hi = hi, out.bisected = 0.5 * (lo + hi);
  out.relative_difference = out.bisected / predicted - 1.0;
}

// No stable step predicted: one trial at probe_fraction x 2 / max|omega| for ln(growth) x 1.5
// e-foldings of the predicted growth rate (at least s.steps, at most s.max_probe_steps steps).
void probe(double max_rate, const BlowUpSearch& s, const Trial& blows, BlowUpStep& out) {
  out.probe_dt = s.probe_fraction * 2.0 / max_rate;
  const double steps = std::ceil(1.5 * std::log(s.growth) / (out.growth_rate * out.probe_dt));
  out.probe_blew_up =
      blows(out.probe_dt, steps > static_cast<double>(s.max_probe_steps)
                              ? s.max_probe_steps
                              : std::max(static_cast<long>(steps), static_cast<long>(s.steps)));
}

void search_or_probe(double max_rate, const BlowUpSearch& s, const Trial& trial, BlowUpStep& out) {
  const auto t0 = std::chrono::steady_clock::now();
  const Trial blows = [&](double dt, long steps) {
    ++out.trials;
    return trial(dt, steps);
  };
  if (out.predicted_patch > 0.0)
    bisect_blow_up(out.predicted_patch, s, blows, out);
  else
    probe(max_rate, s, blows, out);
  out.seconds = seconds_since(t0);
}

// The Xiao-Yang patch's largest omega over its own wave vectors k = 2 pi m / (cells h) (rad/s).
double patch_max_omega(const StateAnalyser<2>& analyser, const Mat<2>& F, int cells) {
  const double h = analyser.spec().spacing;
  double omega = 0.0;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j) {
      if (i == 0 && j == 0) continue;
      const Vec<2> k(2.0 * M_PI * i / (cells * h), 2.0 * M_PI * j / (cells * h));
      for (const std::complex<double>& mu : small_eigenvalues<2>(analyser.matrix(F, k), false))
        omega = std::max(omega, std::sqrt(std::abs(mu) / analyser.mass()));
    }
  return omega;
}

} // namespace

BlowUpStep xiao_yang_blow_up_step(const DiscretisationSpec& spec, const Material& material,
                                  const Mat<2>& F, int min_cells, const BlowUpSearch& search) {
  search.validate();
  const StateAnalyser<2> analyser(spec, material);
  const StateResult<2> zone = analyser.analyse(F);
  if (zone.verdict == Verdict::degenerate)
    throw InvalidInput("the Xiao-Yang state is degenerate: " + zone.reason);
  BlowUpStep out;
  out.cells = std::max(patch_cells_needed<2>(spec, F), min_cells);
  out.dt_unit = spec.spacing /
                std::sqrt((lame_lambda(material) + 2.0 * shear_modulus(material)) / spec.density);
  const bool grows = zone.verdict == Verdict::unstable;
  out.growth_rate = grows ? zone.growth_rate : 0.0;
  if (!grows) {
    out.predicted_zone = leapfrog_critical_step(zone.max_omega);
    out.predicted_patch = leapfrog_critical_step(patch_max_omega(analyser, F, out.cells));
  }
  ParticleSystem<2> system(
      InternalForce<2>(periodic_patch<2>(spec, out.cells), spec.kernel, material), spec.density, F);
  const Eigen::VectorXd x0 = system.homogeneous_positions();
  const Trial blows = [&](double dt, long steps) {
    std::mt19937 rng(search.seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    LeapfrogState st;
    st.x = x0;
    for (int i = 0; i < st.x.size(); ++i)
      st.x(i) += search.amplitude * spec.spacing * u(rng);
    st.v = Eigen::VectorXd::Zero(st.x.size());
    const double start = (st.x - x0).norm();
    const Leapfrog leapfrog(dt);
    leapfrog.start(system, st);
    for (long n = 0; n < steps; ++n) {
      leapfrog.advance(system, st);
      if (!((st.x - x0).norm() < search.growth * start)) return true;
    }
    return false;
  };
  search_or_probe(zone.max_omega, search, blows, out);
  return out;
}

namespace {

constexpr int unknowns = UlsphLayout<2>::unknowns;

// The units of one particle's unknowns: x by dx, v by c_L, rho by rho, S by rho c_L^2.
Eigen::VectorXd rate_form_units(const UlsphSettings& s, double rho) {
  const double c = s.longitudinal_speed();
  Eigen::VectorXd u(unknowns);
  u << s.spacing, s.spacing, c, c, rho, rho * c * c, rho * c * c, rho * c * c, rho * c * c;
  return u;
}

// |y - y0| in those units, positions by their minimal image in the periodic cell.
double rate_form_distance(const UlsphLattice<2>& lat, const Eigen::VectorXd& units,
                          const Eigen::VectorXd& y) {
  Eigen::VectorXd d = y - lat.state;
  for (int a = 0; a < lat.patch.particles(); ++a)
    d.segment<2>(a * unknowns) =
        minimal_image<2>(lat.patch.box.cell, Vec<2>(d.segment<2>(a * unknowns)));
  double n = 0.0;
  for (int i = 0; i < d.size(); ++i)
    n += std::pow(d(i) / units(i % unknowns), 2);
  return std::sqrt(n);
}

} // namespace

BlowUpStep ulsph_blow_up_step(const UlsphSettings& settings, const Mat<2>& F, int cells,
                              RateIntegrator integrator, const BlowUpSearch& search) {
  search.validate();
  if (settings.viscosity_switch != ViscositySwitch::always)
    throw InvalidInput("the blow-up search linearises the viscosity always on: the solver's "
                       "viscosity_switch must be 'always' (is '" +
                       to_string(settings.viscosity_switch) + "')");
  const UlsphUniformState state = prestressed_state<2>(settings, F);
  const Mat<2> lattice = settings.spacing * F;
  const UlsphAnalyser<2> analyser(settings, lattice, state);
  const BlochOperator<2> op = analyser.bloch(ViscosityLinearisation::always_on);
  TimeStepOptions options;
  options.integrator = integrator;
  const TimeStepLimit<2> zone = critical_time_step<2>(op, reduced_zone_samples<2>(16), options);
  BlowUpStep out;
  out.cells = std::max(cells, lattice_cells_needed<2>(analyser.model(), lattice));
  const TimeStepLimit<2> patch =
      critical_time_step<2>(op, patch_zone_samples<2>(out.cells), options);
  out.predicted_zone = zone.critical_dt, out.predicted_patch = patch.critical_dt;
  out.dt_unit = settings.spacing / settings.longitudinal_speed();
  if (patch.unstable_for_every_dt)
    out.growth_rate = std::max(analyser.analyse(ViscosityLinearisation::always_on).growth_rate,
                               1e-6 / out.dt_unit);
  const UlsphLattice<2> lat = uniform_lattice<2>(lattice, out.cells, state);
  UlsphSystem<2> system(settings, lat.patch);
  const Eigen::VectorXd units = rate_form_units(settings, state.rho);
  const Trial blows = [&](double dt, long steps) {
    std::mt19937 rng(search.seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    RateState st;
    st.y = lat.state;
    for (int i = 0; i < st.y.size(); ++i)
      st.y(i) += search.amplitude * units(i % unknowns) * u(rng);
    const double start = rate_form_distance(lat, units, st.y);
    const Epec epec(dt);
    const RateLeapfrog leapfrog(dt, VelocityEstimate::extrapolated);
    if (integrator == RateIntegrator::leapfrog) leapfrog.start(system, st);
    for (long n = 0; n < steps; ++n) {
      if (integrator == RateIntegrator::epec)
        epec.advance(system, st);
      else
        leapfrog.advance(system, st);
      if (!(rate_form_distance(lat, units, st.y) < search.growth * start)) return true;
    }
    return false;
  };
  search_or_probe(patch.max_abs_lambda, search, blows, out);
  return out;
}

} // namespace mfstab
