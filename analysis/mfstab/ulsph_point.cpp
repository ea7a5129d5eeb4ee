#include "mfstab/ulsph_point.hpp"

#include <algorithm>
#include <cmath>

namespace mfstab {

namespace {

UlsphModeRate mode_rate(const BlochOperator<2>& op, const UlsphZoneMode& mode,
                        const UlsphSettings& s, double dt) {
  const double cL = s.longitudinal_speed();
  const std::vector<std::complex<double>> roots = polarised_roots<2>(
      op, mode.xi, mode.g, s.spacing, cL, s.reference_density, s.reference_density * cL * cL);
  UlsphModeRate out;
  out.name = mode.name, out.xi = mode.xi, out.g = mode.g;
  out.growth_rate = -HUGE_VAL, out.epec_growth_rate = -HUGE_VAL;
  for (const std::complex<double>& l : roots) {
    if (l.real() > out.growth_rate) out.growth_rate = l.real(), out.frequency = std::abs(l.imag());
    if (dt > 0.0) {
      const std::complex<double> z = l * dt;
      out.epec_growth_rate =
          std::max(out.epec_growth_rate, std::log(std::abs(1.0 + z + 0.5 * z * z)) / dt);
    }
  }
  if (roots.empty()) out.growth_rate = std::nan(""); // no root polarised along g: said as such
  if (dt <= 0.0) out.epec_growth_rate = std::nan("");
  return out;
}

} // namespace

const std::vector<UlsphZoneMode>& ulsph_zone_boundary_modes() {
  static const std::vector<UlsphZoneMode> modes{
      {"pi0-long", {1, 0}, {1, 0}},  {"pi0-trans", {1, 0}, {0, 1}}, {"0pi-long", {0, 1}, {0, 1}},
      {"0pi-trans", {0, 1}, {1, 0}}, {"pipi-x", {1, 1}, {1, 0}},    {"pipi-y", {1, 1}, {0, 1}}};
  return modes;
}

UlsphPointReport analyse_ulsph_point(const UlsphPointRequest& r) {
  if (r.viscosity == ViscosityLinearisation::pattern)
    throw InvalidInput("viscosity linearisation 'pattern' is one mode's: allowed half, always-on");
  if (!(r.dt >= 0.0) || !std::isfinite(r.dt))
    throw InvalidInput("--dt = " + num(r.dt) + " s: allowed > 0 (or none)");
  r.analysis.validate();
  const UlsphSettings& s = r.settings;
  const UlsphUniformState state = prestressed_state<2>(s, r.F);
  const UlsphAnalyser<2> analyser(s, Mat<2>(s.spacing * r.F), state);
  const BlochOperator<2> op = analyser.bloch(r.viscosity);
  UlsphPointReport out;
  out.zone = analyse_rates<2>(op, analyser.reference_speed(), r.analysis);
  for (const UlsphZoneMode& m : ulsph_zone_boundary_modes())
    out.modes.push_back(mode_rate(op, m, s, r.dt));
  const std::vector<Vec<2>> samples = reduced_zone_samples<2>(r.analysis.k_samples);
  TimeStepOptions epec, leapfrog;
  epec.integrator = RateIntegrator::epec;
  leapfrog.integrator = RateIntegrator::leapfrog;
  out.epec = critical_time_step<2>(op, samples, epec);
  out.leapfrog = critical_time_step<2>(op, samples, leapfrog);
  if (r.dt > 0.0 && out.epec.critical_dt > 0.0) out.dt_fraction_epec = r.dt / out.epec.critical_dt;
  if (r.dt > 0.0 && out.leapfrog.critical_dt > 0.0)
    out.dt_fraction_leapfrog = r.dt / out.leapfrog.critical_dt;
  out.rho = state.rho;
  out.longitudinal_speed = s.longitudinal_speed();
  out.lattice_cells = analyser.patch().cells;
  return out;
}

StateFunction ulsph_state_function(const UlsphSettings& settings, ViscosityLinearisation viscosity,
                                   const RateStabilityOptions& options) {
  settings.validate();
  options.validate();
  if (viscosity == ViscosityLinearisation::pattern)
    throw InvalidInput("viscosity linearisation 'pattern' is one mode's: allowed half, always-on");
  return [settings, viscosity, options](const Mat<2>& F) {
    StateResult<2> out;
    try {
      const UlsphUniformState state = prestressed_state<2>(settings, F);
      const UlsphAnalyser<2> analyser(settings, Mat<2>(settings.spacing * F), state);
      const RateStabilityResult<2> r =
          analyse_rates<2>(analyser.bloch(viscosity), analyser.reference_speed(), options);
      out.verdict = r.verdict;
      out.growth_rate = r.verdict == Verdict::unstable ? r.growth_rate : 0.0;
      out.k_critical = r.k_critical;
      out.max_omega = r.max_abs_lambda;
      out.min_normalised = -r.normalised_growth;
    } catch (const InvalidInput& e) {
      out.verdict = Verdict::degenerate;
      out.reason = e.what();
    }
    return out;
  };
}

} // namespace mfstab
