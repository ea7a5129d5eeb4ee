#include "commands.hpp"

#include "charts.hpp"
#include "map_job.hpp"

#include "output.hpp"
#include "plots.hpp"
#include "version.hpp"

#include "mfstab/eigenvalues.hpp"
#include "mfstab/finite_body.hpp"
#include "mfstab/gmsh_reader.hpp"
#include "mfstab/stability_map.hpp"
#include "mfstab/swegle.hpp"
#include "mfstab/timing.hpp"
#include "mfstab/twin_check.hpp"
#include "mfstab/vtk_writer.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace mfstab::cli {

std::string version_string() {
  return std::string(MFSTAB_VERSION) + " (" + MFSTAB_GIT_REVISION + ")";
}

namespace {

void require_output(const std::string& output) {
  if (output.empty()) throw InvalidInput("--output is required (a .csv file)");
}

} // namespace

Commands::Commands(CLI::App& app, int argc, char** argv) : argc_(argc), argv_(argv) {
  map_ = app.add_subcommand("map", "stable-domain map of a discretisation over (lambda1, lambda2), "
                                   "lambda3 = 1 (plane strain)");
  add_discretisation_options(*map_, disc_);
  add_material_options(*map_, material_);
  add_analysis_options(*map_, analysis_);
  add_map_grid_options(*map_, map_grid_);
  map_->add_option("--output", output_,
                   "CSV file of states (also writes <stem>_boundary.csv and "
                   "<file>.json)")
      ->required();
  map_->add_flag("--no-boundary", no_boundary_, "skip locating the boundary");
  map_->add_option("--tile", tile_,
                   "i/n: compute only tile i (0-based) of n, a block of lambda2 rows, "
                   "for job arrays; join the tiles with mfstab merge");

  merge_ =
      app.add_subcommand("merge", "join the tiles of a map (mfstab map --tile i/n) into one map, "
                                  "identical to the untiled one, and locate its boundary");
  merge_
      ->add_option("tiles", tiles_,
                   "the tiles' CSV files (their .json sidecars must sit beside them)")
      ->required();
  merge_->add_option("--output", output_, "CSV of the whole map")->required();
  merge_->add_option("--threads", threads_, "worker threads, 0 = all cores")->capture_default_str();

  charts_ = app.add_subcommand("charts",
                               "speed against accuracy: boundary error and solver error against "
                               "CPU time, with Pareto fronts (figures/pareto_*.png|svg)");
  charts_->add_option("--output-dir", figure_dir_, "folder for charts and data")
      ->capture_default_str();
  charts_->add_option("--threads", threads_, "worker threads, 0 = all cores")
      ->capture_default_str();
  charts_->add_flag("--quick", quick_, "fewer and smaller configurations");

  exact_ = app.add_subcommand("exact", "the material's own (PDE) stable domain: loss of strong "
                                       "ellipticity of the acoustic tensor");
  add_material_options(*exact_, material_);
  add_map_grid_options(*exact_, map_grid_);
  exact_->add_option("--density", disc_.density, "reference density rho0 in kg/m^3")
      ->capture_default_str();
  exact_->add_option("--output", output_, "CSV file of states")->required();

  point_ = app.add_subcommand("point", "dispersion branches of one state along G-X-M-Y-G, its "
                                       "verdict and critical mode");
  add_discretisation_options(*point_, disc_);
  add_material_options(*point_, material_);
  add_analysis_options(*point_, analysis_);
  point_->add_option("--lambda1", l1_, "stretch lambda1")->capture_default_str();
  point_->add_option("--lambda2", l2_, "stretch lambda2")->capture_default_str();
  point_->add_option("--points-per-leg", path_points_, "samples per leg of the path")
      ->capture_default_str();
  point_->add_option("--output", output_, "CSV file of the branches (optional)");
  point_->add_option("--plot", plot_,
                     "file stem for a PNG and SVG plot of the branches (optional)");

  figure1_ =
      app.add_subcommand("figure1", "both panels of the paper's Figure 1: stable domains "
                                    "with stress points, (a) Lagrangian, (b) Eulerian kernel");
  add_discretisation_options(*figure1_, disc_);
  add_material_options(*figure1_, material_);
  add_analysis_options(*figure1_, analysis_);
  figure1_->add_option("--lambda1", lambda1_, "stretch range lo:hi (n from --resolution)")
      ->capture_default_str();
  figure1_->add_option("--output-dir", figure_dir_, "folder for figures and data")
      ->capture_default_str();
  figure1_
      ->add_option("--resolution", resolution_, "grid points per axis, exact and Lagrangian panels")
      ->capture_default_str();
  figure1_
      ->add_option("--eulerian-resolution", eulerian_resolution_,
                   "grid points per axis, Eulerian panel")
      ->capture_default_str();
  figure1_->add_option("--boundary-tolerance", boundary_tolerance_, "bisection tolerance on lambda")
      ->capture_default_str();
  figure1_->add_option("--threads", threads_, "worker threads, 0 = all cores")
      ->capture_default_str();

  chain_ =
      app.add_subcommand("chain", "1D chain analysis with Swegle's criterion as a cross-check");
  add_discretisation_options(*chain_, disc_);
  add_material_options(*chain_, material_);
  add_analysis_options(*chain_, analysis_);
  chain_->add_option("--stretch", stretch_, "uniaxial stretch of the chain")->capture_default_str();

  run_ = app.add_subcommand("run", "explicit dynamics of a scene file (TOML) with the same "
                                   "discretisation; SIGINT/SIGTERM checkpoint, a rerun resumes");
  run_->add_option("scene", scene_, "scene file, e.g. solver/scenes/periodic_patch.toml")
      ->required();
  run_->add_option("--set", sets_, "override a scene key: section.key=value (repeatable)");
  run_->add_flag("--dry-run", dry_run_,
                 "print the parsed set-up (every key with its value) and stop");
  run_->add_option("--output", output_, "output folder (default: the scene's run.output)");
  run_->add_flag("--no-resume", no_resume_, "ignore an existing checkpoint and start afresh");

  modes_ =
      app.add_subcommand("modes", "lowest eigenmodes K phi = omega^2 M phi of a finite particle "
                                  "model (ARPACK, shift-invert): free surfaces, irregular meshes");
  add_discretisation_options(*modes_, disc_);
  spacing_option_ = modes_->get_option("--spacing");
  add_material_options(*modes_, material_);
  modes_->add_option("--mesh", mesh_,
                     "Gmsh mesh (.msh, ASCII 2.2 or 4.1) of triangles: particles at the "
                     "nodes, stress points by the finite-element mapping");
  modes_->add_option("--scene", scene_,
                     "instead of a mesh: a 2D scene file (periodic_patch or plate); "
                     "its prescribed unknowns are held; --set overrides its keys");
  modes_->add_option("--set", sets_, "override a scene key: section.key=value (repeatable)");
  modes_->add_option("--lattice", lattice_,
                     "instead of a mesh: a periodic lattice of n x n cells "
                     "(--arrangement) under the stretch --lambda1, --lambda2");
  modes_->add_option("--lambda1", l1_, "stretch lambda1 (lattice, or a mesh with --fix boundary)")
      ->capture_default_str();
  modes_->add_option("--lambda2", l2_, "stretch lambda2")->capture_default_str();
  modes_->add_option("--fix", fix_, "none (free body) | boundary (mesh boundary nodes held)")
      ->capture_default_str();
  modes_->add_option("--modes", modes_count_, "number of modes")->capture_default_str();
  modes_->add_option("--solver", solver_, "auto | dense | arpack")->capture_default_str();
  modes_->add_option("--output", output_, "output folder: modes.csv, modes.json, mode_*.vtu")
      ->required();
}

int Commands::run() {
  if (*map_) return run_map();
  if (*exact_) return run_exact();
  if (*point_) return run_point();
  if (*figure1_) return run_figure1();
  if (*chain_) return run_chain();
  if (*run_) return run_run();
  if (*modes_) return run_modes();
  if (*merge_) return run_merge();
  if (*charts_) return run_charts(figure_dir_, quick_, threads_, argc_, argv_);
  return 2;
}

int Commands::run_map() {
  require_output(output_);
  const DiscretisationSpec spec = disc_.to_spec(2);
  const Material material = material_.to_material();
  const StabilityOptions options = analysis_.to_options();
  MapRequest request = map_grid_.to_request();
  request.locate_boundary = !no_boundary_;
  if (!tile_.empty()) {
    const auto slash = tile_.find('/');
    try {
      if (slash == std::string::npos) throw std::invalid_argument("no slash");
      std::size_t a = 0, b = 0;
      request.tile_index = std::stoi(tile_.substr(0, slash), &a);
      request.tile_count = std::stoi(tile_.substr(slash + 1), &b);
      if (a != slash || b != tile_.size() - slash - 1) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      throw InvalidInput("--tile = '" + tile_ + "': expected i/n, e.g. 0/4");
    }
    request.validate();
  }
  const MapRun r = run_method_map(spec, material, options, request);
  nlohmann::json j = provenance(argc_, argv_);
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
    std::cout << "map tile " << request.tile_index << "/" << request.tile_count << ": lambda2 rows "
              << row0 << " to " << row1 - 1 << ", " << (row1 - row0) * request.lambda1.n
              << " states in " << fmt(r.seconds) << " s; wrote " << output_
              << " (join the tiles with mfstab merge)\n";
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

int Commands::run_exact() {
  require_output(output_);
  const Material material = material_.to_material();
  if (!(disc_.density > 0.0))
    throw InvalidInput("density = " + num(disc_.density) + ": must be > 0");
  const MapRequest request = map_grid_.to_request();
  const auto t0 = std::chrono::steady_clock::now();
  const StabilityMap map = compute_map(
      request, [&](const Mat<2>& F) { return exact_state<2>(material, disc_.density, F); });
  nlohmann::json j = provenance(argc_, argv_);
  j["what"] =
      "material (PDE) stable domain: least eigenvalue of the acoustic tensor over directions";
  j["material"] = to_json(material);
  j["density_kg_m3"] = disc_.density;
  j["grid"] = to_json(request);
  j["columns"] = {{"min_omega2", "min over N of Q(N)/rho0, m^2/s^2 (omega^2 per kappa^2)"},
                  {"growth_rate", "sqrt(-min Q/rho0), m/s (Im omega per kappa)"},
                  {"k1,k2", "critical unit direction N"}};
  j["seconds"] = seconds_since(t0);
  write_map(output_, map, j);
  std::cout << "exact: " << map.states.size() << " states, " << map.count(Verdict::unstable)
            << " unstable; wrote " << output_ << "\n";
  return 0;
}

int Commands::run_point() {
  const DiscretisationSpec spec = disc_.to_spec(2);
  const Material material = material_.to_material();
  const StabilityOptions options = analysis_.to_options();
  if (!(l1_ > 0.0) || !(l2_ > 0.0))
    throw InvalidInput("stretches (" + num(l1_) + ", " + num(l2_) + "): must be positive");
  if (path_points_ < 2 || path_points_ > 100000)
    throw InvalidInput("--points-per-leg = " + std::to_string(path_points_) +
                       ": allowed 2 to 100000");
  const Mat<2> F = plane_stretch(l1_, l2_);
  const StateAnalyser<2> analyser(spec, material, options);
  const StateResult<2> res = analyser.analyse(F);
  const StateResult<2> ex = exact_state<2>(material, spec.density, F, options.zero_tolerance);
  std::cout << "state lambda1 = " << l1_ << ", lambda2 = " << l2_ << ", lambda3 = 1\n"
            << "verdict: " << to_string(res.verdict) << "\n";
  if (res.verdict == Verdict::degenerate)
    std::cout << "reason: " << res.reason << "\n";
  else
    std::cout << "min Re(mu)/(mu0 V0 |k|^2) = " << fmt(res.min_normalised)
              << "\nmin omega^2 = " << fmt(res.min_omega2) << " rad^2/s^2"
              << "\ngrowth rate Im(omega) = " << fmt(res.growth_rate) << " 1/s"
              << (res.max_omega > 0 ? " (" + fmt(res.growth_rate / res.max_omega) +
                                          " of max omega " + fmt(res.max_omega) + " rad/s)"
                                    : "")
              << "\ncritical k = (" << fmt(res.k_critical(0)) << ", " << fmt(res.k_critical(1))
              << ") rad/m = (" << fmt(res.k_critical(0) * spec.spacing / M_PI) << ", "
              << fmt(res.k_critical(1) * spec.spacing / M_PI) << ") pi/h"
              << "\npolarisation g = (" << fmt(res.polarisation(0).real())
              << (res.polarisation(0).imag() >= 0 ? "+" : "") << fmt(res.polarisation(0).imag())
              << "i, " << fmt(res.polarisation(1).real())
              << (res.polarisation(1).imag() >= 0 ? "+" : "") << fmt(res.polarisation(1).imag())
              << "i)\n";
  std::cout << "exact material: " << to_string(ex.verdict)
            << " (min Q / mu0 = " << fmt(ex.min_normalised) << ")\n";
  if (res.verdict == Verdict::degenerate || (output_.empty() && plot_.empty())) return 0;

  // Path G(0,0) - X(pi/h,0) - M(pi/h,pi/h) - Y(0,pi/h) - G.
  const double kz = M_PI / spec.spacing;
  const Vec<2> corners[5] = {Vec<2>(0, 0), Vec<2>(kz, 0), Vec<2>(kz, kz), Vec<2>(0, kz),
                             Vec<2>(0, 0)};
  const char* names[5] = {"G", "X", "M", "Y", "G"};
  std::ostringstream csv;
  csv << "s,k1,k2,omega2_1,omega2_2,omega2_1_imag,omega2_2_imag,growth_rate\n";
  std::vector<std::pair<double, std::string>> ticks;
  double s = 0.0;
  const bool hermitian = spec.kernel.frame == KernelFrame::lagrangian;
  for (int leg = 0; leg < 4; ++leg) {
    ticks.emplace_back(s, names[leg]);
    const double len = (corners[leg + 1] - corners[leg]).norm() / kz;
    for (int p = (leg == 0 ? 0 : 1); p <= path_points_; ++p) {
      const double t = double(p) / path_points_;
      Vec<2> k = corners[leg] + t * (corners[leg + 1] - corners[leg]);
      if (k.norm() == 0.0) k = 1e-6 * (corners[1] - corners[0]); // avoid k = 0 exactly
      const std::vector<std::complex<double>> mu =
          lapack_eigenvalues(analyser.matrix(F, k), hermitian);
      std::vector<std::complex<double>> w2 = {mu[0] / analyser.mass(), mu[1] / analyser.mass()};
      std::sort(w2.begin(), w2.end(), [](auto a, auto b) { return a.real() < b.real(); });
      double g = 0.0;
      for (auto m : w2)
        g = std::max(g, std::sqrt(std::max(0.0, 0.5 * (std::abs(m) - m.real()))));
      csv << fmt(s + t * len) << ',' << fmt(k(0)) << ',' << fmt(k(1)) << ',' << fmt(w2[0].real())
          << ',' << fmt(w2[1].real()) << ',' << fmt(w2[0].imag()) << ',' << fmt(w2[1].imag()) << ','
          << fmt(g) << '\n';
    }
    s += len;
  }
  ticks.emplace_back(s, names[4]);
  std::string csv_path = output_.empty() ? plot_ + ".csv" : output_;
  write_file_atomically(csv_path, csv.str());
  nlohmann::json j = provenance(argc_, argv_);
  j["what"] = "dispersion branches along G-X-M-Y-G";
  j["discretisation"] = to_json(spec);
  j["material"] = to_json(material);
  j["analysis"] = to_json(options);
  j["state"] = {{"lambda1", l1_}, {"lambda2", l2_}, {"lambda3", 1.0}};
  j["verdict"] = to_string(res.verdict);
  j["growth_rate_per_s"] = res.growth_rate;
  j["critical_k_rad_per_m"] = {res.k_critical(0), res.k_critical(1)};
  write_file_atomically(csv_path + ".json", j.dump(2) + "\n");
  std::cout << "wrote " << csv_path << "\n";
  if (!plot_.empty()) {
    figures::plot_dispersion_branches(csv_path,
                                      to_string(spec.kernel.frame) + " kernel, " +
                                          to_string(spec.integration) + ", lambda = (" + fmt(l1_) +
                                          ", " + fmt(l2_) + "): " + to_string(res.verdict),
                                      ticks, plot_);
    std::cout << "wrote " << plot_ << ".png, " << plot_ << ".svg\n";
  }
  return 0;
}

int Commands::run_figure1() {
  DiscretisationSpec spec = disc_.to_spec(2);
  spec.integration = Integration::stress_points; // Figure 1 is the stress-point method
  const Material material = material_.to_material();
  const StabilityOptions options = analysis_.to_options();
  if (resolution_ < 3 || resolution_ > 2001 || eulerian_resolution_ < 3 ||
      eulerian_resolution_ > 2001)
    throw InvalidInput("resolutions " + std::to_string(resolution_) + ", " +
                       std::to_string(eulerian_resolution_) + ": allowed 3 to 2001 per axis");
  GridRange range = GridRange::parse(lambda1_, "--lambda1");
  std::filesystem::create_directories(figure_dir_ + "/data");
  const std::string data = figure_dir_ + "/data/";
  auto request = [&](int n) {
    return square_request(range.lo, range.hi, n, boundary_tolerance_, threads_);
  };
  const auto t_all = std::chrono::steady_clock::now();
  nlohmann::json summary = provenance(argc_, argv_);
  summary["what"] = "paper Figure 1: stable domains with stress points";
  summary["material"] = to_json(material);
  summary["analysis"] = to_json(options);

  // Exact material domain at both resolutions (the Eulerian panel is compared on its own grid).
  for (const auto& [name, frame, n] : {std::tuple<std::string, KernelFrame, int>{
                                           "lagrangian", KernelFrame::lagrangian, resolution_},
                                       {"eulerian", KernelFrame::eulerian, eulerian_resolution_}}) {
    DiscretisationSpec s = spec;
    s.kernel.frame = frame;
    const MapRun r = run_method_map(s, material, options, request(n));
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
    write_map(exact_csv, r.exact, je);
    const std::string panel = name == "lagrangian" ? "a" : "b";
    figures::plot_stable_domain(
        {"Figure 1(" + panel + "): " + name + " kernel with stress points (" +
             to_string(s.arrangement) + ", " + to_string(s.kernel.weight) +
             ", R0/h = " + fmt(s.kernel.support_ratio) + ")",
         csv, boundary_path(csv), boundary_path(exact_csv), figure_dir_ + "/figure1" + panel});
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
  write_file_atomically(figure_dir_ + "/figure1.json", summary.dump(2) + "\n");
  std::cout << "wrote " << figure_dir_
            << "/figure1a.png, figure1a.svg, figure1b.png, figure1b.svg in "
            << fmt(seconds_since(t_all)) << " s\n";
  return 0;
}

int Commands::run_chain() {
  const DiscretisationSpec spec = disc_.to_spec(1);
  const Material material = material_.to_material();
  const StabilityOptions options = analysis_.to_options();
  if (!(stretch_ > 0.0)) throw InvalidInput("--stretch = " + num(stretch_) + ": must be positive");
  const Mat<1> F = Mat<1>::Constant(stretch_);
  const StateResult<1> res = StateAnalyser<1>(spec, material, options).analyse(F);
  const Mat3 F3 = embed_in_3d<1, double>(F);
  const double sigma = first_piola(material, F3)(0, 0) * stretch_ / F3.determinant();
  double Rc = spec.kernel.support_ratio * spec.spacing;
  if (spec.kernel.frame == KernelFrame::eulerian &&
      spec.kernel.eulerian_support == EulerianSupport::scaled)
    Rc *= stretch_;
  if (spec.kernel.frame == KernelFrame::lagrangian)
    Rc *= stretch_; // Lagrangian support is fixed in X
  const SweglePrediction sw =
      swegle_prediction(spec.kernel.weight, stretch_, spec.spacing, Rc, sigma);
  std::cout << "chain: stretch " << stretch_ << ", " << to_string(spec.kernel.frame) << " kernel, "
            << to_string(spec.integration) << ", " << to_string(spec.kernel.gradient)
            << " gradient\n"
            << "verdict: " << to_string(res.verdict);
  if (res.verdict == Verdict::degenerate) std::cout << " (" << res.reason << ")";
  std::cout << "\nmin Re(mu)/(mu0 V0 k^2) = " << fmt(res.min_normalised) << ", growth rate "
            << fmt(res.growth_rate)
            << " 1/s at k h/pi = " << fmt(res.k_critical(0) * spec.spacing / M_PI)
            << "\nSwegle: sigma = " << fmt(sigma) << " Pa, W''(r/R0 = " << fmt(sw.q)
            << ") = " << fmt(sw.curvature) << ": stress term "
            << (sw.destabilising ? "destabilising" : "stabilising") << "\n";
  return 0;
}

int Commands::run_merge() {
  struct Tile {
    std::string csv;
    nlohmann::json sidecar;
  };
  std::vector<Tile> tiles;
  for (const std::string& path : tiles_) {
    std::ifstream in(path + ".json");
    if (!in) throw InvalidInput("tile '" + path + "' has no sidecar '" + path + ".json'");
    Tile t{path, nlohmann::json::parse(in, nullptr, false)};
    if (t.sidecar.is_discarded() || !t.sidecar.contains("tile"))
      throw InvalidInput("'" + path +
                         ".json' is not the sidecar of a tile (mfstab map --tile i/n)");
    tiles.push_back(std::move(t));
  }
  std::sort(tiles.begin(), tiles.end(), [](const Tile& a, const Tile& b) {
    return a.sidecar["tile"]["index"].get<int>() < b.sidecar["tile"]["index"].get<int>();
  });
  const nlohmann::json& first = tiles[0].sidecar;
  const int count = first["tile"]["count"].get<int>();
  if (static_cast<int>(tiles.size()) != count)
    throw InvalidInput("got " + std::to_string(tiles.size()) + " tiles of a map split into " +
                       std::to_string(count));
  for (int i = 0; i < count; ++i) {
    const nlohmann::json& s = tiles[i].sidecar;
    if (s["tile"]["index"].get<int>() != i || s["tile"]["count"].get<int>() != count)
      throw InvalidInput("tile " + std::to_string(i) + " of " + std::to_string(count) +
                         " is missing or repeated");
    for (const char* key : {"discretisation", "material", "analysis", "grid", "version"})
      if (s[key] != first[key])
        throw InvalidInput("tile '" + tiles[i].csv + "' differs from tile 0 in '" + key + "'");
  }
  const DiscretisationSpec spec = spec_from_json(first["discretisation"]);
  const Material material = material_from_json(first["material"]);
  const StabilityOptions options = options_from_json(first["analysis"]);
  MapRequest request;
  const auto& g = first["grid"];
  request.lambda1 = {g["lambda1"]["lo"].get<double>(), g["lambda1"]["hi"].get<double>(),
                     g["lambda1"]["n"].get<int>()};
  request.lambda2 = {g["lambda2"]["lo"].get<double>(), g["lambda2"]["hi"].get<double>(),
                     g["lambda2"]["n"].get<int>()};
  request.boundary_tolerance = g["boundary_tolerance"].get<double>();
  request.threads = threads_;
  request.validate();
  // Join the rows; the verdicts are all the boundary needs.
  StabilityMap map;
  map.request = request;
  map.states.resize(static_cast<std::size_t>(request.lambda1.n) * request.lambda2.n);
  std::string csv;
  std::size_t row = 0;
  for (const Tile& t : tiles) {
    std::ifstream in(t.csv);
    if (!in) throw InvalidInput("cannot read tile '" + t.csv + "'");
    std::string header, rows, line;
    std::getline(in, header);
    if (csv.empty()) csv = header + "\n";
    while (std::getline(in, line))
      rows += line + "\n";
    row = read_verdicts(rows, map, row);
    csv += rows;
  }
  if (row != map.states.size())
    throw InvalidInput("tiles hold " + std::to_string(row) + " states, the grid " +
                       std::to_string(map.states.size()));
  nlohmann::json j = first;
  j.erase("tile");
  const nlohmann::json p = provenance(argc_, argv_);
  j["command_line"] = p["command_line"];
  j["created_utc"] = p["created_utc"];
  j["merged_from"] = tiles_;
  j["grid"]["threads"] = threads_;
  finish_joined_map(map, csv, spec, material, options, j, output_);
  std::cout << "merge: " << count << " tiles, " << map.states.size() << " states, "
            << map.boundary.size() << " boundary segments; wrote " << output_ << ", "
            << boundary_path(output_) << "\n";
  return 0;
}

int Commands::run_modes() {
  if (int(!mesh_.empty()) + int(lattice_ != 0) + int(!scene_.empty()) != 1)
    throw InvalidInput("give one of --mesh FILE, --lattice N, --scene FILE");
  if (fix_ != "none" && fix_ != "boundary")
    throw InvalidInput("--fix = '" + fix_ + "': allowed are none, boundary");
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
  if (!(l1_ > 0.0) || !(l2_ > 0.0))
    throw InvalidInput("stretches (" + num(l1_) + ", " + num(l2_) + "): must be positive");
  const Material material = material_.to_material();
  DiscretisationSpec spec = disc_.to_spec(2);
  ParticleModel<2> model;
  std::vector<char> fixed;
  const Mat<2> F = plane_stretch(l1_, l2_);
  nlohmann::json j = provenance(argc_, argv_);
  if (!mesh_.empty()) {
    const SimplexMesh<2> mesh = read_gmsh<2>(mesh_);
    if (spacing_option_->count() == 0) spec.spacing = mean_edge_length<2>(mesh);
    model = model_from_mesh(mesh, spec.integration, spec.spacing);
    if (fix_ == "boundary") {
      fixed.assign(model.num_particles() * 2, 0);
      for (int n : boundary_nodes<2>(mesh))
        fixed[2 * n] = fixed[2 * n + 1] = 1;
    } else if (l1_ != 1.0 || l2_ != 1.0) {
      throw InvalidInput("a stretched free mesh is not in equilibrium: use --fix boundary with "
                         "--lambda1/--lambda2");
    }
    j["mesh"] = {
        {"file", mesh_}, {"nodes", mesh.nodes.size()}, {"triangles", mesh.elements.size()}};
  } else if (lattice_ != 0) {
    if (lattice_ < 3 || lattice_ > 2000)
      throw InvalidInput("--lattice = " + std::to_string(lattice_) + ": allowed 3 to 2000");
    model =
        make_lattice(spec.arrangement, lattice_, lattice_, spec.spacing, spec.integration, true);
    j["lattice"] = {{"cells", lattice_}, {"arrangement", to_string(spec.arrangement)}};
  }
  std::unique_ptr<InternalForce<2>> owned;
  std::unique_ptr<ParticleSystem<2>> scene_system;
  Configuration<2> c;
  double density = spec.density;
  if (!scene_.empty()) {
    Scene scene = Scene::from_file(scene_);
    for (const std::string& a : sets_)
      scene.set(a);
    SceneSystem2D ss = scene_system_2d(std::move(scene));
    scene_system = std::move(ss.system);
    c = scene_system->configuration(ss.x);
    fixed = scene_system->prescribed();
    density = ss.density;
    j["scene"] = scene_;
  } else {
    owned = std::make_unique<InternalForce<2>>(std::move(model), spec.kernel, material);
    c = homogeneous_configuration(owned->model(), F);
  }
  const InternalForce<2>& force = scene_system ? scene_system->force() : *owned;
  if (std::find(fixed.begin(), fixed.end(), 1) == fixed.end()) fixed.clear();
  const auto t0 = std::chrono::steady_clock::now();
  const ModesResult<2> r = lowest_modes<2>(force, c, density, fixed, o);
  const double seconds = seconds_since(t0);
  std::filesystem::create_directories(output_);
  std::ostringstream csv;
  csv << "mode,omega2_re,omega2_im,omega2_over_omega0sq,kind\n";
  for (std::size_t m = 0; m < r.modes.size(); ++m) {
    const Mode& md = r.modes[m];
    csv << m << ',' << fmt(md.omega2.real()) << ',' << fmt(md.omega2.imag()) << ','
        << fmt(md.omega2.real() / r.omega0_sq) << ',' << md.kind << '\n';
    std::vector<Eigen::Vector3d> pts;
    VtkField re{"mode_real", 3, {}}, im{"mode_imag", 3, {}};
    for (std::size_t I = 0; I < force.model().num_particles(); ++I) {
      pts.emplace_back(c.x[I](0), c.x[I](1), 0.0);
      for (int a = 0; a < 3; ++a) {
        re.values.push_back(a < 2 ? md.shape(2 * I + a).real() : 0.0);
        im.values.push_back(a < 2 ? md.shape(2 * I + a).imag() : 0.0);
      }
    }
    char name[64];
    std::snprintf(name, sizeof name, "/mode_%03zu.vtu", m);
    write_vtu(output_ + name, pts, {re, im});
  }
  write_file_atomically(output_ + "/modes.csv", csv.str());
  j["what"] = "lowest modes of a finite particle model";
  if (scene_.empty()) {
    j["discretisation"] = to_json(spec);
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
  write_file_atomically(output_ + "/modes.json", j.dump(2) + "\n");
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
              << " rad^2/s^2 (" << fmt(r.modes[m].omega2.real() / r.omega0_sq) << " omega0^2) "
              << r.modes[m].kind << "\n";
  std::cout << "wrote " << output_ << "/modes.csv, modes.json, mode_*.vtu\n";
  return 0;
}

namespace {
std::atomic<bool> stop_requested{false};
extern "C" void request_stop(int) {
  stop_requested.store(true);
}
} // namespace

int Commands::run_run() {
  Scene scene = Scene::from_file(scene_);
  for (const std::string& a : sets_)
    scene.set(a);
  RunOptions opt;
  opt.output_dir = output_;
  opt.dry_run = dry_run_;
  opt.resume = !no_resume_;
  opt.stop = &stop_requested;
  opt.log = [](const std::string& line) { std::cerr << "mfstab: " << line << "\n"; };
  const bool tty = ::isatty(2);
  if (tty)
    opt.progress = [](double f) {
      const int width = 40, done = static_cast<int>(f * width + 0.5);
      std::cerr << "\r[" << std::string(done, '#') << std::string(width - done, ' ') << "] "
                << static_cast<int>(100 * f + 0.5) << "%" << std::flush;
      if (f >= 1.0) std::cerr << "\n";
    };
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  const RunResult r = run_scene_with_twin_check(std::move(scene), opt);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (r.status == RunResult::Status::dry_run) {
    std::cout << r.summary.dump(2) << "\n";
    return 0;
  }
  const nlohmann::json& s = r.summary;
  if (r.status == RunResult::Status::interrupted) {
    std::cerr << "mfstab: " << r.message << "\n";
    return 130;
  }
  const auto& t = s["timing"];
  std::cout << "run: " << s["steps"].get<long>()
            << " steps to t = " << fmt(s["final_time_s"].get<double>()) << " s; "
            << fmt(t["particle_steps_per_s"].get<double>()) << " particle-steps/s; wall "
            << fmt(t["wall_s_this_session"].get<double>()) << " s (integration "
            << fmt(t["integration_s"].get<double>()) << " s, output "
            << fmt(t["output_s"].get<double>()) << " s)\n";
  if (s.contains("twin_check"))
    std::cout << "twin check: " << s["twin_check"].get<std::string>() << " (predicted "
              << s["prediction"]["verdict"].get<std::string>() << ", growth "
              << fmt(s["prediction"]["growth_rate_per_s"].get<double>()) << " 1/s; measured "
              << s["measured"]["behaviour"].get<std::string>() << ", growth "
              << fmt(s["measured"]["growth_rate_per_s"].get<double>()) << " 1/s)\n";
  if (s.contains("measured_wave_speed_m_per_s"))
    std::cout << "wave speed: measured " << fmt(s["measured_wave_speed_m_per_s"].get<double>())
              << " m/s, continuum " << fmt(s["continuum_wave_speed_m_per_s"].get<double>())
              << " m/s (relative error " << fmt(s["relative_error"].get<double>()) << ")\n";
  std::cout << "energy balance: max |E - E0| / largest energy term = "
            << fmt(s["energy"]["relative_balance_error"].get<double>()) << "\nwrote "
            << s["output_dir"].get<std::string>() << "/summary.json\n";
  if (r.status == RunResult::Status::fault) {
    std::cerr << "mfstab: " << r.message << "\n";
    return 3;
  }
  return 0;
}

} // namespace mfstab::cli
