// mfstab figure1: both panels of the paper's Figure 1, stable domains with stress points for the
// (a) Lagrangian and (b) Eulerian kernel against the exact material domain.
#include "command.hpp"
#include "map_runs.hpp"
#include "options.hpp"
#include "output.hpp"
#include "plots.hpp"

#include "mfstab/timing.hpp"

#include <filesystem>
#include <iostream>
#include <tuple>

namespace mfstab::cli {

namespace {

class Figure1Command : public Command {
public:
  Figure1Command(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("figure1",
                                   "both panels of the paper's Figure 1: stable domains "
                                   "with stress points, (a) Lagrangian, (b) Eulerian kernel"),
                inv) {
    add_method_options(*app_, method_);
    app_->add_option("--lambda1", lambda1_, "stretch range lo:hi (n from --resolution)")
        ->capture_default_str();
    app_->add_option("--output-dir", dir_, "folder for figures and data")->capture_default_str();
    app_->add_option("--resolution", resolution_,
                     "grid points per axis, exact and Lagrangian panels")
        ->capture_default_str();
    app_->add_option("--eulerian-resolution", eulerian_resolution_,
                     "grid points per axis, Eulerian panel")
        ->capture_default_str();
    app_->add_option("--boundary-tolerance", boundary_tolerance_, "bisection tolerance on lambda")
        ->capture_default_str();
    app_->add_option("--threads", threads_, "worker threads, 0 = all cores")->capture_default_str();
  }

  int run() override {
    // Figure 1 is both kernels with stress points: options that would change that are refused
    for (const char* name : {"--kernel", "--integration"})
      if (app_->get_option(name)->count() > 0)
        throw InvalidInput(std::string(name) + " = '" + app_->get_option(name)->as<std::string>() +
                           "': figure1 draws both kernels with stress points and takes neither "
                           "--kernel nor --integration (for one kernel or nodal integration: "
                           "mfstab map ... --plot STEM)");
    DiscretisationSpec spec = method_.disc.to_spec(2);
    spec.integration = Integration::stress_points;
    const Material material = method_.material.to_material();
    const StabilityOptions options = method_.analysis.to_options();
    if (resolution_ < 3 || resolution_ > 2001 || eulerian_resolution_ < 3 ||
        eulerian_resolution_ > 2001)
      throw InvalidInput("resolutions " + std::to_string(resolution_) + ", " +
                         std::to_string(eulerian_resolution_) + ": allowed 3 to 2001 per axis");
    GridRange range = GridRange::parse(lambda1_, "--lambda1");
    std::filesystem::create_directories(dir_ + "/data");
    const std::string data = dir_ + "/data/";
    auto request = [&](int n) {
      return square_request(range.lo, range.hi, n, boundary_tolerance_, threads_);
    };
    const auto t_all = Clock::now();
    nlohmann::json summary = provenance(invocation_.argc, invocation_.argv);
    summary["what"] = "paper Figure 1: stable domains with stress points";
    summary["material"] = to_json(material);
    summary["analysis"] = to_json(options);

    // Exact material domain at both resolutions (the Eulerian panel is compared on its own grid).
    for (const auto& [name, frame, n] :
         {std::tuple<std::string, KernelFrame, int>{"lagrangian", KernelFrame::lagrangian,
                                                    resolution_},
          {"eulerian", KernelFrame::eulerian, eulerian_resolution_}}) {
      DiscretisationSpec s = spec;
      s.kernel.frame = frame;
      const MapRun r = run_map_with_progress(s, material, options, request(n));
      const std::string exact_csv = data + "figure1_exact_" + std::to_string(n) + ".csv";
      const std::string csv = data + "figure1_" + name + ".csv";
      nlohmann::json j = summary;
      j["discretisation"] = to_json(s);
      j["grid"] = to_json(request(n));
      j["misclassified_area_vs_exact"] = r.area;
      j["seconds"] = r.seconds;
      write_map(csv, r.map, j);
      nlohmann::json je = summary;
      je["what"] = "exact material domain for Figure 1";
      je["grid"] = to_json(request(n));
      je["seconds"] = r.exact_seconds;
      je["columns"] = exact_columns(request(n));
      write_map(exact_csv, r.exact, je, exact_csv_header(request(n)));
      const std::string panel = name == "lagrangian" ? "a" : "b";
      figures::plot_stable_domain(
          {"Figure 1(" + panel + "): " + name + " kernel with stress points (" +
               to_string(s.arrangement) + ", " + to_string(s.kernel.weight) +
               ", R0/h = " + fmt(s.kernel.support_ratio) + ")",
           csv, boundary_path(csv), boundary_path(exact_csv), dir_ + "/figure1" + panel});
      summary["panels"][name] = {{"states", r.map.states.size()},
                                 {"seconds_method", r.seconds},
                                 {"seconds_exact", r.exact_seconds},
                                 {"misclassified_area_vs_exact", r.area},
                                 {"verdict_counts", verdict_counts(r.map)}};
      std::cout << "figure1(" << panel << ") " << name << ": " << n << " x " << n << " states in "
                << fmt(r.seconds) << " s (exact " << fmt(r.exact_seconds) << " s); "
                << r.map.count(Verdict::stable) << " stable, " << r.map.count(Verdict::neutral)
                << " neutral, " << r.map.count(Verdict::unstable) << " unstable, "
                << r.map.count(Verdict::degenerate) << " degenerate; misclassified area "
                << fmt(r.area) << "\n";
    }
    summary["seconds_total"] = seconds_since(t_all);
    write_file_atomically(dir_ + "/figure1.json", summary.dump(2) + "\n");
    // the paper's statements on Figure 1 beside ours, for `mfstab paper-table` (no timings in it,
    // so that a rerun leaves it unchanged)
    const double window =
        std::pow(request(resolution_).lambda1.hi - request(resolution_).lambda1.lo, 2);
    nlohmann::json rows = nlohmann::json::array();
    rows.push_back({{"quantity", "Figure 1(a): Lagrangian kernel, area misclassified against the "
                                 "material's own (exact) stable domain"},
                    {"unit", "lambda1 x lambda2"},
                    {"paper", 0.0},
                    {"ours", summary["panels"]["lagrangian"]["misclassified_area_vs_exact"]},
                    {"note", "paper: 'the Lagrangian kernel can exactly reproduce the material "
                             "instability'"}});
    rows.push_back(
        {{"quantity", "Figure 1(b): Eulerian kernel, share of the window misclassified"},
         {"unit", "fraction"},
         {"paper", nullptr},
         {"ours",
          summary["panels"]["eulerian"]["misclassified_area_vs_exact"].get<double>() / window},
         {"note", "paper: 'the Eulerian kernel severely distorts it' (qualitative)"}});
    std::filesystem::create_directories(dir_ + "/figure1");
    write_file_atomically(
        dir_ + "/figure1/paper_numbers.json",
        nlohmann::json{{"source", "Figure 1 (stable domains)"}, {"rows", rows}}.dump(2) + "\n");
    std::cout << "wrote " << dir_ << "/figure1a.png, figure1a.svg, figure1b.png, figure1b.svg in "
              << fmt(seconds_since(t_all)) << " s\n";
    return 0;
  }

private:
  MethodOptions method_;
  std::string lambda1_ = "0.5:3:51"; // its lo:hi (n from --resolution)
  std::string dir_ = "figures";
  int resolution_ = 201, eulerian_resolution_ = 201;
  double boundary_tolerance_ = 1e-3;
  int threads_ = 0;
};

} // namespace

std::unique_ptr<Command> add_figure1_command(CLI::App& app, Invocation inv) {
  return std::make_unique<Figure1Command>(app, inv);
}

} // namespace mfstab::cli
