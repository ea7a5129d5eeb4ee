// mfstab charts: speed against accuracy of the map and of the solver (charts.cpp).
#include "charts.hpp"
#include "command.hpp"

namespace mfstab::cli {

namespace {

class ChartsCommand : public Command {
public:
  ChartsCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand(
                    "charts", "speed against accuracy: boundary error and solver error against "
                              "CPU time, with Pareto fronts (figures/pareto_*.png|svg)"),
                inv) {
    app_->add_option("--output-dir", dir_, "folder for charts and data")->capture_default_str();
    app_->add_option("--threads", threads_, "worker threads, 0 = all cores")->capture_default_str();
    app_->add_flag("--quick", quick_, "fewer and smaller configurations");
  }

  int run() override {
    return run_charts(dir_, quick_, threads_, invocation_.argc, invocation_.argv);
  }

private:
  std::string dir_ = "figures";
  int threads_ = 0;
  bool quick_ = false;
};

} // namespace

std::unique_ptr<Command> add_charts_command(CLI::App& app, Invocation inv) {
  return std::make_unique<ChartsCommand>(app, inv);
}

} // namespace mfstab::cli
