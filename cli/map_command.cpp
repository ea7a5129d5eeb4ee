// mfstab map: the stable-domain map of a discretisation over (lambda1, lambda2), or one tile of it.
#include "command.hpp"
#include "map_job.hpp"
#include "options.hpp"

#include <iostream>

namespace mfstab::cli {

namespace {

class MapCommand : public Command {
public:
  MapCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("map", "stable-domain map of a discretisation over (lambda1, "
                                          "lambda2), lambda3 = 1 (plane strain)"),
                inv) {
    add_method_options(*app_, method_);
    add_map_grid_options(*app_, map_grid_);
    app_->add_option("--output", output_,
                     "CSV file of states (also writes <stem>_boundary.csv and "
                     "<file>.json)")
        ->required();
    app_->add_flag("--no-boundary", no_boundary_, "skip locating the boundary");
    app_->add_option("--tile", tile_,
                     "i/n: compute only tile i (0-based) of n, a block of lambda2 rows, "
                     "for job arrays; join the tiles with mfstab merge");
  }

  int run() override {
    require_output(output_);
    const DiscretisationSpec spec = method_.disc.to_spec(2);
    const Material material = method_.material.to_material();
    const StabilityOptions options = method_.analysis.to_options();
    MapRequest request = map_grid_.to_request();
    request.locate_boundary = !no_boundary_;
    if (!tile_.empty()) parse_tile(tile_, request);
    const MapRun r = run_method_map(spec, material, options, request);
    nlohmann::json j = provenance(invocation_.argc, invocation_.argv);
    if (request.tile_count > 1)
      j["tile"] = {{"index", request.tile_index}, {"count", request.tile_count}};
    j["what"] = "stable-domain map of a meshfree discretisation";
    j["discretisation"] = to_json(spec);
    j["material"] = to_json(material);
    j["analysis"] = to_json(options);
    j["grid"] = to_json(request);
    if (request.tile_count == 1) j["misclassified_area_vs_exact"] = r.area;
    j["seconds"] = r.seconds;
    write_map(output_, r.map, j);
    const auto [row0, row1] = request.tile_rows();
    if (request.tile_count > 1) {
      std::cout << "map tile " << request.tile_index << "/" << request.tile_count
                << ": lambda2 rows " << row0 << " to " << row1 - 1 << ", "
                << (row1 - row0) * request.lambda1.n << " states in " << fmt(r.seconds)
                << " s; wrote " << output_ << " (join the tiles with mfstab merge)\n";
      return 0;
    }
    std::cout << "map: " << r.map.states.size() << " states in " << fmt(r.seconds)
              << " s: " << r.map.count(Verdict::stable) << " stable, "
              << r.map.count(Verdict::neutral) << " neutral, " << r.map.count(Verdict::unstable)
              << " unstable, " << r.map.count(Verdict::degenerate) << " degenerate; "
              << r.map.boundary.size() << " boundary segments\n"
              << "misclassified area against the exact material domain: " << fmt(r.area)
              << " (lambda1 x lambda2 units)\nwrote " << output_ << ", " << boundary_path(output_)
              << ", " << output_ << ".json\n";
    return 0;
  }

private:
  MethodOptions method_;
  MapGridOptions map_grid_;
  std::string output_, tile_;
  bool no_boundary_ = false;
};

} // namespace

std::unique_ptr<Command> add_map_command(CLI::App& app, Invocation inv) {
  return std::make_unique<MapCommand>(app, inv);
}

} // namespace mfstab::cli
