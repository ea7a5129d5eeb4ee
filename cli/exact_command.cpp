// mfstab exact: the material's own (PDE) stable domain over (lambda1, lambda2).
#include "command.hpp"
#include "map_runs.hpp"
#include "options.hpp"
#include "output.hpp"
#include "progress.hpp"

#include "mfstab/timing.hpp"

#include <iostream>

namespace mfstab::cli {

namespace {

class ExactCommand : public Command {
public:
  ExactCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("exact", "the material's own (PDE) stable domain: loss of "
                                            "strong ellipticity of the acoustic tensor"),
                inv) {
    add_material_options(*app_, material_);
    add_map_grid_options(*app_, map_grid_);
    density_option_.add(*app_);
    app_->add_option("--output", output_, "CSV file of states")->required();
  }

  int run() override {
    require_output(output_);
    const Material material = material_.to_material();
    const double density = density_option_.value();
    const MapRequest request = map_grid_.to_request();
    const auto t0 = Clock::now();
    Progress bar("exact map", long(request.lambda1.n) * request.lambda2.n);
    const StabilityMap map = compute_map(request, [&](const Mat<2>& F) {
      StateResult<2> x = exact_state<2>(material, density, F);
      bar.tick();
      return x;
    });
    bar.finish();
    nlohmann::json j = provenance(invocation_.argc, invocation_.argv);
    j["what"] =
        "material (PDE) stable domain: least eigenvalue of the acoustic tensor over directions";
    j["material"] = to_json(material);
    j["density_kg_m3"] = density;
    j["grid"] = to_json(request);
    j["columns"] = exact_columns(request);
    j["seconds"] = seconds_since(t0);
    write_map(output_, map, j, exact_csv_header(request));
    std::cout << "exact: " << map.states.size() << " states, " << map.count(Verdict::unstable)
              << " unstable; wrote " << output_ << "\n";
    return 0;
  }

private:
  MaterialOptions material_;
  MapGridOptions map_grid_;
  DensityOption density_option_;
  std::string output_;
};

} // namespace

std::unique_ptr<Command> add_exact_command(CLI::App& app, Invocation inv) {
  return std::make_unique<ExactCommand>(app, inv);
}

} // namespace mfstab::cli
