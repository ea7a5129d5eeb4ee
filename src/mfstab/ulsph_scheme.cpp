#include "mfstab/ulsph_scheme.hpp"

#include <cmath>
#include <functional>
#include <map>
#include <sstream>

namespace mfstab {

namespace {

RateScheme pysph_elastic() {
  RateScheme s;
  s.name = "pysph-elastic";
  s.summary = "PySPH's ElasticSolidsScheme (Gray, Monaghan & Swift 2001; python3-pysph 1.0b1)";
  const std::string basic = "pysph/sph/solid_mech/basic.py";
  const std::string pa = basic + ", get_particle_array_elastic_dynamics";
  const std::string example = "pysph/examples/solid_mech/oscillating_plate.py";
  s.parameters = {
      {"E", "2e6", "Young's modulus (Pa)",
       pa + " (default 0: no elasticity; 2e6 from " + example + ")"},
      {"nu", "0.3975", "Poisson's ratio", pa + " (default 0; 0.3975 from " + example + ")"},
      {"rho_ref", "1000", "reference density of the equation of state (kg/m^3)", pa},
      {"dx", "0.002", "particle spacing (m)", example},
      {"hdx", "1.3", "h / dx", example + " (PySPH leaves it to the user)"},
      {"kernel", "CubicSpline",
       "CubicSpline | WendlandQuintic | WendlandQuinticC4 | WendlandQuinticC6 (support 2h)",
       "pysph/base/kernels.py; ElasticSolidsScheme's default CubicSpline"},
      {"artificial_stress_eps", "0.3", "Monaghan's artificial stress eps (0 = off)",
       basic + ", ElasticSolidsScheme, MonaghanArtificialStress"},
      {"n", "4", "exponent of f = W / W(dp) (also artificial_stress_n)",
       pa + ", MomentumEquationWithStress"},
      {"deltap", "1", "dp / dx of W(dp) (mfstab's name: PySPH takes the value wdeltap)",
       example + " sets wdeltap = kernel(dx, h)"},
      {"alpha", "1", "Monaghan viscosity, linear term",
       basic + ", ElasticSolidsScheme; pysph/sph/basic_equations.py, MonaghanArtificialViscosity"},
      {"beta", "1", "Monaghan viscosity, quadratic term (drops out of the linearisation)",
       basic + ", ElasticSolidsScheme"},
      {"xsph_eps", "0.5", "XSPH (0 = off)",
       basic + ", ElasticSolidsScheme; pysph/sph/basic_equations.py, XSPHCorrection"}};
  s.formulas = {"equation of state p = c0^2 (rho - rho_ref): " + basic + ", IsothermalEOS",
                "velocity gradient (uncorrected): pysph/sph/basic_equations.py, VelocityGradient2D",
                "continuity density: pysph/sph/basic_equations.py, ContinuityEquation",
                "Hooke's deviatoric rate with the Jaumann rotation: " + basic +
                    ", HookesDeviatoricStressRate",
                "artificial stress R = -eps sigma+ / rho^2: " + basic +
                    ", MonaghanArtificialStress",
                "momentum with f^n (R_a + R_b): " + basic + ", MomentumEquationWithStress",
                "viscosity Pi = (-alpha c mu + beta mu^2) / rho_ab, approaching pairs only: "
                "pysph/sph/basic_equations.py, MonaghanArtificialViscosity",
                "XSPH: pysph/sph/basic_equations.py, XSPHCorrection",
                "EPEC midpoint rule: pysph/sph/integrator.py, EPECIntegrator; integrator_step.py, "
                "SolidMechStep"};
  s.differences = {
      "PySPH's viscosity acts on approaching pairs only (v_ab . x_ab < 0): piecewise linear, with "
      "no derivative at rest. mfstab analyses it at half weight on every pair (--viscosity half, "
      "the default: its first harmonic, exact at the zone boundary) or always on (--viscosity "
      "always-on: an upper bound of its damping)",
      "PySPH's default wdeltap = -1 switches the artificial stress off silently whatever eps is; "
      "mfstab takes deltap = dp/dx (default 1: its examples' wdeltap = kernel(dx, h)), and "
      "artificial_stress_eps=0 switches it off",
      "PySPH's stock equation groups leave the periodic ghosts' p and R one stage old; mfstab's "
      "analysis has every quantity current (as tests/pysph/periodic_patch.py's own ghost group)",
      "the state analysed: particles at rest on the square dx lattice stretched by F, with the "
      "density rho_ref / det F and the stress that PySPH's equations reach along the straight "
      "stretch path (2G dev ln V, p = K (1/J - 1)); plane strain",
      "the leapfrog step is mfstab's kick-drift-kick form (LAMMPS smd's extrapolated velocity), "
      "for comparison: PySPH integrates with EPEC"};
  return s;
}

double number(const std::string& name, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw InvalidInput(name + " = '" + text + "': not a finite number");
  return v;
}

int whole_number(const std::string& name, const std::string& text) {
  const double v = number(name, text);
  if (v != std::floor(v) || std::abs(v) > 1e6)
    throw InvalidInput(name + " = '" + text + "': allowed a whole number >= 1");
  return static_cast<int>(v);
}

using Setter = std::function<void(const std::string&, const std::string&, UlsphSettings&)>;

const std::map<std::string, Setter>& pysph_setters() {
  auto real = [](double UlsphSettings::*field) {
    return Setter([field](const std::string& n, const std::string& t, UlsphSettings& s) {
      s.*field = number(n, t);
    });
  };
  static const std::map<std::string, Setter> setters{
      {"E", real(&UlsphSettings::youngs_modulus)},
      {"nu", real(&UlsphSettings::poisson_ratio)},
      {"rho_ref", real(&UlsphSettings::reference_density)},
      {"dx", real(&UlsphSettings::spacing)},
      {"hdx", real(&UlsphSettings::hdx)},
      {"artificial_stress_eps", real(&UlsphSettings::artificial_stress_eps)},
      {"deltap", real(&UlsphSettings::deltap_over_dx)},
      {"alpha", real(&UlsphSettings::alpha)},
      {"beta", real(&UlsphSettings::beta)},
      {"xsph_eps", real(&UlsphSettings::xsph_eps)},
      {"n", [](const std::string& n, const std::string& t,
               UlsphSettings& s) { s.artificial_stress_exponent = whole_number(n, t); }},
      {"kernel", [](const std::string&, const std::string& t, UlsphSettings& s) {
         s.kernel = pysph_kernel_profile(t);
       }}};
  return setters;
}

} // namespace

const std::vector<RateScheme>& rate_schemes() {
  static const std::vector<RateScheme> schemes{pysph_elastic()};
  return schemes;
}

const RateScheme& rate_scheme(const std::string& name) {
  std::string allowed;
  for (const RateScheme& s : rate_schemes()) {
    if (s.name == name) return s;
    allowed += (allowed.empty() ? "" : ", ") + s.name;
  }
  throw InvalidInput("--scheme '" + name + "': allowed " + allowed);
}

void assign_scheme_parameter(const RateScheme& scheme, const std::string& assignment,
                             UlsphSettings& settings) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size())
    throw InvalidInput("--set '" + assignment + "': allowed NAME=VALUE");
  std::string name = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);
  if (name == "artificial_stress_n") name = "n";
  const auto& setters = pysph_setters();
  const auto it = setters.find(name);
  if (it == setters.end()) {
    std::string allowed;
    for (const SchemeParameter& p : scheme.parameters)
      allowed += (allowed.empty() ? "" : ", ") + p.name;
    throw InvalidInput("--set " + name + ": " + scheme.name + " has no parameter '" + name +
                       "'; allowed " + allowed);
  }
  it->second(name, value, settings);
}

UlsphSettings scheme_settings(const RateScheme& scheme,
                              const std::vector<std::string>& assignments) {
  UlsphSettings s = scheme.defaults;
  for (const std::string& a : assignments)
    assign_scheme_parameter(scheme, a, s);
  s.validate();
  return s;
}

std::string scheme_help(const RateScheme& scheme) {
  std::ostringstream o;
  o << scheme.name << ": " << scheme.summary << "\nparameters (--set NAME=VALUE, PySPH's names):\n";
  for (const SchemeParameter& p : scheme.parameters)
    o << "  " << p.name << " = " << p.default_value << "  " << p.meaning << "  [" << p.source
      << "]\n";
  o << "formulas, as PySPH implements them:\n";
  for (const std::string& f : scheme.formulas)
    o << "  " << f << "\n";
  o << "where mfstab differs:\n";
  for (const std::string& d : scheme.differences)
    o << "  - " << d << "\n";
  return o.str();
}

} // namespace mfstab
