// `mfstab point|map --scheme lammps-smd-tlsph|sphinxsys-tl [--set NAME=VALUE ...]`: the
// total-Lagrangian presets (src/mfstab/tl_scheme.hpp) as mfstab's own discretisation (Lagrangian
// kernel, nodal, corrected, with the pair penalty of pair_penalty.hpp), analysed by AD of the one
// internal force: the zone verdict, the zone-boundary modes, the material's own verdict; a map of
// the stretches with the exact material domain.
#include "scheme_presets.hpp"

#include "map_runs.hpp"
#include "options.hpp"
#include "output.hpp"

#include "mfstab/dispersion.hpp"
#include "mfstab/map_job.hpp"
#include "mfstab/stability.hpp"

#include <iostream>

namespace mfstab::cli {

namespace {

std::string matrix_text(const Mat<2>& F) {
  return "[[" + fmt(F(0, 0)) + ", " + fmt(F(0, 1)) + "], [" + fmt(F(1, 0)) + ", " + fmt(F(1, 1)) +
         "]]";
}
nlohmann::json matrix_json(const Mat<2>& F) {
  return {{F(0, 0), F(0, 1)}, {F(1, 0), F(1, 1)}};
}

StabilityOptions preset_options(const SchemePointOptions& o) {
  StabilityOptions options;
  options.k_samples = o.k_samples;
  options.zero_tolerance = o.zero_tolerance;
  options.refine = o.refine;
  options.validate();
  return options;
}

struct ZoneMode {
  std::string name;
  Vec<2> xi;                      // k dx / pi
  std::array<double, 2> omega2{}; // eigenvalues of D / (rho0 V0), rad^2/s^2, ascending
};

std::vector<ZoneMode> zone_modes(const TotalLagrangianSetting& s, const Mat<2>& F) {
  // D(k) by AD of the internal force (stiffness_blocks), at the zone-boundary points
  const std::vector<StiffnessBlock<2>> blocks = stiffness_blocks<2>(s.spec, s.material, F);
  const double mass = particle_mass(s.spec);
  std::vector<ZoneMode> modes{
      {"(pi, 0)", Vec<2>(1, 0)}, {"(0, pi)", Vec<2>(0, 1)}, {"(pi, pi)", Vec<2>(1, 1)}};
  for (ZoneMode& m : modes) {
    const ComplexMat<2> D = dispersion_matrix<2>(blocks, m.xi * M_PI / s.spec.spacing);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2cd> e(D);
    m.omega2 = {e.eigenvalues()(0) / mass, e.eigenvalues()(1) / mass};
  }
  return modes;
}

nlohmann::json setting_json(const TotalLagrangianScheme& scheme, const SchemePointOptions& o,
                            const TotalLagrangianSetting& s) {
  nlohmann::json j;
  j["scheme"] = scheme.name;
  j["set"] = o.sets;
  // not "discretisation": the readers of that record do not know the pair penalty
  j["scheme_discretisation"] = to_json(s.spec);
  j["scheme_discretisation"]["pair_penalty"] = {
      {"kind", to_string(s.spec.kernel.pair_penalty.kind)},
      {"amplitude", s.spec.kernel.pair_penalty.amplitude}};
  j["material"] = to_json(s.material);
  return j;
}

void print_setting(const TotalLagrangianScheme& scheme, const TotalLagrangianSetting& s) {
  const DiscretisationSpec& d = s.spec;
  std::cout << "scheme " << scheme.name << ": " << scheme.summary << "\n"
            << "as mfstab's discretisation: Lagrangian kernel, nodal, "
            << to_string(d.kernel.weight) << " weight, support R0 = " << fmt(d.kernel.support_ratio)
            << " dx (dx = " << fmt(d.spacing) << " m), corrected gradient, pair penalty "
            << to_string(d.kernel.pair_penalty.kind) << " " << fmt(d.kernel.pair_penalty.amplitude)
            << "; St Venant-Kirchhoff mu = " << fmt(shear_modulus(s.material))
            << " Pa, lambda = " << fmt(lame_lambda(s.material)) << " Pa, rho0 = " << fmt(d.density)
            << " kg/m^3 (plane strain)\n";
}

} // namespace

int run_preset_point(const SchemePointOptions& o, const TotalLagrangianScheme& scheme,
                     const Mat<2>& F, Invocation invocation) {
  const TotalLagrangianSetting s = total_lagrangian_setting(scheme, o.sets);
  const StabilityOptions options = preset_options(o);
  const StateAnalyser<2> analyser(s.spec, s.material, options);
  const StateResult<2> res = analyser.analyse(F);
  const StateResult<2> ex = exact_state<2>(s.material, s.spec.density, F, options.zero_tolerance);
  std::vector<ZoneMode> modes;
  if (res.verdict != Verdict::degenerate) modes = zone_modes(s, F);
  print_setting(scheme, s);
  std::cout << "state F = " << matrix_text(F) << "\nverdict: " << to_string(res.verdict)
            << (res.reason.empty() ? "" : " (" + res.reason + ")")
            << "; the material (acoustic tensor): " << to_string(ex.verdict) << "\n"
            << "min Re(mu)/s(k) = " << fmt(res.min_normalised)
            << ", growth rate = " << fmt(res.growth_rate) << " 1/s at k = ("
            << fmt(res.k_critical(0) * s.spec.spacing / M_PI) << ", "
            << fmt(res.k_critical(1) * s.spec.spacing / M_PI) << ") pi/dx\n"
            << "zone-boundary modes, omega^2 of both branches (rad^2/s^2):\n";
  for (const ZoneMode& m : modes)
    std::cout << "  " << m.name << ": " << fmt(m.omega2[0]) << ", " << fmt(m.omega2[1]) << "\n";
  if (o.output.empty()) return 0;
  nlohmann::json j = provenance(invocation.argc, invocation.argv);
  j.update(setting_json(scheme, o, s));
  j["what"] = "total-Lagrangian SPH scheme, one state";
  j["analysis"] = to_json(options);
  j["state"] = {{"F", matrix_json(F)}, {"lambda3", 1.0}};
  j["verdict"] = to_string(res.verdict);
  j["material_verdict"] = to_string(ex.verdict);
  j["min_normalised"] = res.min_normalised;
  j["growth_rate_per_s"] = res.growth_rate;
  j["critical_k_rad_per_m"] = {res.k_critical(0), res.k_critical(1)};
  for (const ZoneMode& m : modes)
    j["zone_modes_omega2_rad2_per_s2"][m.name] = {m.omega2[0], m.omega2[1]};
  write_file_atomically(o.output, j.dump(2) + "\n");
  std::cout << "wrote " << o.output << "\n";
  return 0;
}

int run_preset_map(const SchemePointOptions& o, const TotalLagrangianScheme& scheme,
                   const MapRequest& request, const std::string& csv, Invocation invocation) {
  const TotalLagrangianSetting s = total_lagrangian_setting(scheme, o.sets);
  const StabilityOptions options = preset_options(o);
  const MapRun r = run_map_with_progress(s.spec, s.material, options, request);
  nlohmann::json j = provenance(invocation.argc, invocation.argv);
  j.update(setting_json(scheme, o, s));
  j["what"] = "stable-domain map of a total-Lagrangian SPH scheme";
  j["analysis"] = to_json(options);
  j["grid"] = to_json(request);
  if (request.tile_count == 1) j["misclassified_area_vs_exact"] = r.area;
  j["seconds"] = r.seconds;
  write_map(csv, r.map, j);
  print_setting(scheme, s);
  std::cout << "map: " << r.map.states.size() << " states in " << fmt(r.seconds)
            << " s: " << r.map.count(Verdict::stable) << " stable, "
            << r.map.count(Verdict::neutral) << " neutral, " << r.map.count(Verdict::unstable)
            << " unstable, " << r.map.count(Verdict::degenerate) << " degenerate; "
            << r.map.boundary.size() << " boundary segments\n";
  if (request.tile_count == 1)
    std::cout << "misclassified area against the exact material domain: " << fmt(r.area) << "\n";
  std::cout << "wrote " << csv << ", " << boundary_path(csv) << ", " << csv << ".json\n";
  return 0;
}

std::string preset_footer() {
  std::string footer;
  for (const TotalLagrangianScheme& s : total_lagrangian_schemes())
    footer += "\n--scheme " + total_lagrangian_help(s);
  return footer;
}

} // namespace mfstab::cli
