#include "options.hpp"

#include "mfstab/scene_settings.hpp"

#include "mfstab/input_checks.hpp"

#include <cmath>
#include <sstream>
#include <variant>

namespace mfstab::cli {

DiscretisationSpec DiscretisationOptions::to_spec(int dim) const {
  DiscretisationSpec s;
  s.dim = dim;
  s.kernel.frame = kernel_frame_from_string(kernel);
  s.integration = integration_from_string(integration);
  s.arrangement = arrangement_from_string(arrangement);
  s.kernel.weight = weight_kind_from_string(weight);
  s.kernel.support_ratio = support;
  s.kernel.gradient = gradient_kind_from_string(gradient);
  s.kernel.eulerian_support = eulerian_support_from_string(eulerian_support);
  s.kernel.stabilisation = stabilisation;
  s.spacing = spacing;
  s.density = density;
  s.validate();
  return s;
}

Material MaterialOptions::to_material() const {
  return make_material(name, mu_mpa * 1e6, lambda_mpa * 1e6);
}

StabilityOptions AnalysisOptions::to_options() const {
  StabilityOptions o;
  o.k_samples = k_samples;
  o.zero_tolerance = zero_tolerance;
  o.imag_tolerance = imag_tolerance;
  o.refine = !no_refine;
  o.fast_path = !general_path;
  o.validate();
  return o;
}

void add_method_options(CLI::App& app, MethodOptions& o) {
  add_discretisation_options(app, o.disc);
  add_material_options(app, o.material);
  add_analysis_options(app, o.analysis);
}

void add_discretisation_options(CLI::App& app, DiscretisationOptions& o) {
  app.add_option("--kernel", o.kernel, "lagrangian (reference frame) | eulerian (current frame)")
      ->capture_default_str();
  app.add_option("--integration", o.integration, "nodal | stress-points")->capture_default_str();
  app.add_option("--arrangement", o.arrangement,
                 "centre (square lattice, cell-centre stress points) | triangles (finite-element "
                 "mapping on a triangulated lattice)")
      ->capture_default_str();
  app.add_option("--weight", o.weight, "quartic (eq. 4) | cubic | wendland-c2")
      ->capture_default_str();
  app.add_option("--support", o.support, "support ratio R0/h, in (1, 10]")->capture_default_str();
  app.add_option(
         "--gradient", o.gradient,
         "corrected | shepard (uncorrected Shepard) | sph (plain SPH sum, Lagrangian kernel)")
      ->capture_default_str();
  app.add_option("--eulerian-support", o.eulerian_support,
                 "Eulerian support R0 in the current frame: fixed | scaled (by det F^(1/2))")
      ->capture_default_str();
  app.add_option("--stabilisation", o.stabilisation,
                 "alpha of the non-affine stabilisation alpha G / R0^2 (Lagrangian kernel, "
                 "corrected gradients; 0 = off), in [0, 10]")
      ->capture_default_str();
  app.add_option("--spacing", o.spacing, "particle spacing h in m")->capture_default_str();
  app.add_option("--density", o.density, "reference density rho0 in kg/m^3")->capture_default_str();
}

double parse_number(const std::string& text, const std::string& name) {
  try {
    std::size_t end = 0;
    const double v = std::stod(text, &end);
    if (end != text.size()) throw std::invalid_argument("trailing");
    if (!std::isfinite(v)) throw std::invalid_argument("not finite");
    return v;
  } catch (const std::exception&) {
    throw InvalidInput(name + " = '" + text + "': expected one finite number");
  }
}

namespace {

// --rotation in degrees, checked, as radians.
double rotation_radians(double degrees) {
  if (!std::isfinite(degrees) || std::abs(degrees) > 360.0)
    throw InvalidInput("--rotation = " + num(degrees) + " degrees: allowed -360 to 360");
  return degrees * M_PI / 180.0;
}

constexpr const char* rotation_help =
    "angle of the stretch axes to the lattice axes, degrees (anticlockwise)";

} // namespace

MapRequest MapGridOptions::to_request() const {
  MapRequest r;
  r.axes = map_axes_from_string(axes);
  r.lambda1 = GridRange::parse(lambda1, "--lambda1");
  if (r.axes == MapAxes::stretches) {
    r.lambda2 = GridRange::parse(lambda2, "--lambda2");
  } else {
    r.lambda2 = GridRange::parse(gamma, "--gamma", false);
    // lambda2 is held: one value, or the default range taken as lambda2 = 1
    r.fixed_lambda2 = lambda2 == MapGridOptions{}.lambda2
                          ? 1.0
                          : require_stretch(parse_number(lambda2, "--lambda2"), "--lambda2");
  }
  r.rotation = rotation_radians(rotation_deg);
  r.lambda3 = require_stretch(lambda3, "--lambda3");
  r.boundary_tolerance = require_in(boundary_tolerance, 1e-15, 1.0, "--boundary-tolerance");
  r.threads = threads;
  r.validate();
  return r;
}

namespace {

std::vector<double> parse_list(const std::string& text, const std::string& name) {
  std::stringstream ss(text);
  std::string item;
  std::vector<double> v;
  while (std::getline(ss, item, ','))
    v.push_back(require_shear(parse_number(item, name + " entry"), name + " entry"));
  return v;
}

} // namespace

Mat<3> StateOptions::to_F3() const {
  Mat<3> M = Mat<3>::Zero();
  if (!F.empty()) {
    const std::vector<double> v = parse_list(F, "--F");
    if (v.size() != 9)
      throw InvalidInput("--F = '" + F + "': expected nine numbers F11,F12,F13,F21,...,F33 (3D)");
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        M(i, j) = v[3 * i + j];
  } else {
    require_stretch(lambda3, "--lambda3");
    M.topLeftCorner<2, 2>() =
        plane_state(require_stretch(lambda1, "--lambda1"), require_stretch(lambda2, "--lambda2"),
                    require_shear(shear, "--shear"), rotation_radians(rotation_deg));
    M(2, 2) = lambda3;
  }
  if (!(M.determinant() > 0.0))
    throw InvalidInput("--F = '" + F + "': det F = " + num(M.determinant()) + ", must be positive");
  return M;
}

Mat<2> StateOptions::to_F() const {
  if (lambda3 != 1.0)
    throw InvalidInput("--lambda3 = " + num(lambda3) +
                       " with a 2D analysis: plane strain has "
                       "lambda3 = 1 (use --dimension 3)");
  if (!F.empty()) {
    const std::vector<double> v = parse_list(F, "--F");
    if (v.size() != 4)
      throw InvalidInput("--F = '" + F + "': expected four numbers F11,F12,F21,F22 (2D)");
    Mat<2> M;
    M << v[0], v[1], v[2], v[3];
    if (!(M.determinant() > 0.0))
      throw InvalidInput("--F = '" + F + "': det F = " + num(M.determinant()) +
                         ", must be positive");
    return M;
  }
  return plane_state(require_stretch(lambda1, "--lambda1"), require_stretch(lambda2, "--lambda2"),
                     require_shear(shear, "--shear"), rotation_radians(rotation_deg));
}

void add_state_options(CLI::App& app, StateOptions& o) {
  app.add_option("--lambda1", o.lambda1, "stretch lambda1")->capture_default_str();
  app.add_option("--lambda2", o.lambda2, "stretch lambda2")->capture_default_str();
  app.add_option("--shear", o.shear, "simple shear gamma superposed on the stretch (F12)")
      ->capture_default_str();
  app.add_option("--rotation", o.rotation_deg, rotation_help)->capture_default_str();
  app.add_option("--lambda3", o.lambda3, "out-of-plane stretch (--dimension 3)")
      ->capture_default_str();
  app.add_option("--F", o.F,
                 "the full deformation gradient row by row: F11,F12,F21,F22 (2D) or nine numbers "
                 "(3D); replaces the stretches, shear and rotation");
}

void add_map_grid_options(CLI::App& app, MapGridOptions& o) {
  app.add_option("--axes", o.axes,
                 "lambda1:lambda2 (stretches) | lambda1:gamma (stretch against simple shear at "
                 "fixed --lambda2)")
      ->capture_default_str();
  app.add_option("--lambda1", o.lambda1, "stretch range lo:hi:n")->capture_default_str();
  app.add_option("--lambda2", o.lambda2,
                 "stretch range lo:hi:n (one value with --axes lambda1:gamma, default 1)")
      ->capture_default_str();
  app.add_option("--gamma", o.gamma, "shear range lo:hi:n (--axes lambda1:gamma)")
      ->capture_default_str();
  app.add_option("--rotation", o.rotation_deg, rotation_help)->capture_default_str();
  app.add_option("--lambda3", o.lambda3, "out-of-plane stretch of a 3D map (--dimension 3)")
      ->capture_default_str();
  app.add_option("--boundary-tolerance", o.boundary_tolerance, "bisection tolerance on lambda")
      ->capture_default_str();
  app.add_option("--threads", o.threads, "worker threads, 0 = all cores")->capture_default_str();
}

void add_material_options(CLI::App& app, MaterialOptions& o) {
  app.add_option(
         "--material", o.name,
         "paper (eq. 10: c1 = 0.1256, c2 = 0.01012, lambda = 10.12 MPa) | neo-hookean | stvk | "
         "hencky | j2 (mfstab point: a plastic state, see --plastic-strain) | "
         "cauchy-born-lj (LJ triangular lattice, eq. 13-14, 19; reduced units, lengths in sigma, "
         "stresses in epsilon/sigma^2) | cauchy-born-lj-chain (1D)")
      ->capture_default_str();
  app.add_option("--mu", o.mu_mpa, "shear modulus in MPa (neo-hookean, stvk)")
      ->capture_default_str();
  app.add_option("--lame-lambda", o.lambda_mpa, "Lame lambda in MPa (neo-hookean, stvk)")
      ->capture_default_str();
}

void add_analysis_options(CLI::App& app, AnalysisOptions& o) {
  app.add_option("--k-samples", o.k_samples, "Brillouin-zone samples per half axis")
      ->capture_default_str();
  app.add_option("--zero-tolerance", o.zero_tolerance,
                 "zero-mode tolerance on Re(mu) / (mu0 V0 |k|^2)")
      ->capture_default_str();
  app.add_option("--imag-tolerance", o.imag_tolerance, "tolerance on |Im(mu)| / (mu0 V0 |k|^2)")
      ->capture_default_str();
  app.add_flag("--no-refine", o.no_refine, "skip the local refinement in k");
  app.add_flag("--general-path", o.general_path,
               "use automatic differentiation and LAPACK also where closed forms exist");
}

nlohmann::json to_json(const DiscretisationSpec& s) {
  return discretisation_json(s);
}

nlohmann::json to_json(const Material& m) {
  nlohmann::json j{{"name", material_name(m)},
                   {"small_strain_shear_modulus_Pa", shear_modulus(m)},
                   {"small_strain_lame_lambda_Pa", lame_lambda(m)}};
  if (const auto* p = std::get_if<PaperHyperelastic>(&m))
    j["constants_Pa"] = {{"c1", p->c1}, {"c2", p->c2}, {"lambda", p->lambda}};
  if (const auto* cb = std::get_if<CauchyBornTriangular>(&m))
    j["reduced_lj"] = {{"epsilon", cb->potential.epsilon},
                       {"sigma", cb->potential.sigma},
                       {"cutoff", cb->potential.cutoff},
                       {"spacing", cb->spacing},
                       {"lattice", "triangular, bond along x"}};
  if (const auto* ch = std::get_if<CauchyBornChain>(&m))
    j["reduced_lj"] = {{"epsilon", ch->potential.epsilon},
                       {"sigma", ch->potential.sigma},
                       {"cutoff", ch->potential.cutoff},
                       {"spacing", ch->spacing}};
  return j;
}

nlohmann::json to_json(const StabilityOptions& o) {
  return {{"k_samples_per_half_axis", o.k_samples}, {"zero_tolerance", o.zero_tolerance},
          {"imag_tolerance", o.imag_tolerance},     {"refine", o.refine},
          {"refine_margin", o.refine_margin},       {"fast_path", o.fast_path},
          {"use_symmetry", o.use_symmetry}};
}

DiscretisationSpec spec_from_json(const nlohmann::json& j) {
  try {
    DiscretisationSpec s;
    s.dim = j.at("dim").get<int>();
    s.kernel.frame = kernel_frame_from_string(j.at("kernel").get<std::string>());
    s.integration = integration_from_string(j.at("integration").get<std::string>());
    s.arrangement = arrangement_from_string(j.at("arrangement").get<std::string>());
    s.kernel.weight = weight_kind_from_string(j.at("weight").get<std::string>());
    s.kernel.support_ratio = j.at("support_ratio").get<double>();
    s.kernel.gradient = gradient_kind_from_string(j.at("gradient").get<std::string>());
    s.kernel.eulerian_support =
        eulerian_support_from_string(j.at("eulerian_support").get<std::string>());
    s.kernel.stabilisation = j.value("stabilisation", 0.0); // absent in older sidecars: off
    s.spacing = j.at("spacing_m").get<double>();
    s.density = j.at("density_kg_m3").get<double>();
    s.validate();
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(std::string("sidecar 'discretisation' record: ") + e.what());
  }
}

Material material_from_json(const nlohmann::json& j) {
  try {
    return make_material(j.at("name").get<std::string>(),
                         j.at("small_strain_shear_modulus_Pa").get<double>(),
                         j.at("small_strain_lame_lambda_Pa").get<double>());
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(std::string("sidecar 'material' record: ") + e.what());
  }
}

StabilityOptions options_from_json(const nlohmann::json& j) {
  try {
    StabilityOptions o;
    o.k_samples = j.at("k_samples_per_half_axis").get<int>();
    o.zero_tolerance = j.at("zero_tolerance").get<double>();
    o.imag_tolerance = j.at("imag_tolerance").get<double>();
    o.refine = j.at("refine").get<bool>();
    o.refine_margin = j.at("refine_margin").get<double>();
    o.fast_path = j.at("fast_path").get<bool>();
    o.use_symmetry = j.at("use_symmetry").get<bool>();
    o.validate();
    return o;
  } catch (const nlohmann::json::exception& e) {
    throw InvalidInput(std::string("sidecar 'analysis' record: ") + e.what());
  }
}

} // namespace mfstab::cli
