// mfstab point: one state's verdict, critical mode and dispersion branches along G-X-M-Y-G.
#include "command.hpp"
#include "options.hpp"
#include "output.hpp"
#include "plots.hpp"

#include "mfstab/band_path.hpp"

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
    app_->add_option("--lambda1", l1_, "stretch lambda1")->capture_default_str();
    app_->add_option("--lambda2", l2_, "stretch lambda2")->capture_default_str();
    app_->add_option("--points-per-leg", path_points_, "samples per leg of the path")
        ->capture_default_str();
    app_->add_option("--output", output_, "CSV file of the branches (optional)");
    app_->add_option("--plot", plot_,
                     "file stem for a PNG and SVG plot of the branches (optional)");
  }

  int run() override {
    const DiscretisationSpec spec = method_.disc.to_spec(2);
    const Material material = method_.material.to_material();
    const StabilityOptions options = method_.analysis.to_options();
    if (!(l1_ > 0.0) || !(l2_ > 0.0))
      throw InvalidInput("stretches (" + num(l1_) + ", " + num(l2_) + "): must be positive");
    if (path_points_ < 2 || path_points_ > 100000)
      throw InvalidInput("--points-per-leg = " + std::to_string(path_points_) +
                         ": allowed 2 to 100000");
    const Mat<2> F = plane_stretch(l1_, l2_);
    const StateAnalyser<2> analyser(spec, material, options);
    const StateResult<2> res = analyser.analyse(F);
    const StateResult<2> ex = exact_state<2>(material, spec.density, F, options.zero_tolerance);
    print_state(res, ex, spec);
    if (res.verdict == Verdict::degenerate || (output_.empty() && plot_.empty())) return 0;

    const BandPath path = band_path(analyser, F, path_points_);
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
    j["state"] = {{"lambda1", l1_}, {"lambda2", l2_}, {"lambda3", 1.0}};
    j["verdict"] = to_string(res.verdict);
    j["growth_rate_per_s"] = res.growth_rate;
    j["critical_k_rad_per_m"] = {res.k_critical(0), res.k_critical(1)};
    write_file_atomically(csv_path + ".json", j.dump(2) + "\n");
    std::cout << "wrote " << csv_path << "\n";
    if (!plot_.empty()) {
      figures::plot_dispersion_branches(
          csv_path,
          to_string(spec.kernel.frame) + " kernel, " + to_string(spec.integration) +
              ", lambda = (" + fmt(l1_) + ", " + fmt(l2_) + "): " + to_string(res.verdict),
          path.ticks, plot_);
      std::cout << "wrote " << plot_ << ".png, " << plot_ << ".svg\n";
    }
    return 0;
  }

private:
  MethodOptions method_;
  double l1_ = 1.0, l2_ = 1.0;
  int path_points_ = 60;
  std::string output_, plot_;

  void print_state(const StateResult<2>& res, const StateResult<2>& ex,
                   const DiscretisationSpec& spec) const {
    std::cout << "state lambda1 = " << l1_ << ", lambda2 = " << l2_ << ", lambda3 = 1\n"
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
    std::cout << "exact material: " << to_string(ex.verdict)
              << " (min Q / mu0 = " << fmt(ex.min_normalised) << ")\n";
  }
};

} // namespace

std::unique_ptr<Command> add_point_command(CLI::App& app, Invocation inv) {
  return std::make_unique<PointCommand>(app, inv);
}

} // namespace mfstab::cli
