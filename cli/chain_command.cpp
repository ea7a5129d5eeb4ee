// mfstab chain: a 1D chain's verdict, with Swegle's criterion as a cross-check.
#include "command.hpp"
#include "options.hpp"

#include "mfstab/input_checks.hpp"
#include "mfstab/swegle.hpp"

#include <iostream>

namespace mfstab::cli {

namespace {

class ChainCommand : public Command {
public:
  ChainCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("chain",
                                   "1D chain analysis with Swegle's criterion as a cross-check"),
                inv) {
    add_method_options(*app_, method_);
    app_->add_option("--stretch", stretch_, "uniaxial stretch of the chain")->capture_default_str();
  }

  int run() override {
    const DiscretisationSpec spec = method_.disc.to_spec(1);
    const Material material = method_.material.to_material();
    const StabilityOptions options = method_.analysis.to_options();
    require_stretch(stretch_, "--stretch");
    const StateResult<1> res =
        StateAnalyser<1>(spec, material, options).analyse(Mat<1>::Constant(stretch_));
    const SweglePrediction sw = swegle_check(spec, material, stretch_);
    std::cout << "chain: stretch " << stretch_ << ", " << to_string(spec.kernel.frame)
              << " kernel, " << to_string(spec.integration) << ", "
              << to_string(spec.kernel.gradient) << " gradient\n"
              << "verdict: " << to_string(res.verdict);
    if (res.verdict == Verdict::degenerate) std::cout << " (" << res.reason << ")";
    std::cout << "\nmin Re(mu)/(mu0 V0 k^2) = " << fmt(res.min_normalised) << ", growth rate "
              << fmt(res.growth_rate)
              << " 1/s at k h/pi = " << fmt(res.k_critical(0) * spec.spacing / M_PI)
              << "\nSwegle: sigma = " << fmt(sw.stress) << " Pa, W''(r/R0 = " << fmt(sw.q)
              << ") = " << fmt(sw.curvature) << ": stress term "
              << (sw.destabilising ? "destabilising" : "stabilising") << "\n";
    return 0;
  }

private:
  MethodOptions method_;
  double stretch_ = 1.0;
};

} // namespace

std::unique_ptr<Command> add_chain_command(CLI::App& app, Invocation inv) {
  return std::make_unique<ChainCommand>(app, inv);
}

} // namespace mfstab::cli
