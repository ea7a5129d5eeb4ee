// mfstab modes: the lowest eigenmodes K phi = omega^2 M phi of a finite particle model (a Gmsh
// mesh, a periodic lattice or a 2D scene's system).
#include "command.hpp"
#include "options.hpp"
#include "output.hpp"

#include "mfstab/all_scene_kinds.hpp"
#include "mfstab/finite_body.hpp"
#include "mfstab/finite_body_problem.hpp"
#include "mfstab/io/gmsh_reader.hpp"
#include "mfstab/mode_output.hpp"
#include "mfstab/modes_options.hpp"
#include "mfstab/timing.hpp"

#include <algorithm>
#include <iostream>

namespace mfstab::cli {

namespace {

class ModesCommand : public Command {
public:
  ModesCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("modes", "lowest eigenmodes K phi = omega^2 M phi of a finite "
                                            "particle model (ARPACK, shift-invert): free "
                                            "surfaces, irregular meshes"),
                inv) {
    options_.add(*app_);
    app_->add_option("--set", sets_, "override a scene key: section.key=value (repeatable)");
    app_->add_option("--output", output_, "output folder: modes.csv, modes.json, mode_*.vtu")
        ->required();
  }

  int run() override {
    ModesRequest m = options_.value();
    require_one_body(options_, m.body);
    m.body.sets = sets_;
    const FiniteBodyRequest& request = m.body;
    const ModesOptions& o = m.modes;
    const Material& material = request.material;
    const FiniteBody body = make_finite_body(request, all_scene_kinds());
    const DiscretisationSpec& spec = body.spec;
    const Configuration<2>& c = body.configuration;
    nlohmann::json j = provenance(invocation_.argc, invocation_.argv);
    if (!request.mesh.empty())
      j["mesh"] = {
          {"file", request.mesh}, {"nodes", body.mesh_nodes}, {"triangles", body.mesh_triangles}};
    else if (request.lattice != 0)
      j["lattice"] = {{"cells", request.lattice}, {"arrangement", to_string(spec.arrangement)}};
    else
      j["scene"] = request.scene;
    if (body.loaded_strain) j["loaded_strain"] = *body.loaded_strain;
    const auto t0 = Clock::now();
    const ModesResult<2> r = lowest_modes<2>(body.force(), c, body.density, body.fixed, o);
    const double seconds = seconds_since(t0);
    write_modes(output_, r, c, body.cells);
    j["what"] = "lowest modes of a finite particle model";
    if (request.scene.empty()) {
      j["discretisation"] = to_json(spec);
      if (!request.mesh
               .empty()) // the model's arrangement is the mesh's, not --arrangement's lattice
        j["discretisation"]["arrangement"] = "mesh " + request.mesh + " (particles at its nodes)";
      else
        j["discretisation"]["arrangement"] = to_string(spec.arrangement) + " (periodic lattice)";
      j["material"] = to_json(material);
      j["state"] = {{"lambda1", request.lambda1},
                    {"lambda2", request.lambda2},
                    {"fix", to_string(request.fix)}};
    }
    j["unknowns"] = r.unknowns;
    j["omega0_sq_rad2_s2"] = r.omega0_sq;
    j["expected_rigid_modes"] = r.expected_rigid;
    j["zero_modes"] = r.zero;
    j["spurious_zero_modes"] = r.spurious_zero;
    j["unstable_modes"] = r.unstable;
    j["verdict"] = to_string(r.verdict);
    j["seconds"] = {{"total", seconds},
                    {"assembly", r.assembly_seconds},
                    {"factorisation", r.factor_seconds},
                    {"eigensolver", r.eigen_seconds}};
    j["omega2_unit"] = body.omega2_unit;
    write_file_atomically(output_ + "/modes.json", j.dump(2) + "\n");
    print_modes(r, seconds, body.omega2_unit);
    return 0;
  }

private:
  ReaderOptions<&read_modes_request> options_;
  std::vector<std::string> sets_;
  std::string output_;

  void print_modes(const ModesResult<2>& r, double seconds, const std::string& unit) const {
    std::cout << "modes: " << r.unknowns << " free unknowns, " << r.modes.size() << " modes in "
              << fmt(seconds) << " s (assembly " << fmt(r.assembly_seconds) << " s, factorisation "
              << fmt(r.factor_seconds) << " s, eigensolver " << fmt(r.eigen_seconds)
              << " s)\nverdict: " << to_string(r.verdict) << " (" << r.zero
              << " zero modes: " << r.expected_rigid << " rigid expected, " << r.spurious_zero
              << " spurious; " << r.unstable << " unstable)\n";
    for (std::size_t m = 0; m < r.modes.size(); ++m)
      std::cout << "  " << m << ": omega^2 = " << fmt(r.modes[m].omega2.real())
                << (r.modes[m].omega2.imag() != 0.0 ? " + " + fmt(r.modes[m].omega2.imag()) + "i"
                                                    : std::string())
                << " " << unit << " (" << fmt(r.modes[m].omega2.real() / r.omega0_sq)
                << " omega0^2) " << r.modes[m].kind << "\n";
    std::cout << "wrote " << output_ << "/modes.csv, modes.json, mode_*.vtu\n";
  }
};

} // namespace

std::unique_ptr<Command> add_modes_command(CLI::App& app, Invocation inv) {
  return std::make_unique<ModesCommand>(app, inv);
}

} // namespace mfstab::cli
