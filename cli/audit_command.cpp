// mfstab audit: the stability of a run's own states, every quadrature point of every frame,
// through the run's own discretisation (diagnostics/mfstab/audit.hpp); a picture of the states over the
// stable-domain map (2D) or of the growth rate against time (1D, 3D).
#include "command.hpp"
#include "map_runs.hpp"
#include "output.hpp"
#include "plots.hpp"

#include "mfstab/all_scene_kinds.hpp"
#include "mfstab/audit.hpp"
#include "mfstab/io/atomic_file.hpp"
#include "mfstab/stabilisation_criterion.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <unistd.h>

namespace mfstab::cli {

namespace {

class AuditCommand : public Command {
public:
  AuditCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand(
                    "audit", "stability audit of a run: every quadrature point's state in every "
                             "frame through the run's own discretisation"),
                inv) {
    app_->add_option("run", folder_,
                     "the output folder of mfstab run (finished, faulted or "
                     "interrupted)")
        ->required();
    app_->add_option("--tolerance", options_.tolerance,
                     "clustering: entries of F rounded to multiples of this (each point's F is "
                     "within half of it of the state analysed)")
        ->capture_default_str();
    app_->add_option("--k-samples", options_.stability.k_samples,
                     "wave-vector samples per half axis of the zone")
        ->capture_default_str();
    app_->add_option("--threads", options_.threads, "analysis threads (0: all)")
        ->capture_default_str();
    app_->add_flag("--no-cache", no_cache_,
                   "analyse every state afresh (ignore and do not write audit_cache.bin)");
    app_->add_option("--fail-on", fail_on_,
                     "exit with code 4 when some point is unstable by the discretisation where "
                     "the material is stable (unstable), or also neutral there (neutral)");
    app_->add_option("--plot", plot_,
                     "file stem of the picture (PNG, SVG; default RUN/audit): the states over the "
                     "stable-domain map (2D), or the growth rate against time (1D, 3D)");
    app_->add_flag("--no-plot", no_plot_, "skip the picture");
    app_->add_option("--min-softness", options_.min_softness,
                     "a soft mode: the method stable or neutral where the material is stable, "
                     "its softest mode min Re(mu)/(mu0 V0 |k|^2) below this times the material's "
                     "min Q/mu0")
        ->capture_default_str();
    app_->add_option("--stabilisation", stabilisation_,
                     "a J2 run: the alpha grid lo:hi:n of the non-affine stabilisation over which "
                     "to find the smallest alpha with no method-only instability, and with no "
                     "soft mode either, at any audited state (writes "
                     "RUN/stabilisation_criterion.json)");
  }

  int run() override {
    const FailOn gate = parse_enum<FailOn>(fail_on_, "--fail-on");
    options_.cache = !no_cache_;
    if (::isatty(2)) options_.progress = progress;
    std::optional<GridRange> alphas;
    if (!stabilisation_.empty())
      alphas = GridRange::parse(stabilisation_, "--stabilisation", false);
    const RunAudit a = audit_run(folder_, all_scene_kinds(), options_);
    print(a.report);
    if (alphas) criterion(a, *alphas);
    if (!no_plot_) draw(a);
    if (a.failed(gate)) {
      std::cerr << "mfstab: --fail-on " << fail_on_
                << ": the discretisation is unstable where the material is stable ("
                << a.report["method_only_unstable_point_frames"].get<long>() << " point-frames)\n";
      return audit_failure_exit_code;
    }
    return 0;
  }

private:
  std::string folder_, fail_on_ = "never", plot_, stabilisation_;
  AuditOptions options_;
  bool no_cache_ = false, no_plot_ = false;

  static void progress(double f) {
    std::cerr << "\raudit: " << int(100 * f + 0.5) << "% of the frames" << std::flush;
    if (f >= 1.0) std::cerr << "\n";
  }

  static void print(const nlohmann::json& r) {
    std::cout << "audit of " << r["run"].get<std::string>() << " ("
              << r["run_status"].get<std::string>() << " run; "
              << r["discretisation"]["kernel"].get<std::string>() << " kernel, "
              << r["discretisation"]["integration"].get<std::string>() << ", "
              << r["discretisation"]["gradient"].get<std::string>() << " gradients, "
              << r["discretisation"]["material"].get<std::string>() << ")\n"
              << "frame  time (s)       stable neutral unstable degenerate method-only  max "
                 "growth (1/s)  e-foldings/step\n";
    for (const auto& f : r["frames"]) {
      char line[200];
      std::snprintf(line, sizeof line, "%5ld  %-13.6g %6ld %7ld %8ld %10ld %11ld  %16.6g  %15.6g\n",
                    f["frame"].get<long>(), f["time_s"].get<double>(),
                    f["count"]["stable"].get<long>(), f["count"]["neutral"].get<long>(),
                    f["count"]["unstable"].get<long>(), f["count"]["degenerate"].get<long>(),
                    f["method_only_unstable"].get<long>(), f["max_growth_rate_1_s"].get<double>(),
                    f["max_e_foldings_per_step"].get<double>());
      std::cout << line;
    }
    auto where = [](const nlohmann::json& w) {
      if (w.is_null()) return std::string("never");
      std::ostringstream s;
      s << "frame " << w["frame"].get<long>() << ", t = " << fmt(w["time_s"].get<double>())
        << " s, point " << w["point"].get<long>() << " at " << w["position_m"].dump()
        << " m, F = " << w["F"].dump() << ": " << w["verdict"].get<std::string>() << ", growth "
        << fmt(w["growth_rate_1_s"].get<double>()) << " 1/s, material "
        << w["material_verdict"].get<std::string>();
      return s.str();
    };
    const auto& c = r["clusters"];
    std::cout << "states: " << r["history"].get<std::string>() << "\n"
              << "first left the stable domain: " << where(r["first_left_stable_domain"])
              << "\nfirst method-only instability: " << where(r["first_method_only_instability"])
              << "\nfirst soft mode (below " << fmt(r["min_softness"].get<double>())
              << " of the material's softest wave): " << where(r["first_soft_mode"]);
    if (r["history"].get<std::string>().rfind("each", 0) == 0) // a J2 run
      std::cout << "\nin plastic loading: first method-only instability: "
                << where(r["first_plastic_method_only_instability"])
                << "\nin plastic loading: first soft mode: " << where(r["first_plastic_soft_mode"]);
    std::cout << "\nworst state: " << where(r["worst"])
              << "\nclusters: " << c["distinct_states"].get<long>()
              << " distinct states (F rounded to " << fmt(c["tolerance_on_F"].get<double>())
              << ") for " << c["point_frames"].get<long>() << " point-frames; "
              << c["analysed"].get<long>() << " analysed, " << c["from_cache"].get<long>()
              << " from the cache\n"
              << "time: analysis " << fmt(r["timing"]["analysis_s"].get<double>()) << " s, total "
              << fmt(r["timing"]["total_s"].get<double>()) << " s (the run took "
              << fmt(r["timing"]["run_wall_s"].get<double>()) << " s)\nwrote "
              << r["run"].get<std::string>() << "/audit.json, audit.pvd, audit_*.vtu, "
              << "audit_states.csv\n";
  }

  // The stabilisation criterion over the audited J2 states (stabilisation_criterion.hpp).
  void criterion(const RunAudit& a, const GridRange& alphas) const {
    if (!a.j2)
      throw InvalidInput("--stabilisation: the run in '" + folder_ +
                         "' has no J2 states (its frames carry no plastic history)");
    const StabilisationChoice c =
        a.dim == 2 ? choose_stabilisation<2>(a.spec, *a.j2, a.j2_points, alphas, options_)
                   : choose_stabilisation<3>(a.spec, *a.j2, a.j2_points, alphas, options_);
    nlohmann::json j = provenance(invocation_.argc, invocation_.argv);
    j.update(stabilisation_json(c, options_.min_softness));
    j["run"] = folder_;
    write_file_atomically(folder_ + "/stabilisation_criterion.json", j.dump(2) + "\n");
    auto answer = [](const nlohmann::json& v) {
      return v.is_null() ? std::string("none of the grid") : "alpha = " + fmt(v.get<double>());
    };
    std::cout << "stabilisation criterion over " << c.states << " audited states (" << c.analyses
              << " analyses, " << fmt(c.seconds) << " s):\n"
              << "  no method-only instability from " << answer(j["no_method_only_alpha"])
              << "\n  no method-only instability nor soft mode (below "
              << fmt(options_.min_softness) << ") from " << answer(j["no_soft_mode_alpha"])
              << "\nwrote " << folder_ << "/stabilisation_criterion.json\n";
  }

  // 2D: the states over the stable-domain map of the run's discretisation, over the states' range;
  // 1D and 3D: the largest growth rate and the unstable fractions against time.
  void draw(const RunAudit& a) const {
    const std::string stem = plot_.empty() ? folder_ + "/audit" : plot_;
    const auto parent = std::filesystem::path(stem).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    const nlohmann::json& r = a.report;
    const std::string title = "audit: " + r["discretisation"]["kernel"].get<std::string>() +
                              " kernel, " + r["discretisation"]["integration"].get<std::string>() +
                              ", " + r["discretisation"]["gradient"].get<std::string>() +
                              " gradients";
    if (a.dim != 2) {
      std::ostringstream csv;
      csv << "time_s,max_growth_rate_1_s,unstable_fraction,method_only_fraction\n";
      for (const auto& f : r["frames"]) {
        const double n = std::max(1.0, double(f["points"].get<long>()));
        csv << fmt(f["time_s"].get<double>()) << ',' << fmt(f["max_growth_rate_1_s"].get<double>())
            << ',' << fmt(f["volume_fraction"]["unstable"].get<double>()) << ','
            << fmt(f["method_only_unstable"].get<long>() / n) << '\n';
      }
      write_file_atomically(stem + "_history.csv", csv.str());
      figures::plot_audit_history(stem + "_history.csv", title, stem);
      std::cout << "wrote " << stem << ".png, " << stem << ".svg\n";
      return;
    }
    // the map's range: the 1st to 99th percentile of the points' principal stretches, with a
    // margin (a run that breaks up has a few wild states that would squash the picture)
    std::vector<std::pair<double, long>> l; // stretch, points
    double t0 = 1e300, t1 = -1e300;
    long total = 0;
    for (const AuditSample& s : a.samples) {
      const Mat<2> f = s.F.topLeftCorner<2, 2>();
      const Eigen::Vector2d e =
          Eigen::SelfAdjointEigenSolver<Mat<2>>(f.transpose() * f).eigenvalues().cwiseSqrt();
      l.emplace_back(e(0), s.points), l.emplace_back(e(1), s.points);
      total += 2 * s.points;
      t0 = std::min(t0, s.time), t1 = std::max(t1, s.time);
    }
    std::sort(l.begin(), l.end());
    auto quantile = [&](double q) {
      long seen = 0;
      for (const auto& [v, n] : l)
        if ((seen += n) >= q * total) return v;
      return l.back().first;
    };
    const double lo1 = quantile(0.01), hi1 = quantile(0.99), lo2 = lo1, hi2 = hi1;
    const double margin = std::max(0.05, 0.15 * (hi1 - lo1));
    MapRequest request;
    request.lambda1 = {std::max(0.05, lo1 - margin), hi1 + margin, 41};
    request.lambda2 = {std::max(0.05, lo2 - margin), hi2 + margin, 41};
    request.threads = options_.threads;
    const MapRun m = run_map_with_progress(a.spec, a.material, options_.stability, request);
    nlohmann::json side;
    side["what"] = "stable-domain map behind the audit picture";
    write_map(stem + "_map.csv", m.map, side);
    write_map(stem + "_exact_map.csv", m.exact, side);
    figures::DomainPanel p;
    p.title = title + " (states over its map)";
    p.map_csv = stem + "_map.csv";
    if (!m.map.boundary.empty()) p.boundary_csv = stem + "_map_boundary.csv";
    if (!m.exact.boundary.empty()) p.exact_boundary_csv = stem + "_exact_map_boundary.csv";
    p.output_stem = stem;
    // the states beside the picture, so that its .gp script redraws it wherever it is kept
    std::ifstream states(folder_ + "/audit_states.csv");
    std::ostringstream text;
    text << states.rdbuf();
    write_file_atomically(stem + "_states.csv", text.str());
    figures::plot_states_over_domain(p, stem + "_states.csv", t0, t1, request.lambda1.lo,
                                     request.lambda1.hi, request.lambda2.lo, request.lambda2.hi);
    std::cout << "wrote " << stem << ".png, " << stem << ".svg (states over the map of "
              << fmt(request.lambda1.lo) << " to " << fmt(request.lambda1.hi) << ")\n";
  }
};

} // namespace

std::unique_ptr<Command> add_audit_command(CLI::App& app, Invocation inv) {
  return std::make_unique<AuditCommand>(app, inv);
}

} // namespace mfstab::cli
