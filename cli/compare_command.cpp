// mfstab compare: several maps of one grid and material (kernels, supports, weights, ...) against
// the exact material domain: a table of their misclassified areas and, with --plot, their
// boundaries overlaid on the exact domain with a legend.
#include "command.hpp"
#include "map_runs.hpp"
#include "options.hpp"
#include "output.hpp"
#include "plots.hpp"

#include <iostream>
#include <set>
#include <sstream>

namespace mfstab::cli {

namespace {

class CompareCommand : public Command {
public:
  CompareCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("compare",
                                   "compare maps of one grid and material (mfstab map outputs) "
                                   "with the exact material domain: misclassified areas, "
                                   "boundaries overlaid"),
                inv) {
    app_->add_option("maps", maps_,
                     "the maps' CSV files (each with its .json sidecar and _boundary.csv)")
        ->required();
    app_->add_option("--labels", labels_,
                     "legend labels, comma-separated, one per map (default: what differs "
                     "between the maps' discretisations)")
        ->delimiter(',');
    app_->add_option("--output", output_, "CSV table of the misclassified areas (optional)");
    app_->add_option("--plot", plot_,
                     "draw the overlay: STEM.png, STEM.svg, STEM.gp, STEM_exact.csv and "
                     "STEM_exact_boundary.csv");
    app_->add_option("--threads", threads_, "worker threads, 0 = all cores")->capture_default_str();
  }

  int run() override {
    if (!labels_.empty() && labels_.size() != maps_.size())
      throw InvalidInput("--labels: " + std::to_string(labels_.size()) + " labels for " +
                         std::to_string(maps_.size()) + " maps");
    std::vector<LoadedMap> maps;
    for (const std::string& m : maps_)
      maps.push_back(load_map(m, sidecar_readers(), threads_));
    const LoadedMap& first = maps.front();
    for (const LoadedMap& m : maps) {
      if (to_json(m.map.request) != to_json(first.map.request))
        throw InvalidInput("map '" + m.csv + "' has another grid than '" + first.csv +
                           "': compare maps of one grid");
      if (to_json(m.material) != to_json(first.material) || m.spec.density != first.spec.density)
        throw InvalidInput("map '" + m.csv + "' has another material or density than '" +
                           first.csv + "': their exact domains differ");
      if (m.spec.dim != first.spec.dim)
        throw InvalidInput("map '" + m.csv + "' is " + std::to_string(m.spec.dim) + "D, '" +
                           first.csv + "' " + std::to_string(first.spec.dim) + "D");
    }
    const MapStates states =
        map_states(first.spec, first.material, first.options, first.map.request.lambda3);
    const StabilityMap exact = compute_map(first.map.request, states.exact);
    const std::vector<std::string> labels = labels_.empty() ? derived_labels(maps) : labels_;

    std::ostringstream table;
    table << "map,label,misclassified_area,inside_states,exact_inside_states\n";
    int exact_inside = 0;
    for (const StateResult<2>& s : exact.states)
      exact_inside += in_stable_domain(s.verdict);
    std::cout << "compare: " << maps.size() << " maps of " << first.map.states.size()
              << " states against the exact material domain (" << exact_inside
              << " states inside)\n";
    for (std::size_t i = 0; i < maps.size(); ++i) {
      const double area = misclassified_area(maps[i].map, exact);
      int inside = 0;
      for (const StateResult<2>& s : maps[i].map.states)
        inside += in_stable_domain(s.verdict);
      table << csv_field(maps[i].csv) << ',' << csv_field(labels[i]) << ',' << fmt(area) << ','
            << inside << ',' << exact_inside << '\n';
      std::cout << "  " << labels[i] << " (" << maps[i].csv << "): misclassified area " << fmt(area)
                << " (" << first.map.request.axis_name(0) << " x " << first.map.request.axis_name(1)
                << " units), " << inside << " states inside\n";
    }
    if (!output_.empty()) {
      write_file_atomically(output_, table.str());
      std::cout << "wrote " << output_ << "\n";
    }
    if (!plot_.empty()) plot(maps, labels, exact);
    return 0;
  }

private:
  std::vector<std::string> maps_, labels_;
  std::string output_, plot_;
  int threads_ = 0;

  // a CSV field, quoted when it holds a comma or a quote
  static std::string csv_field(const std::string& v) {
    if (v.find_first_of(",\"") == std::string::npos) return v;
    std::string q = "\"";
    for (char c : v)
      q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  }

  // "kernel=eulerian, support_ratio=2.5" from the discretisation keys whose values differ.
  static std::vector<std::string> derived_labels(const std::vector<LoadedMap>& maps) {
    std::vector<std::string> labels(maps.size());
    const nlohmann::json first = to_json(maps.front().spec);
    for (const auto& [key, value] : first.items()) {
      std::set<std::string> values;
      for (const LoadedMap& m : maps)
        values.insert(to_json(m.spec).at(key).dump());
      if (values.size() < 2) continue;
      for (std::size_t i = 0; i < maps.size(); ++i) {
        const nlohmann::json v = to_json(maps[i].spec).at(key);
        const std::string name = key == "support_ratio"   ? "R0/h"
                                 : key == "spacing_m"     ? "h"
                                 : key == "density_kg_m3" ? "rho0"
                                                          : key;
        labels[i] += (labels[i].empty() ? "" : ", ") + name + " " +
                     (v.is_string() ? v.get<std::string>() : fmt(v.get<double>()));
      }
    }
    for (std::size_t i = 0; i < maps.size(); ++i)
      if (labels[i].empty()) labels[i] = maps[i].csv;
    return labels;
  }

  void plot(const std::vector<LoadedMap>& maps, const std::vector<std::string>& labels,
            const StabilityMap& exact) const {
    figures::OverlayPanel p;
    p.exact_csv = plot_ + "_exact.csv";
    p.exact_boundary_csv = exact.boundary.empty() ? "" : plot_ + "_exact_boundary.csv";
    write_file_atomically(p.exact_csv, map_csv(exact, exact_csv_header(exact.request)));
    if (!p.exact_boundary_csv.empty())
      write_file_atomically(p.exact_boundary_csv, boundary_csv(exact));
    for (std::size_t i = 0; i < maps.size(); ++i) // a map without a boundary draws no curve
      p.boundaries.push_back({labels[i], maps[i].sidecar.value("boundary_segments", 1) > 0
                                             ? boundary_path(maps[i].csv)
                                             : ""});
    const MapRequest& r = maps.front().map.request;
    p.title = "stable-domain boundaries against the exact material domain (" +
              material_name(maps.front().material) + ")";
    p.xlabel = "lambda_1";
    p.ylabel = r.axes == MapAxes::stretches ? "lambda_2" : "gamma (F_{12})";
    p.equal_aspect = r.axes == MapAxes::stretches;
    p.output_stem = plot_;
    figures::plot_boundary_overlay(p);
    std::cout << "wrote " << plot_ << ".png, " << plot_ << ".svg\n";
  }
};

} // namespace

std::unique_ptr<Command> add_compare_command(CLI::App& app, Invocation inv) {
  return std::make_unique<CompareCommand>(app, inv);
}

} // namespace mfstab::cli
