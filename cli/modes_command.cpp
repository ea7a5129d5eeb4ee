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
    add_discretisation_options(*app_, disc_);
    spacing_option_ = app_->get_option("--spacing");
    add_material_options(*app_, material_);
    app_->add_option("--mesh", mesh_,
                     "Gmsh mesh (.msh, ASCII 2.2 or 4.1) of triangles: particles at the "
                     "nodes, stress points by the finite-element mapping");
    app_->add_option("--scene", scene_,
                     "instead of a mesh: a 2D scene file (periodic_patch, plate, or nanoplate: "
                     "its equilibrium at the end of its load path); "
                     "its prescribed unknowns are held; --set overrides its keys");
    app_->add_option("--set", sets_, "override a scene key: section.key=value (repeatable)");
    app_->add_option("--lattice", lattice_,
                     "instead of a mesh: a periodic lattice of n x n cells "
                     "(--arrangement) under the stretch --lambda1, --lambda2");
    app_->add_option("--lambda1", l1_, "stretch lambda1 (lattice, or a mesh with --fix boundary)")
        ->capture_default_str();
    app_->add_option("--lambda2", l2_, "stretch lambda2")->capture_default_str();
    app_->add_option("--fix", fix_, "none (free body) | boundary (mesh boundary nodes held)")
        ->capture_default_str();
    app_->add_option("--modes", modes_count_, "number of modes")->capture_default_str();
    app_->add_option("--solver", solver_, "auto | dense | arpack")->capture_default_str();
    app_->add_option("--output", output_, "output folder: modes.csv, modes.json, mode_*.vtu")
        ->required();
  }

  int run() override {
    if (int(!mesh_.empty()) + int(lattice_ != 0) + int(!scene_.empty()) != 1)
      throw InvalidInput("give one of --mesh FILE, --lattice N, --scene FILE");
    const ModesOptions o = modes_options();
    const Material material = material_.to_material();
    FiniteBodyRequest request;
    request.spec = disc_.to_spec(2);
    request.spacing_given = spacing_option_->count() > 0;
    request.material = material;
    request.mesh = mesh_, request.scene = scene_, request.lattice = lattice_, request.sets = sets_;
    request.fix = fix_, request.lambda1 = l1_, request.lambda2 = l2_;
    const FiniteBody body = make_finite_body(request, all_scene_kinds());
    const DiscretisationSpec& spec = body.spec;
    const Configuration<2>& c = body.configuration;
    nlohmann::json j = provenance(invocation_.argc, invocation_.argv);
    if (!mesh_.empty())
      j["mesh"] = {{"file", mesh_}, {"nodes", body.mesh_nodes}, {"triangles", body.mesh_triangles}};
    else if (lattice_ != 0)
      j["lattice"] = {{"cells", lattice_}, {"arrangement", to_string(spec.arrangement)}};
    else
      j["scene"] = scene_;
    if (body.loaded_strain) j["loaded_strain"] = *body.loaded_strain;
    const auto t0 = Clock::now();
    const ModesResult<2> r = lowest_modes<2>(body.force(), c, body.density, body.fixed, o);
    const double seconds = seconds_since(t0);
    write_modes(output_, r, c, body.cells);
    j["what"] = "lowest modes of a finite particle model";
    if (scene_.empty()) {
      j["discretisation"] = to_json(spec);
      if (!mesh_.empty()) // the model's arrangement is the mesh's, not --arrangement's lattice
        j["discretisation"]["arrangement"] = "mesh " + mesh_ + " (particles at its nodes)";
      else
        j["discretisation"]["arrangement"] = to_string(spec.arrangement) + " (periodic lattice)";
      j["material"] = to_json(material);
      j["state"] = {{"lambda1", l1_}, {"lambda2", l2_}, {"fix", fix_}};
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
  DiscretisationOptions disc_;
  MaterialOptions material_;
  CLI::Option* spacing_option_ = nullptr;
  std::string mesh_, scene_, fix_ = "none", solver_ = "auto", output_;
  std::vector<std::string> sets_;
  int lattice_ = 0, modes_count_ = 10;
  double l1_ = 1.0, l2_ = 1.0;

  ModesOptions modes_options() const {
    ModesOptions o;
    o.modes = modes_count_;
    if (solver_ == "auto")
      o.solver = ModesOptions::Solver::automatic;
    else if (solver_ == "dense")
      o.solver = ModesOptions::Solver::dense;
    else if (solver_ == "arpack")
      o.solver = ModesOptions::Solver::arpack;
    else
      throw InvalidInput("--solver = '" + solver_ + "': allowed are auto, dense, arpack");
    o.validate();
    return o;
  }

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
