#include "mfstab/tl_scheme.hpp"

#include <cmath>
#include <map>
#include <sstream>

namespace mfstab {

namespace {

const std::string lammps_pair = "src/MACHDYN/pair_smd_tlsph.cpp";
const std::string lammps_doc = "doc/src/pair_smd_tlsph.rst (its example *COMMON 1.0 1.0 0.3 0.06 "
                               "0.0 10.0 1.0)";

TotalLagrangianParameter number(std::string name, double value, std::string meaning,
                                std::string source, Interval allowed) {
  return {{std::move(name), shortest_text(value), std::move(meaning), std::move(source)},
          value,
          allowed};
}

TotalLagrangianScheme lammps_tlsph() {
  TotalLagrangianScheme s;
  s.name = "lammps-smd-tlsph";
  s.summary = "LAMMPS MACHDYN pair smd/tlsph: total-Lagrangian SPH, corrected spiky kernel, "
              "Ganzenmueller's hourglass control hg";
  s.parameters = {
      number("rho0", 1.0, "reference density (kg/m^3)", "*COMMON, 1st value; " + lammps_doc,
             Interval::closed(1e-6, 1e8)),
      number("E", 1.0, "Young's modulus (Pa)", "*COMMON, 2nd value; " + lammps_doc,
             Interval::closed(1e-3, 1e15)),
      number("nu", 0.3, "Poisson's ratio", "*COMMON, 3rd value; " + lammps_doc,
             Interval::closed(-0.99, 0.49)),
      number("Q1", 0.0, "artificial viscosity, linear (LAMMPS example 0.06; not analysed: 0 only)",
             "*COMMON, 4th value; " + lammps_pair, Interval::closed(0.0, 0.0)),
      number("Q2", 0.0, "artificial viscosity, quadratic (drops out of the linearisation)",
             "*COMMON, 5th value", Interval::closed(0.0, 1e3)),
      number("hg", 10.0, "hourglass control amplitude (>= 0; 0 = off)",
             "*COMMON, 6th value; every shipped example examples/PACKAGES/machdyn uses 10",
             Interval::closed(0.0, 1000.0)),
      number("dx", 1.0, "particle spacing (m)", "the lattice of create_atoms (examples)",
             Interval::closed(1e-12, 1e3)),
      number("h", 2.01, "kernel support radius h = diameter (m; unless set 2.01 dx, the examples')",
             "set ... diameter; fix_smd_tlsph_reference_configuration.cpp, smd_kernels.h",
             Interval::positive())};
  s.formulas = {
      "deformation gradient F_i = sum_j V_j (x_j - x_i) (x) K_i^-1 grad W(X_ij), K_i the shape "
      "matrix: " +
          lammps_pair + ", PairTlsph::PreCompute",
      "force sum_j V_i V_j (P_i K_i^-1 + P_j K_j^-1) grad W: " + lammps_pair + ", ComputeForces",
      "spiky kernel W = 10 (h - r)^3 / (pi h^5), 2D: src/MACHDYN/smd_kernels.h",
      "hourglass hg (elastic branch, with its regularisations 0.1 r, r + 0.1 h, R^2 + 0.01 h^2, "
      "r + 0.01 h): " +
          lammps_pair + ", ComputeForces (mfstab: src/mfstab/pair_penalty.hpp)"};
  s.differences = {
      "material: LAMMPS's *STRENGTH_LINEAR / *EOS_LINEAR update a stress rate in time; mfstab "
      "takes the hyperelastic St Venant-Kirchhoff material of the same E, nu (the same "
      "small-strain "
      "moduli: identical at zero prestress, different under prestress)",
      "mfstab's corrected gradient is the Shepard gradient times M^-T; on the periodic lattice it "
      "equals LAMMPS's K_i^-1 grad W V_j (both the unique moment-corrected gradient of grad W)",
      "the hourglass clamp |gamma . x_ij| <= 0.1 r acts on each particle's half of the pair term "
      "(pair_penalty.hpp): identical wherever it is not reached, always in the linearisation",
      "artificial viscosity (Q1) is not analysed: it makes the problem quadratic (left out; Q1 = 0 "
      "only); Q2 is quadratic in the velocity and drops out of any linearisation",
      "2D plane strain only, elastic branch (no plasticity, no damage)"};
  return s;
}

TotalLagrangianScheme sphinxsys_tl() {
  const std::string elastic = "src/shared/particle_dynamics/solid_dynamics/elastic_dynamics.cpp";
  const std::string example = "tests/2d_examples/test_2d_oscillating_beam (from memory, not "
                              "re-checked)";
  TotalLagrangianScheme s;
  s.name = "sphinxsys-tl";
  s.summary = "SPHinXsys total-Lagrangian solid: Wendland C2 at h = 1.3 dx, B-matrix corrected "
              "gradient, optional longitudinal hourglass penalty xi";
  s.parameters = {
      number("rho0", 1000.0, "reference density (kg/m^3)", example, Interval::closed(1e-6, 1e8)),
      number("E", 2e6, "Young's modulus (Pa)", example, Interval::closed(1e-3, 1e15)),
      number("nu", 0.3975, "Poisson's ratio", example, Interval::closed(-0.99, 0.49)),
      number("dx", 0.002, "particle spacing resolution_ref (m)", example,
             Interval::closed(1e-12, 1e3)),
      number("hdx", 1.3, "h / dx (support 2h)", "SPHAdaptation h_spacing_ratio, default 1.3",
             Interval::left_open(0.5, 5.0)),
      number("xi", 0.0,
             "longitudinal hourglass penalty (GNOG's xi, 2.0 in SPHinXsys's updated-Lagrangian "
             "solids; its total-Lagrangian solids have none: 0)",
             "src/shared/particle_dynamics/continuum_dynamics/continuum_integration.cpp, "
             "ShearStressRelaxationHourglassControl1stHalf",
             Interval::closed(0.0, 1000.0))};
  s.formulas = {
      "B_i = (-sum_j V_j X_ij (x) grad W_ij)^-1, once in the reference configuration: "
      "src/shared/particle_dynamics/general_dynamics/kernel_correction.cpp, "
      "LinearGradientCorrectionMatrixInner",
      "force sum_j V_j (P_i B_i^T + P_j B_j^T) grad W_ij: " + elastic + ", Integration1stHalfPK2",
      "Wendland C2 kernel: src/shared/kernels/kernel_wendland_c2.cpp",
      "hourglass penalty xi G (v~_ij . e_ij) e_ij |W'| / r: continuum_integration.cpp (mfstab's "
      "total-Lagrangian displacement form: src/mfstab/pair_penalty.hpp)"};
  s.differences = {
      "material: St Venant-Kirchhoff of E, nu (SPHinXsys's LinearElasticSolid/"
      "SaintVenantKirchhoffSolid PK2 from the Green strain, as recalled, not re-checked)",
      "the pair damping of Integration1stHalfPK2 (numerical_dissipation_factor 0.25) is not "
      "analysed: it makes the problem quadratic (left out)",
      "xi: SPHinXsys integrates GNOG's velocity penalty in time in its updated-Lagrangian "
      "solids; mfstab takes its total-Lagrangian displacement form, weight at the reference R",
      "the B-matrix's Tikhonov blending (alpha > 0 where det A is small) is not applied: on the "
      "periodic lattice A is regular",
      "2D plane strain only"};
  return s;
}

double parse_value(const std::string& scheme, const std::string& name, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v))
    throw InvalidInput("--set " + name + "=" + text + ": " + scheme + "'s " + name +
                       " must be a finite number");
  return v;
}

} // namespace

const std::vector<TotalLagrangianScheme>& total_lagrangian_schemes() {
  static const std::vector<TotalLagrangianScheme> schemes{lammps_tlsph(), sphinxsys_tl()};
  return schemes;
}

const TotalLagrangianScheme* find_total_lagrangian_scheme(const std::string& name) {
  for (const TotalLagrangianScheme& s : total_lagrangian_schemes())
    if (s.name == name) return &s;
  return nullptr;
}

std::string all_scheme_names() {
  std::string names;
  for (const RateScheme& s : rate_schemes())
    names += (names.empty() ? "" : " | ") + s.name;
  for (const TotalLagrangianScheme& s : total_lagrangian_schemes())
    names += " | " + s.name;
  return names;
}

void require_known_scheme(const std::string& name) {
  if (find_total_lagrangian_scheme(name)) return;
  for (const RateScheme& s : rate_schemes())
    if (s.name == name) return;
  throw InvalidInput("--scheme '" + name + "': allowed " + all_scheme_names());
}

TotalLagrangianSetting total_lagrangian_setting(const TotalLagrangianScheme& scheme,
                                                const std::vector<std::string>& assignments) {
  std::map<std::string, double> v;
  for (const TotalLagrangianParameter& p : scheme.parameters)
    v[p.text.name] = p.value;
  bool h_given = false;
  for (const std::string& a : assignments) {
    const std::size_t eq = a.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == a.size())
      throw InvalidInput("--set '" + a + "': allowed NAME=VALUE");
    const std::string name = a.substr(0, eq);
    const TotalLagrangianParameter* p = nullptr;
    std::string allowed;
    for (const TotalLagrangianParameter& q : scheme.parameters) {
      allowed += (allowed.empty() ? "" : ", ") + q.text.name;
      if (q.text.name == name) p = &q;
    }
    if (!p)
      throw InvalidInput("--set " + name + ": " + scheme.name + " has no parameter '" + name +
                         "'; allowed " + allowed);
    const double value = parse_value(scheme.name, name, a.substr(eq + 1));
    if (!p->allowed.contains(value))
      throw InvalidInput("--set " + name + "=" + a.substr(eq + 1) + ": " + scheme.name + "'s " +
                         name + " allowed " + p->allowed.text());
    v[name] = value;
    h_given = h_given || name == "h";
  }
  TotalLagrangianSetting out;
  DiscretisationSpec& s = out.spec;
  s.dim = 2;
  s.integration = Integration::nodal;
  s.kernel.gradient = GradientKind::corrected;
  s.spacing = v["dx"];
  s.density = v["rho0"];
  if (scheme.name == "lammps-smd-tlsph") {
    s.kernel.weight = WeightKind::spiky;
    s.kernel.support_ratio = (h_given ? v["h"] : 2.01 * v["dx"]) / v["dx"]; // h: support radius
    s.kernel.pair_penalty = {PairPenaltyKind::lammps, v["hg"]};
  } else {
    s.kernel.weight = WeightKind::wendland_c2;
    s.kernel.support_ratio = 2.0 * v["hdx"]; // support 2h
    s.kernel.pair_penalty = {PairPenaltyKind::sphinxsys, v["xi"]};
  }
  s.validate();
  const double E = v["E"], nu = v["nu"];
  out.material =
      StVenantKirchhoff{E / (2.0 * (1.0 + nu)), E * nu / ((1.0 + nu) * (1.0 - 2.0 * nu))};
  return out;
}

std::string total_lagrangian_help(const TotalLagrangianScheme& scheme) {
  std::ostringstream o;
  o << scheme.name << ": " << scheme.summary
    << "\nparameters (--set NAME=VALUE, the code's names):\n";
  for (const TotalLagrangianParameter& p : scheme.parameters)
    o << "  " << p.text.name << " = " << p.text.default_value << "  " << p.text.meaning << ", "
      << p.allowed.text() << "  [" << p.text.source << "]\n";
  o << "formulas, as the code implements them:\n";
  for (const std::string& f : scheme.formulas)
    o << "  " << f << "\n";
  o << "where mfstab differs:\n";
  for (const std::string& d : scheme.differences)
    o << "  - " << d << "\n";
  return o.str();
}

} // namespace mfstab
