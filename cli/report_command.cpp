// mfstab report: one self-contained HTML page of a map (mfstab map output): the states as a
// picture (hover: verdict, growth rate, critical k; click: the state's dispersion branches along
// G-X-M-Y-G), the method's and the exact material's boundaries. The branches are computed here
// for a subsample of the states and embedded; the page loads nothing (no network, script inline).
#include "command.hpp"
#include "map_runs.hpp"
#include "options.hpp"
#include "output.hpp"
#include "progress.hpp"
#include "report_page.hpp"

#include "mfstab/band_path.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

namespace mfstab::cli {

namespace {

class ReportCommand : public Command {
public:
  ReportCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("report",
                                   "an interactive HTML page of a map: hover a state for its "
                                   "verdict, click it for its dispersion branches"),
                inv) {
    app_->add_option("map", map_, "the map's CSV (with its .json sidecar and _boundary.csv)")
        ->required();
    app_->add_option("--output", output_, "the HTML file")->required();
    app_->add_option("--branch-states", branch_states_,
                     "at most this many states get their branches (an even subsample of the "
                     "grid; every state when the grid is smaller)")
        ->capture_default_str();
    app_->add_option("--points-per-leg", points_per_leg_, "branch samples per leg of the path")
        ->capture_default_str();
    app_->add_option("--threads", threads_, "worker threads, 0 = all cores")->capture_default_str();
  }

  int run() override {
    if (branch_states_ < 1 || branch_states_ > 100000)
      throw InvalidInput("--branch-states = " + std::to_string(branch_states_) +
                         ": allowed 1 to 100000");
    if (points_per_leg_ < 2 || points_per_leg_ > 1000)
      throw InvalidInput("--points-per-leg = " + std::to_string(points_per_leg_) +
                         ": allowed 2 to 1000");
    const LoadedMap m = load_map(map_, sidecar_readers(), threads_);
    if (m.spec.dim != 2)
      throw InvalidInput("map '" + map_ +
                         "' is 3D: the report draws the 2D branch path G-X-M-Y-G (2D maps only)");
    const MapRequest& r = m.map.request;
    const int n1 = r.lambda1.n, n2 = r.lambda2.n;
    nlohmann::json page;
    page["title"] = "mfstab report: " + map_;
    page["axes"] = {r.axis_name(0), r.axis_name(1)};
    page["lambda1"] = nlohmann::json::array();
    page["lambda2"] = nlohmann::json::array();
    for (int i = 0; i < n1; ++i)
      page["lambda1"].push_back(r.lambda1.value(i));
    for (int j = 0; j < n2; ++j)
      page["lambda2"].push_back(r.lambda2.value(j));
    page["states"] = read_rows(map_);
    page["discretisation"] = m.sidecar.at("discretisation");
    page["material"] = m.sidecar.at("material");
    page["source"] = {{"map", map_},
                      {"map_command_line", m.sidecar.value("command_line", "")},
                      {"report", provenance(invocation_.argc, invocation_.argv)}};
    page["boundary"] = read_segments(boundary_path(map_));
    const MapStates states = map_states(m.spec, m.material, m.options, r.lambda3);
    const StabilityMap exact = compute_map(r, states.exact);
    page["exact_boundary"] = nlohmann::json::array();
    for (const BoundarySegment& b : exact.boundary)
      page["exact_boundary"].push_back({b.a(0), b.a(1), b.b(0), b.b(1)});

    // the branches of every stride-th state in both directions
    const int stride = std::max(
        1, static_cast<int>(std::ceil(std::sqrt(double(n1) * n2 / branch_states_) - 1e-12)));
    std::vector<int> chosen;
    for (int j = 0; j < n2; j += stride)
      for (int i = 0; i < n1; i += stride)
        if (m.map.at(i, j).verdict != Verdict::degenerate) chosen.push_back(j * n1 + i);
    std::vector<BandPath> paths(chosen.size());
    const StateAnalyser<2> analyser(m.spec, m.material, m.options);
    Progress progress("report: branches", static_cast<long>(chosen.size()));
    parallel_for(static_cast<int>(chosen.size()), threads_, [&](int c) {
      const int i = chosen[c] % n1, j = chosen[c] / n1;
      try {
        paths[c] =
            band_path(analyser, r.state(r.lambda1.value(i), r.lambda2.value(j)), points_per_leg_);
      } catch (const DegenerateDiscretisation&) { // no branches: the page says so
      }
      progress.tick();
    });
    progress.finish();
    nlohmann::json branches = nlohmann::json::object();
    for (std::size_t c = 0; c < chosen.size(); ++c) {
      if (paths[c].samples.empty()) continue;
      nlohmann::json b = {{"s", nlohmann::json::array()},   {"re1", nlohmann::json::array()},
                          {"re2", nlohmann::json::array()}, {"im1", nlohmann::json::array()},
                          {"im2", nlohmann::json::array()}, {"growth", nlohmann::json::array()}};
      for (const BandSample& s : paths[c].samples) {
        b["s"].push_back(s.s);
        b["re1"].push_back(s.omega2[0].real());
        b["re2"].push_back(s.omega2[1].real());
        b["im1"].push_back(s.omega2[0].imag());
        b["im2"].push_back(s.omega2[1].imag());
        b["growth"].push_back(s.growth);
      }
      branches[std::to_string(chosen[c])] = b;
      if (!page.contains("ticks")) page["ticks"] = paths[c].ticks;
    }
    page["branches"] = branches;
    page["branch_stride"] = stride;
    page["points_per_leg"] = points_per_leg_;
    write_file_atomically(output_, report_page(page));
    std::cout << "report: " << n1 * n2 << " states, branches of " << branches.size()
              << " (the grid's states at stride " << stride << " per axis, degenerate ones "
              << "left out); wrote " << output_ << "\n";
    return 0;
  }

private:
  std::string map_, output_;
  int branch_states_ = 400, points_per_leg_ = 16, threads_ = 0;

  // [verdict, growth_rate, k1, k2, min_normalised, min_omega2] per CSV row, in grid order
  static nlohmann::json read_rows(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line); // the header, checked by load_map
    nlohmann::json rows = nlohmann::json::array();
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      std::vector<std::string> c;
      std::istringstream f(line);
      for (std::string x; std::getline(f, x, ',');)
        c.push_back(x);
      rows.push_back({c[2], std::stod(c[4]), std::stod(c[5]), std::stod(c[6]), std::stod(c[7]),
                      std::stod(c[3])});
    }
    return rows;
  }

  static nlohmann::json read_segments(const std::string& path) {
    nlohmann::json segs = nlohmann::json::array();
    std::ifstream in(path);
    if (!in) return segs; // a map written with --no-boundary
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      double v[4];
      if (std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3]) == 4)
        segs.push_back({v[0], v[1], v[2], v[3]});
    }
    return segs;
  }
};

} // namespace

std::unique_ptr<Command> add_report_command(CLI::App& app, Invocation inv) {
  return std::make_unique<ReportCommand>(app, inv);
}

} // namespace mfstab::cli
