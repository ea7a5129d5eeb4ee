// mfstab lattice-map: three stable domains of one LJ triangular lattice in the (lambda1, lambda2)
// plane on one figure: (a) the atomic lattice's phonons under homogeneous F, (b) the Cauchy-Born
// continuum's strong ellipticity, (c) the meshfree discretisation of the Cauchy-Born material
// (Lagrangian and Eulerian kernels).
//
//   mfstab lattice-map --output-dir figures/nanoscale          (101 x 101 states)
#include "command.hpp"
#include "map_runs.hpp"
#include "options.hpp"
#include "output.hpp"
#include "plots.hpp"

#include "mfstab/lattice_phonons.hpp"
#include "mfstab/timing.hpp"

#include <filesystem>
#include <iostream>

namespace mfstab::cli {

namespace {

class LatticeMapCommand : public Command {
public:
  LatticeMapCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("lattice-map",
                                   "three stable domains of the LJ triangular lattice on one "
                                   "figure: phonons, Cauchy-Born ellipticity, meshfree kernels"),
                inv) {
    app_->add_option("--lambda1", range_, "stretch range lo:hi:n of both axes")
        ->capture_default_str();
    app_->add_option("--q-samples", phonon_.q_samples, "phonon samples per reciprocal axis")
        ->capture_default_str();
    app_->add_option("--arrangement", arrangement_, "meshfree arrangement: triangles | centre")
        ->capture_default_str();
    app_->add_option("--support", support_, "meshfree support ratio R0/h")->capture_default_str();
    app_->add_option("--boundary-tolerance", tolerance_, "bisection tolerance on lambda")
        ->capture_default_str();
    app_->add_option("--threads", threads_, "worker threads, 0 = all cores")->capture_default_str();
    app_->add_option("--output-dir", dir_, "folder for the figure and its data")
        ->capture_default_str();
  }

  int run() override {
    phonon_.validate();
    const GridRange range = GridRange::parse(range_, "--lambda1");
    if (range.n < 3 || range.n > 1001)
      throw InvalidInput("--lambda1 = '" + range_ + "': n = " + std::to_string(range.n) +
                         ", allowed 3 to 1001 per axis");
    const MapRequest request = square_request(range.lo, range.hi, range.n, tolerance_, threads_);
    const CauchyBornTriangular lattice;
    const Material material = lattice;
    // the meshfree model in reduced units: spacing h = 10 a (the verdicts do not depend on h),
    // density one atom mass per atom area
    DiscretisationSpec spec;
    spec.dim = 2;
    spec.integration = Integration::stress_points;
    spec.arrangement = parse_enum<Arrangement>(arrangement_, "--arrangement");
    spec.kernel.support_ratio = support_;
    spec.spacing = 10.0 * lattice.spacing;
    spec.density = phonon_.mass / lattice.reference_volume();
    spec.validate();
    const StabilityOptions options;

    std::filesystem::create_directories(dir_ + "/data");
    const std::string data = dir_ + "/data/";
    nlohmann::json summary = provenance(invocation_.argc, invocation_.argv);
    summary["what"] = "three stable domains of the LJ triangular lattice (bond along x)";
    summary["material"] = to_json(material);
    summary["grid"] = to_json(request);
    summary["phonons"] = {{"q_samples", phonon_.q_samples},
                          {"long_wave_directions", phonon_.long_wave_directions},
                          {"zero_tolerance", phonon_.zero_tolerance}};

    const auto t0 = Clock::now();
    const StabilityMap phonons =
        compute_map(request, [&](const Mat<2>& F) { return phonon_state(lattice, F, phonon_); });
    const double t_phonons = seconds_since(t0);
    write_map(data + "phonons.csv", phonons, summary);

    std::vector<figures::BoundaryCurve> curves{
        {boundary_path(data + "phonons.csv"), "(a) lattice phonons", "#000000", 1}};
    StabilityMap exact;
    const char* colours[] = {"#1f78b4", "#e31a1c"};
    int c = 0;
    for (KernelFrame frame : {KernelFrame::lagrangian, KernelFrame::eulerian}) {
      DiscretisationSpec s = spec;
      s.kernel.frame = frame;
      const MapRun r = run_map_with_progress(s, material, options, request);
      const std::string name = to_string(frame);
      const std::string csv = data + "meshfree_" + name + ".csv";
      nlohmann::json j = summary;
      j["discretisation"] = to_json(s);
      write_map(csv, r.map, j);
      if (c == 0) {
        exact = r.exact;
        write_map(data + "cauchy_born.csv", exact, summary);
        curves.push_back(
            {boundary_path(data + "cauchy_born.csv"), "(b) Cauchy-Born ellipticity", "#6a3d9a", 2});
        summary["domains"]["cauchy_born"] = {{"seconds", r.exact_seconds},
                                             {"verdict_counts", verdict_counts(exact)}};
      }
      curves.push_back({boundary_path(csv), "(c) meshfree, " + name + " kernel", colours[c], 4});
      summary["domains"]["meshfree_" + name] = {
          {"seconds", r.seconds},
          {"verdict_counts", verdict_counts(r.map)},
          {"area_differing_from_cauchy_born", r.area},
          {"area_differing_from_phonons", misclassified_area(r.map, phonons)},
          {"discretisation", to_json(s)}};
      std::cout << "meshfree " << name << ": " << r.map.count(Verdict::stable) << " stable, "
                << r.map.count(Verdict::unstable) << " unstable, "
                << r.map.count(Verdict::degenerate) << " degenerate in " << fmt(r.seconds)
                << " s; area differing from Cauchy-Born " << fmt(r.area) << ", from phonons "
                << fmt(misclassified_area(r.map, phonons)) << "\n";
      ++c;
    }
    const double phonon_vs_cb = misclassified_area(phonons, exact);
    summary["domains"]["phonons"] = {{"seconds", t_phonons},
                                     {"verdict_counts", verdict_counts(phonons)},
                                     {"area_differing_from_cauchy_born", phonon_vs_cb}};
    std::cout << "phonons: " << phonons.count(Verdict::stable) << " stable, "
              << phonons.count(Verdict::unstable) << " unstable in " << fmt(t_phonons)
              << " s; Cauchy-Born: " << exact.count(Verdict::stable) << " stable, "
              << exact.count(Verdict::unstable)
              << " unstable; area where phonons and Cauchy-Born differ " << fmt(phonon_vs_cb)
              << "\n";
    figures::plot_domain_comparison(
        "LJ triangular lattice (bond along x): stable domains; background = phonons",
        data + "phonons.csv", curves, dir_ + "/three_domains");
    summary["seconds_total"] = seconds_since(t0);
    write_file_atomically(dir_ + "/three_domains.json", summary.dump(2) + "\n");
    std::cout << "wrote " << dir_ << "/three_domains.png, .svg, .json in " << fmt(seconds_since(t0))
              << " s\n";
    return 0;
  }

private:
  std::string range_ = "0.6:1.3:101";
  PhononOptions phonon_;
  std::string arrangement_ = "triangles";
  double support_ = 2.0;
  double tolerance_ = 1e-3;
  int threads_ = 0;
  std::string dir_ = "figures/nanoscale";
};

} // namespace

std::unique_ptr<Command> add_lattice_map_command(CLI::App& app, Invocation inv) {
  return std::make_unique<LatticeMapCommand>(app, inv);
}

} // namespace mfstab::cli
