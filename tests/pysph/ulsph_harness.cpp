#include "ulsph_harness.hpp"

#include <cmath>

namespace mfstab::test {

HarnessCase harness_case(const nlohmann::json& j) {
  HarnessCase c;
  UlsphSettings& s = c.settings;
  auto get = [&](const char* key, double fallback) {
    return j.contains(key) ? j.at(key).get<double>() : fallback;
  };
  s.spacing = get("dx", s.spacing);
  s.youngs_modulus = get("youngs_modulus", s.youngs_modulus);
  s.poisson_ratio = get("poisson_ratio", s.poisson_ratio);
  s.reference_density = get("rho0", s.reference_density);
  if (j.contains("kernel")) s.kernel = pysph_kernel_profile(j.at("kernel").get<std::string>());
  s.hdx = get("hdx", s.hdx);
  s.artificial_stress_eps = get("eps", s.artificial_stress_eps);
  s.artificial_stress_exponent = static_cast<int>(get("n_exp", s.artificial_stress_exponent));
  const double deltap = get("deltap", 1.0);
  if (deltap > 0.0)
    s.deltap_over_dx = deltap;
  else
    s.artificial_stress_eps = 0.0; // PySPH: wdeltap = -1 switches the artificial stress off
  s.alpha = get("alpha", s.alpha);
  s.beta = get("beta", s.beta);
  s.xsph_eps = get("xsph_eps", s.xsph_eps);
  c.stretch_x = get("stretch_x", c.stretch_x);
  c.stretch_y = get("stretch_y", c.stretch_y);
  c.dt_factor = get("dt_factor", c.dt_factor);
  c.dt = get("dt", c.dt);
  const std::string lattice = j.value("lattice", std::string("current"));
  if (lattice != "current" && lattice != "reference")
    throw InvalidInput("lattice '" + lattice + "': allowed current, reference");
  c.reference_lattice = lattice == "reference";
  s.validate();
  return c;
}

const UlsphZoneMode& harness_mode(const std::string& name) {
  std::string allowed;
  for (const UlsphZoneMode& m : ulsph_zone_boundary_modes()) {
    if (m.name == name) return m;
    allowed += (allowed.empty() ? "" : ", ") + m.name;
  }
  throw InvalidInput("mode '" + name + "': allowed " + allowed);
}

nlohmann::json predict(const HarnessCase& c, const std::vector<std::string>& modes,
                       ViscosityLinearisation how) {
  const UlsphSettings& s = c.settings;
  const Mat<2> F = plane_stretch(c.stretch_x, c.stretch_y);
  const Mat<2> cell =
      c.reference_lattice ? Mat<2>(s.spacing * F) : Mat<2>(s.spacing * Mat<2>::Identity());
  const UlsphUniformState state = prestressed_state<2>(s, F);
  const UlsphAnalyser<2> analyser(s, cell, state);
  const double cL = s.longitudinal_speed(), unit = cL / s.spacing;
  const double dt = c.dt > 0.0 ? c.dt : c.dt_factor * std::min(cell(0, 0), cell(1, 1)) / cL;
  nlohmann::json out{{"rate_unit", "c_L/dx"},
                     {"viscosity_linearisation", to_string(how)},
                     {"dt_s", dt},
                     {"rho", state.rho},
                     {"uniform_state_residual", analyser.uniform_state_residual()}};
  for (const std::string& name : modes) {
    const UlsphZoneMode& mode = harness_mode(name);
    const BlochOperator<2> op = how == ViscosityLinearisation::pattern
                                    ? analyser.bloch_on_pattern(mode.xi, mode.g)
                                    : analyser.bloch(how);
    const double stress = s.reference_density * cL * cL;
    const std::vector<std::complex<double>> roots =
        polarised_roots<2>(op, mode.xi, mode.g, s.spacing, cL, s.reference_density, stress);
    if (roots.empty()) throw InvalidInput("mode " + name + ": no root polarised along it");
    double rate = -1e300, imag = 0.0, epec = -1e300;
    nlohmann::json list = nlohmann::json::array();
    for (const std::complex<double>& l : roots) {
      if (l.real() > rate) rate = l.real(), imag = std::abs(l.imag());
      const std::complex<double> z = l * dt;
      epec = std::max(epec, std::log(std::abs(1.0 + z + 0.5 * z * z)) / dt);
      list.push_back({l.real() / unit, l.imag() / unit});
    }
    out["modes"][name] = {
        {"rate", rate / unit}, {"imag", imag / unit}, {"epec_rate", epec / unit}, {"roots", list}};
  }
  return out;
}

} // namespace mfstab::test
