// mfstab point: one state's verdict, critical mode, the F its quadrature points carry, and (2D)
// the dispersion branches along G-X-M-Y-G. Any plane F (stretches, shear, rotation, --F) or, with
// --dimension 3, any 3 x 3 F on a cubic or tetrahedral lattice.
#include "command.hpp"
#include "options.hpp"
#include "output.hpp"
#include "plots.hpp"
#include "point_j2.hpp"
#include "point_time_step.hpp"
#include "scheme_point.hpp"

#include "mfstab/audit.hpp"
#include "mfstab/band_path.hpp"

#include "mfstab/timing.hpp"

#include <chrono>
#include <iostream>
#include <sstream>

namespace mfstab::cli {

namespace {

class PointCommand : public Command {
public:
  PointCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("point", "dispersion branches of one state along G-X-M-Y-G, "
                                            "its verdict and critical mode"),
                inv) {
    add_method_options(*app_, method_);
    add_state_options(*app_, state_);
    add_j2_state_options(*app_, j2_);
    dimension_.add(*app_);
    path_points_.add(*app_);
    app_->add_option("--output", output_, "CSV file of the branches (optional)");
    app_->add_option("--plot", plot_,
                     "file stem for a PNG and SVG plot of the branches (optional)");
    app_->add_option("--fail-on", fail_on_,
                     "exit with code 4 when the discretisation is unstable (unstable) or also "
                     "neutral (neutral) at a state where the material is stable");
    add_scheme_options(*app_, scheme_);
  }

  int run() override {
    check_scheme_options(*app_, scheme_);
    if (!scheme_.scheme.empty()) return run_scheme();
    parse_enum<FailOn>(fail_on_, "--fail-on"); // a bad value is refused before any work
    const MaterialKind kind = method_.material.choice(option::material, MaterialKind::paper);
    refuse_j2_options_unless_j2(*app_, to_string(kind));
    if (kind == MaterialKind::j2) {
      if (!plot_.empty())
        throw InvalidInput("--plot with --material j2: the branch plot is of one tangent; use "
                           "--output for the record of both verdicts");
      if (scheme_.dt > 0.0)
        throw InvalidInput("--dt with --material j2: the critical step is reported for the "
                           "elastic materials (a J2 state has two tangents)");
      return run_j2_point(method_, state_, j2_, dimension_.value(), fail_on_, output_, invocation_);
    }
    if (dimension_.value() == 3) return run_3d();
    const DiscretisationSpec spec = method_.disc.to_spec(2);
    const Material material = method_.material.to_material();
    const StabilityOptions options = method_.analysis.to_options();
    const int path_points = path_points_.value();
    const Mat<2> F = state_.to_F();
    const StateAnalyser<2> analyser(spec, material, options);
    const StateResult<2> res = analyser.analyse(F);
    const StateResult<2> ex = exact_state<2>(material, spec.density, F, options.zero_tolerance);
    // what the quadrature points carry (differs from F for uncorrected gradients)
    std::vector<CellPointState<2>> points;
    if (res.verdict != Verdict::degenerate) points = cell_point_states<2>(spec, material, F);
    print_state(F, res, ex, points, spec);
    const nlohmann::json time_step = report_leapfrog_step<2>(res, scheme_.dt);
    const int code = gate(res.verdict, ex.verdict);
    if (output_.empty() && plot_.empty()) return code;
    const bool degenerate = res.verdict == Verdict::degenerate; // no branches: the record says why
    const BandPath path = degenerate ? BandPath{} : band_path(analyser, F, path_points);
    std::ostringstream csv;
    csv << "s,k1,k2,omega2_1,omega2_2,omega2_1_imag,omega2_2_imag,growth_rate\n";
    for (const BandSample& b : path.samples)
      csv << fmt(b.s) << ',' << fmt(b.k(0)) << ',' << fmt(b.k(1)) << ',' << fmt(b.omega2[0].real())
          << ',' << fmt(b.omega2[1].real()) << ',' << fmt(b.omega2[0].imag()) << ','
          << fmt(b.omega2[1].imag()) << ',' << fmt(b.growth) << '\n';
    const std::string csv_path = output_.empty() ? plot_ + ".csv" : output_;
    write_file_atomically(csv_path, csv.str());
    nlohmann::json j = provenance(invocation_.argc, invocation_.argv);
    j["what"] = "dispersion branches along G-X-M-Y-G";
    j["discretisation"] = to_json(spec);
    j["material"] = to_json(material);
    j["analysis"] = to_json(options);
    j["state"] = {{"F", matrix_json(F)}, {"lambda3", 1.0}};
    j["quadrature_points_carry"] = carried_json(points, spec.spacing);
    j["verdict"] = to_string(res.verdict);
    j["growth_rate_per_s"] = res.growth_rate;
    j["critical_k_rad_per_m"] = {res.k_critical(0), res.k_critical(1)};
    state_json<2>(j, res, ex, spec);
    j["time_step"] = time_step;
    j["columns"] = {
        {{"name", "s"}, {"unit", "pi/h"}, {"meaning", "arc length along the path"}},
        {{"name", "k1"}, {"unit", "rad/m"}, {"meaning", "wave vector"}},
        {{"name", "k2"}, {"unit", "rad/m"}, {"meaning", "wave vector"}},
        {{"name", "omega2_1"}, {"unit", "rad^2/s^2"}, {"meaning", "Re omega^2, branch 1 (lower)"}},
        {{"name", "omega2_2"}, {"unit", "rad^2/s^2"}, {"meaning", "Re omega^2, branch 2"}},
        {{"name", "omega2_1_imag"}, {"unit", "rad^2/s^2"}, {"meaning", "Im omega^2, branch 1"}},
        {{"name", "omega2_2_imag"}, {"unit", "rad^2/s^2"}, {"meaning", "Im omega^2, branch 2"}},
        {{"name", "growth_rate"},
         {"unit", "1/s"},
         {"meaning", "max Im omega of the two branches"}}};
    write_file_atomically(csv_path + ".json", j.dump(2) + "\n");
    std::cout << "wrote " << csv_path << (degenerate ? " (no branches: degenerate)" : "") << ", "
              << csv_path << ".json\n";
    if (!plot_.empty() && !degenerate) {
      figures::plot_dispersion_branches(
          csv_path,
          to_string(spec.kernel.frame) + " kernel, " + to_string(spec.integration) +
              ", F = " + matrix_text(F) + ": " + to_string(res.verdict),
          path.ticks, plot_);
      std::cout << "wrote " << plot_ << ".png, " << plot_ << ".svg\n";
    }
    return code;
  }

private:
  MethodOptions method_;
  SchemePointOptions scheme_;

  int run_scheme() {
    scheme_.output = output_;
    const StabilityOptions analysis = method_.analysis.to_options();
    scheme_.k_samples = analysis.k_samples;
    scheme_.zero_tolerance = analysis.zero_tolerance;
    scheme_.refine = analysis.refine;
    return run_scheme_point(scheme_, state_.to_F(), invocation_);
  }
  StateOptions state_;
  J2StateOptions j2_;
  std::string fail_on_ = "never";

  /// 0, or audit_failure_exit_code when --fail-on is set and the state fails it (said on stderr).
  int gate(Verdict method, Verdict material) const {
    const FailOn f = parse_enum<FailOn>(fail_on_, "--fail-on");
    AuditedState s;
    s.verdict = method;
    s.material = material;
    if (!fails(s, f)) return 0;
    std::cerr << "mfstab: --fail-on " << fail_on_ << ": the discretisation is " << to_string(method)
              << " where the material is " << to_string(material) << "\n";
    return audit_failure_exit_code;
  }
  DimensionOption dimension_;
  PathPointsOption path_points_;
  std::string output_, plot_;

  template <int dim>
  static std::string vector_text(const Vec<dim>& v) {
    std::string t = "(";
    for (int a = 0; a < dim; ++a)
      t += (a ? ", " : "") + fmt(v(a));
    return t + ")";
  }
  /// [[row 1], [row 2], ...]
  template <int dim>
  static std::string matrix_text(const Mat<dim>& M) {
    std::string t = "[";
    for (int i = 0; i < dim; ++i) {
      std::string row = vector_text<dim>(M.row(i).transpose());
      t += (i ? ", [" : "[") + row.substr(1, row.size() - 2) + "]";
    }
    return t + "]";
  }
  template <int dim>
  static nlohmann::json matrix_json(const Mat<dim>& M) {
    nlohmann::json j = nlohmann::json::array();
    for (int i = 0; i < dim; ++i) {
      nlohmann::json row = nlohmann::json::array();
      for (int k = 0; k < dim; ++k)
        row.push_back(M(i, k));
      j.push_back(row);
    }
    return j;
  }
  template <int dim>
  static nlohmann::json carried_json(const std::vector<CellPointState<dim>>& points, double h) {
    nlohmann::json j = nlohmann::json::array();
    for (const CellPointState<dim>& p : points) {
      nlohmann::json X = nlohmann::json::array();
      for (int a = 0; a < dim; ++a)
        X.push_back(p.X(a) / h);
      j.push_back({{"kind", p.stress_point ? "stress point" : "particle"},
                   {"X_over_h", X},
                   {"F", matrix_json<dim>(p.F)}});
    }
    return j;
  }
  // What point prints besides the verdict, growth rate and critical k: the rest of the record.
  template <int dim>
  static void state_json(nlohmann::json& j, const StateResult<dim>& res, const StateResult<dim>& ex,
                         const DiscretisationSpec& spec) {
    if (res.verdict == Verdict::degenerate) j["reason"] = res.reason;
    j["min_normalised"] = res.min_normalised;
    j["min_omega2_rad2_per_s2"] = res.min_omega2;
    j["max_omega_rad_per_s"] = res.max_omega;
    nlohmann::json kh = nlohmann::json::array(), pol = nlohmann::json::array();
    for (int a = 0; a < dim; ++a) {
      kh.push_back(res.k_critical(a) * spec.spacing / M_PI);
      pol.push_back({res.polarisation(a).real(), res.polarisation(a).imag()});
    }
    j["critical_k_pi_over_h"] = kh;
    j["polarisation"] = pol;
    j["polarisation_note"] = "[re, im] per component, unit norm";
    j["material_verdict"] = to_string(ex.verdict);
    j["material_min_Q_over_mu0"] = ex.min_normalised;
    // whose instability: the material's own (loss of ellipticity) or the discretisation's alone
    j["instability_of"] = ex.verdict == Verdict::unstable    ? "material"
                          : res.verdict == Verdict::unstable ? "method"
                                                             : "none";
  }
  template <int dim>
  static void print_carried(const std::vector<CellPointState<dim>>& points, double h) {
    for (const CellPointState<dim>& p : points)
      std::cout << (p.stress_point ? "stress point" : "particle")
                << " at X/h = " << vector_text<dim>(Vec<dim>(p.X / h))
                << ": F_q = " << matrix_text<dim>(p.F) << "\n";
  }

  // The 3D state: verdict, growth, critical k, polarisation, the points' F_q, the material; JSON
  // with --output (the branch path G-X-M-Y-G is the 2D one: no branches in 3D).
  int run_3d() const {
    const DiscretisationSpec spec = method_.disc.to_spec(3);
    const Material material = method_.material.to_material();
    const StabilityOptions options = method_.analysis.to_options();
    if (!plot_.empty())
      throw InvalidInput("--plot draws the 2D branch path: not with --dimension 3 (use --output "
                         "for the JSON record)");
    const Mat<3> F = state_.to_F3();
    const auto t0 = std::chrono::steady_clock::now();
    const StateAnalyser<3> analyser(spec, material, options);
    const StateResult<3> res = analyser.analyse(F);
    const double seconds = seconds_since(t0);
    const StateResult<3> ex = exact_state<3>(material, spec.density, F, options.zero_tolerance);
    std::cout << "state F = " << matrix_text<3>(F) << " (3D, " << to_string(spec.arrangement)
              << " lattice)\nverdict: " << to_string(res.verdict) << "\n";
    std::vector<CellPointState<3>> points;
    if (res.verdict == Verdict::degenerate) {
      std::cout << "reason: " << res.reason << "\n";
    } else {
      std::cout << "min Re(mu)/(mu0 V0 |k|^2) = " << fmt(res.min_normalised)
                << "\ngrowth rate Im(omega) = " << fmt(res.growth_rate) << " 1/s"
                << "\ncritical k = " << vector_text<3>(res.k_critical)
                << " rad/m = " << vector_text<3>(Vec<3>(res.k_critical * spec.spacing / M_PI))
                << " pi/h"
                << "\npolarisation |g| components = "
                << vector_text<3>(Vec<3>(res.polarisation.cwiseAbs())) << "\n";
      points = cell_point_states<3>(spec, material, F);
      print_carried<3>(points, spec.spacing);
    }
    std::cout << "exact material: " << to_string(ex.verdict)
              << " (min Q / mu0 = " << fmt(ex.min_normalised) << ")\n"
              << "analysed in " << fmt(seconds) << " s (" << analyser.samples().size()
              << " wave vectors sampled)\n";
    const nlohmann::json time_step = report_leapfrog_step<3>(res, scheme_.dt);
    const int code = gate(res.verdict, ex.verdict);
    if (output_.empty()) return code;
    nlohmann::json j = provenance(invocation_.argc, invocation_.argv);
    j["what"] = "3D state analysis";
    j["discretisation"] = to_json(spec);
    j["material"] = to_json(material);
    j["analysis"] = to_json(options);
    j["state"] = {{"F", matrix_json<3>(F)}};
    j["verdict"] = to_string(res.verdict);
    j["reason"] = res.reason;
    j["growth_rate_per_s"] = res.growth_rate;
    j["min_normalised"] = res.min_normalised;
    j["critical_k_rad_per_m"] = {res.k_critical(0), res.k_critical(1), res.k_critical(2)};
    j["quadrature_points_carry"] = carried_json<3>(points, spec.spacing);
    state_json<3>(j, res, ex, spec);
    j["time_step"] = time_step;
    j["seconds"] = seconds;
    j["wave_vectors_sampled"] = analyser.samples().size();
    write_file_atomically(output_, j.dump(2) + "\n");
    std::cout << "wrote " << output_ << "\n";
    return code;
  }

  void print_state(const Mat<2>& F, const StateResult<2>& res, const StateResult<2>& ex,
                   const std::vector<CellPointState<2>>& points,
                   const DiscretisationSpec& spec) const {
    std::cout << "state F = " << matrix_text<2>(F) << ", lambda3 = 1\n"
              << "verdict: " << to_string(res.verdict) << "\n";
    if (res.verdict == Verdict::degenerate)
      std::cout << "reason: " << res.reason << "\n";
    else
      std::cout << "min Re(mu)/(mu0 V0 |k|^2) = " << fmt(res.min_normalised)
                << "\nmin omega^2 = " << fmt(res.min_omega2) << " rad^2/s^2"
                << "\ngrowth rate Im(omega) = " << fmt(res.growth_rate) << " 1/s"
                << (res.max_omega > 0 ? " (" + fmt(res.growth_rate / res.max_omega) +
                                            " of max omega " + fmt(res.max_omega) + " rad/s)"
                                      : "")
                << "\ncritical k = (" << fmt(res.k_critical(0)) << ", " << fmt(res.k_critical(1))
                << ") rad/m = (" << fmt(res.k_critical(0) * spec.spacing / M_PI) << ", "
                << fmt(res.k_critical(1) * spec.spacing / M_PI) << ") pi/h"
                << "\npolarisation g = (" << fmt(res.polarisation(0).real())
                << (res.polarisation(0).imag() >= 0 ? "+" : "") << fmt(res.polarisation(0).imag())
                << "i, " << fmt(res.polarisation(1).real())
                << (res.polarisation(1).imag() >= 0 ? "+" : "") << fmt(res.polarisation(1).imag())
                << "i)\n";
    print_carried<2>(points, spec.spacing);
    std::cout << "exact material: " << to_string(ex.verdict)
              << " (min Q / mu0 = " << fmt(ex.min_normalised) << ")\n";
    if (ex.verdict == Verdict::unstable)
      std::cout << "so: the material itself is unstable here (loss of strong ellipticity)\n";
    else if (res.verdict == Verdict::unstable)
      std::cout << "so: an instability of the discretisation alone (the material is stable)\n";
  }
};

} // namespace

std::unique_ptr<Command> add_point_command(CLI::App& app, Invocation inv) {
  return std::make_unique<PointCommand>(app, inv);
}

} // namespace mfstab::cli
