// mfstab map: the stable-domain map of a discretisation over (lambda1, lambda2) or (lambda1,
// gamma), 2D or 3D at lambda3, or one tile of it; --plot draws it.
#include "command.hpp"
#include "map_runs.hpp"
#include "options.hpp"
#include "output.hpp"
#include "plots.hpp"
#include "scheme_point.hpp"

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
    locate_boundary_.add(*app_);
    dimension_.add(*app_);
    app_->add_option("--plot", plot_,
                     "draw the map: STEM.png, STEM.svg, STEM.gp and STEM_exact_boundary.csv");
    app_->add_option("--vtk", vtk_,
                     "also write the map as a VTK image (.vti) for ParaView, verdict_code 0 "
                     "stable, 1 neutral, 2 unstable, 3 degenerate");
    app_->add_option("--tile", tile_,
                     "i/n: compute only tile i (0-based) of n, a block of lambda2 rows, "
                     "for job arrays; join the tiles with mfstab merge");
    add_scheme_options(*app_, scheme_, false);
  }

  int run() override {
    require_output(output_);
    check_scheme_options(*app_, scheme_);
    if (!scheme_.scheme.empty()) return run_scheme();
    const DiscretisationSpec spec = method_.disc.to_spec(dimension_.value());
    const Material material = method_.material.to_material();
    const StabilityOptions options = method_.analysis.to_options();
    MapRequest request = map_grid_.to_request();
    request.locate_boundary = locate_boundary_.value();
    if (!tile_.empty()) parse_tile(tile_, request);
    if (!plot_.empty() && (request.tile_count > 1 || !request.locate_boundary))
      throw InvalidInput("--plot draws a whole map with its boundary: not with --tile or "
                         "--no-boundary");
    const MapRun r = run_map_with_progress(spec, material, options, request);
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
    if (!vtk_.empty()) write_file_atomically(vtk_, map_vti(r.map));
    if (!plot_.empty()) plot(spec, request, r);
    const std::pair<int, int> rows = request.tile_rows();
    const int row0 = rows.first, row1 = rows.second;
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
              << "misclassified area against the exact material domain: " << fmt(r.area) << " ("
              << request.axis_name(0) << " x " << request.axis_name(1) << " units)\nwrote "
              << output_ << ", " << boundary_path(output_) << ", " << output_ << ".json"
              << (plot_.empty() ? "" : ", " + plot_ + ".png, " + plot_ + ".svg")
              << (vtk_.empty() ? "" : ", " + vtk_) << "\n";
    return 0;
  }

private:
  MethodOptions method_;
  SchemePointOptions scheme_;

  int run_scheme() {
    MapRequest request = map_grid_.to_request();
    request.locate_boundary = locate_boundary_.value();
    if (!tile_.empty()) parse_tile(tile_, request);
    const StabilityOptions analysis = method_.analysis.to_options();
    scheme_.k_samples = analysis.k_samples;
    scheme_.zero_tolerance = analysis.zero_tolerance;
    scheme_.refine = analysis.refine;
    return run_scheme_map(scheme_, request, output_, invocation_);
  }
  MapGridOptions map_grid_;
  std::string output_, tile_, plot_, vtk_;
  BoundaryOption locate_boundary_;
  DimensionOption dimension_;

  // The map with the method's and the exact material's boundaries (an empty one is not drawn).
  void plot(const DiscretisationSpec& spec, const MapRequest& request, const MapRun& r) const {
    const std::string exact_boundary = plot_ + "_exact_boundary.csv";
    write_file_atomically(exact_boundary, boundary_csv(r.exact));
    figures::DomainPanel panel;
    panel.title =
        to_string(spec.kernel.frame) + " kernel, " + to_string(spec.integration) + ", " +
        to_string(spec.arrangement) + ", " + to_string(spec.kernel.gradient) + ", " +
        to_string(spec.kernel.weight) + ", R0 = " + fmt(spec.kernel.support_ratio) + " h" +
        (spec.dim == 3 ? ", 3D at lambda3 = " + fmt(request.lambda3) : "") +
        (request.axes == MapAxes::stretch_shear ? ", lambda2 = " + fmt(request.fixed_lambda2)
                                                : "") +
        (request.rotation != 0.0
             ? ", stretch axes at " + fmt(request.rotation * 180.0 / M_PI) + " deg"
             : "");
    panel.map_csv = output_;
    panel.boundary_csv = r.map.boundary.empty() ? "" : boundary_path(output_);
    panel.exact_boundary_csv = r.exact.boundary.empty() ? "" : exact_boundary;
    panel.output_stem = plot_;
    panel.xlabel = "lambda_1";
    panel.ylabel = request.axes == MapAxes::stretches ? "lambda_2" : "gamma (F_{12})";
    panel.equal_aspect = request.axes == MapAxes::stretches;
    figures::plot_stable_domain(panel);
  }
};

} // namespace

std::unique_ptr<Command> add_map_command(CLI::App& app, Invocation inv) {
  return std::make_unique<MapCommand>(app, inv);
}

} // namespace mfstab::cli
