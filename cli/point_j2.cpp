#include "point_j2.hpp"

#include "output.hpp"

#include "mfstab/io/atomic_file.hpp"
#include "mfstab/j2_state_analysis.hpp"
#include "mfstab/state_auditor.hpp"

#include <iostream>
#include <optional>
#include <sstream>

namespace mfstab::cli {

namespace {

std::vector<double> numbers(const std::string& text, const std::string& name, std::size_t n,
                            const std::string& expected) {
  std::stringstream ss(text);
  std::string item;
  std::vector<double> v;
  while (std::getline(ss, item, ','))
    v.push_back(parse_number(item, name + " entry"));
  if (v.size() != n) throw InvalidInput(name + " = '" + text + "': expected " + expected);
  return v;
}

Mat3 matrix9(const std::string& text, const std::string& name) {
  const std::vector<double> v = numbers(text, name, 9, "nine numbers, row by row");
  Mat3 M;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      M(i, j) = v[3 * i + j];
  return M;
}

nlohmann::json matrix_json(const Mat3& M) {
  nlohmann::json j = nlohmann::json::array();
  for (int i = 0; i < 3; ++i)
    j.push_back({M(i, 0), M(i, 1), M(i, 2)});
  return j;
}

template <int dim>
nlohmann::json verdict_json(const StateResult<dim>& method, const StateResult<dim>& material) {
  nlohmann::json k = nlohmann::json::array();
  for (int a = 0; a < dim; ++a)
    k.push_back(method.k_critical(a));
  return {{"verdict", to_string(method.verdict)},
          {"reason", method.reason},
          {"growth_rate_per_s", method.growth_rate},
          {"min_normalised", method.min_normalised},
          {"critical_k_rad_per_m", k},
          {"material_verdict", to_string(material.verdict)},
          {"material_min_Q_over_mu0", material.min_normalised},
          {"instability_of", material.verdict == Verdict::unstable ? "material"
                             : method.verdict == Verdict::unstable ? "method"
                                                                   : "none"}};
}

template <int dim>
void print_verdict(const std::string& title, const StateResult<dim>& method,
                   const StateResult<dim>& material, double h) {
  std::cout << title << ": " << to_string(method.verdict);
  if (method.verdict == Verdict::degenerate)
    std::cout << " (" << method.reason << ")";
  else
    std::cout << ", min Re(mu)/(mu0 V0 |k|^2) = " << fmt(method.min_normalised) << ", growth rate "
              << fmt(method.growth_rate)
              << " 1/s at k = " << format_point(Vec<dim>(method.k_critical * h / M_PI)) << " pi/h";
  std::cout << "\n  material (acoustic tensor of this tangent): " << to_string(material.verdict)
            << " (min Q / mu0 = " << fmt(material.min_normalised) << ")\n";
}

template <int dim>
int run(const MethodOptions& method, const Mat<dim>& F, const J2StateOptions& j2,
        const std::string& fail_on, const std::string& output, const Invocation& inv) {
  const DiscretisationSpec spec = method.disc.to_spec(dim);
  const StabilityOptions options = method.analysis.to_options();
  const J2Plasticity m = j2.to_plasticity();
  const J2State h = j2.to_history(embed_in_3d<dim, double>(F));
  const J2StateVerdicts<dim> v = analyse_j2_state<dim>(spec, m, F, h, options);
  std::cout << "J2 state: eps_p = " << fmt(h.eps_p)
            << ", trial f / sigma_y = " << fmt(v.pair.yield_function) << ": " << v.pair.position()
            << "\nvon Mises stress " << fmt(von_mises(v.pair.update.tau) / F.determinant())
            << " Pa, flow stress " << fmt(m.flow_stress(v.pair.update.state.eps_p)) << " Pa\n";
  print_verdict<dim>("plastic loading (consistent tangent)", v.loading, v.loading_material,
                     spec.spacing);
  print_verdict<dim>("elastic unloading (elastic tangent at b^e)", v.unloading,
                     v.unloading_material, spec.spacing);
  const FailOn f = parse_enum<FailOn>(fail_on, "--fail-on");
  int code = 0;
  for (const auto* r : {&v.loading, &v.unloading}) {
    AuditedState s;
    s.verdict = r->verdict;
    s.material = (r == &v.loading ? v.loading_material : v.unloading_material).verdict;
    if (fails(s, f)) code = audit_failure_exit_code;
  }
  if (!output.empty()) {
    nlohmann::json j = provenance(inv.argc, inv.argv);
    j["what"] = "J2 state analysis";
    j["discretisation"] = to_json(spec);
    j["j2_constants_Pa"] = {{"youngs_modulus", m.youngs_modulus},
                            {"poisson_ratio", m.poisson_ratio},
                            {"yield_stress", m.yield_stress},
                            {"hardening_modulus", m.hardening_modulus}};
    j["analysis"] = to_json(options);
    j["state"] = {{"F", matrix_json(embed_in_3d<dim, double>(F))},
                  {"plastic_metric_inverse", matrix_json(h.plastic_metric_inverse)},
                  {"eps_p", h.eps_p},
                  {"trial_yield_function_over_sigma_y", v.pair.yield_function},
                  {"position", v.pair.position()}};
    j["plastic_loading"] = verdict_json<dim>(v.loading, v.loading_material);
    j["elastic_unloading"] = verdict_json<dim>(v.unloading, v.unloading_material);
    write_file_atomically(output, j.dump(2) + "\n");
    std::cout << "wrote " << output << "\n";
  }
  return code;
}

} // namespace

J2Plasticity J2StateOptions::to_plasticity() const {
  const std::vector<double> c =
      numbers(constants, "--j2-constants", 4, "four numbers E,nu,sigma_y,H (MPa, -, MPa, MPa)");
  J2Plasticity m{c[0] * 1e6, c[1], c[2] * 1e6, c[3] * 1e6};
  m.validate();
  return m;
}

J2State J2StateOptions::to_history(const Mat3& F) const {
  std::optional<Mat3> metric, elastic;
  if (!plastic_metric.empty()) metric = matrix9(plastic_metric, "--plastic-metric");
  if (!elastic_strain.empty()) elastic = matrix9(elastic_strain, "--elastic-left-cauchy-green");
  return given_j2_history(F, plastic_strain, metric, elastic, "--plastic-metric",
                          "--elastic-left-cauchy-green");
}

void refuse_j2_options_unless_j2(const CLI::App& app, const std::string& material) {
  if (material == "j2") return;
  for (const char* name :
       {"--j2-constants", "--plastic-strain", "--plastic-metric", "--elastic-left-cauchy-green"})
    if (app.count(name) > 0)
      throw InvalidInput(std::string(name) + " with --material " + material +
                         ": a J2 state's option, allowed only with --material j2");
}

void add_j2_state_options(CLI::App& app, J2StateOptions& o) {
  app.add_option("--j2-constants", o.constants,
                 "with --material j2: E,nu,sigma_y,H (MPa, -, MPa, MPa; default copper)")
      ->capture_default_str();
  app.add_option("--plastic-strain", o.plastic_strain,
                 "with --material j2: equivalent plastic strain eps_p of the committed history "
                 "(>= 0)")
      ->capture_default_str();
  app.add_option("--plastic-metric", o.plastic_metric,
                 "with --material j2: the committed C^p^-1, nine numbers row by row (symmetric "
                 "positive definite, det 1; default I)");
  app.add_option("--elastic-left-cauchy-green", o.elastic_strain,
                 "with --material j2: the history as b^e = F C^p^-1 F^T instead, nine numbers "
                 "(det b^e = det F^2)");
}

int run_j2_point(const MethodOptions& method, const StateOptions& state, const J2StateOptions& j2,
                 int dimension, const std::string& fail_on, const std::string& output,
                 const Invocation& invocation) {
  if (dimension != 2 && dimension != 3)
    throw InvalidInput("--dimension = " + std::to_string(dimension) + ": allowed 2, 3");
  if (dimension == 3) return run<3>(method, state.to_F3(), j2, fail_on, output, invocation);
  return run<2>(method, state.to_F(), j2, fail_on, output, invocation);
}

} // namespace mfstab::cli
