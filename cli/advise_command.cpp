// mfstab advise: the cheapest discretisation that stays stable over a deformation range (a box of
// stretches, a list of F, or the states of a finished run), ranked on stable coverage against
// the cost per particle-step (analysis/mfstab/advisor.hpp).
#include "command.hpp"
#include "options.hpp"
#include "output.hpp"
#include "plots.hpp"

#include "mfstab/advisor.hpp"
#include "mfstab/all_scene_kinds.hpp"
#include "mfstab/audit.hpp"
#include "mfstab/io/atomic_file.hpp"
#include "mfstab/stability_map.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>
#include <unistd.h>

namespace mfstab::cli {

namespace {

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, sep);)
    if (!item.empty()) out.push_back(item);
  return out;
}

template <class T, class Parse>
std::vector<T> list_of(const std::string& text, const std::string& option, Parse parse) {
  std::vector<T> out;
  for (const std::string& item : split(text, ','))
    out.push_back(parse(item));
  if (out.empty()) throw InvalidInput(option + " = '" + text + "': the candidate set is empty");
  return out;
}

// "a,b,c": each a name of E.
template <class E>
std::vector<E> enum_list(const std::string& text, const std::string& option) {
  return list_of<E>(text, option,
                    [&](const std::string& item) { return parse_enum<E>(item, option); });
}

class AdviseCommand : public Command {
public:
  AdviseCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("advise", "the cheapest discretisation that stays stable over "
                                             "a deformation range, ranked against its cost"),
                inv) {
    add_material_options(*app_, material_);
    app_->add_option("--lambda1", lambda1_, "range of lambda1, lo:hi:n (a box with --lambda2)");
    app_->add_option("--lambda2", lambda2_, "range of lambda2, lo:hi:n");
    app_->add_option("--states", states_,
                     "plane states F11,F12,F21,F22 separated by ';' (instead of a box)");
    app_->add_option("--run", run_, "a finished run folder of mfstab run (2D): its audited states");
    app_->add_option("--kernels", kernels_, "candidate kernels")->capture_default_str();
    app_->add_option("--gradients", gradients_, "candidate gradients")->capture_default_str();
    app_->add_option("--integrations", integrations_, "candidate quadratures")
        ->capture_default_str();
    app_->add_option("--arrangements", arrangements_, "candidate arrangements")
        ->capture_default_str();
    app_->add_option("--weights", weights_, "candidate weights")->capture_default_str();
    app_->add_option("--supports", supports_, "candidate supports R0/h, lo:hi:n or a,b,c")
        ->capture_default_str();
    app_->add_option("--spacing", spacing_, "particle spacing h (m)")->capture_default_str();
    app_->add_option("--density", density_, "rho0 (kg/m^3)")->capture_default_str();
    app_->add_option("--k-samples", k_samples_, "wave-vector samples per half axis")
        ->capture_default_str();
    app_->add_option("--min-softness", min_softness_,
                     "a covered state whose softest mode min Re(mu)/(mu0 V0 |k|^2) is below "
                     "this has spurious zero-energy modes; such candidates rank after the others")
        ->capture_default_str();
    app_->add_flag("--no-prune", no_prune_,
                   "analyse every candidate at every state (the brute-force grid)");
    app_->add_option("--threads", threads_, "threads (0: all)")->capture_default_str();
    app_->add_option("--output-dir", output_dir_, "folder for advice.csv, .json and the chart")
        ->capture_default_str();
  }

  int run() override {
    AdviceRequest r;
    r.material = material_.to_material();
    r.density = density_;
    r.spacing = spacing_;
    r.kernels = enum_list<KernelFrame>(kernels_, "--kernels");
    r.gradients = enum_list<GradientKind>(gradients_, "--gradients");
    r.integrations = enum_list<Integration>(integrations_, "--integrations");
    r.arrangements = enum_list<Arrangement>(arrangements_, "--arrangements");
    for (Arrangement a : r.arrangements)
      if (a == Arrangement::tetrahedra)
        throw InvalidInput("--arrangements: tetrahedra is 3D; the advisor takes plane states");
    r.weights = enum_list<WeightKind>(weights_, "--weights");
    r.supports = supports();
    r.stability.k_samples = k_samples_;
    r.prune = !no_prune_;
    r.min_softness = min_softness_;
    r.threads = threads_;
    std::string range = states();
    r.states = states_list_;
    const char* home = std::getenv("HOME");
    if (home) r.cost_cache = std::string(home) + "/.cache/mfstab/advisor_costs.json";
    if (!r.cost_cache.empty())
      std::filesystem::create_directories(std::filesystem::path(r.cost_cache).parent_path());
    if (::isatty(2))
      r.progress = [](double f) {
        std::cerr << "\radvise: " << int(100 * f + 0.5) << "%" << std::flush;
        if (f >= 1.0) std::cerr << "\n";
      };
    r.validate();
    const Advice a = advise(r);
    print(a, range);
    write(a, r, range);
    return 0;
  }

private:
  MaterialOptions material_;
  std::string lambda1_, lambda2_, states_, run_;
  std::string kernels_ = "lagrangian,eulerian", gradients_ = "corrected,shepard,sph",
              integrations_ = "nodal,stress-points", arrangements_ = "centre,triangles",
              weights_ = "quartic,cubic,wendland-c2", supports_ = "1.5:3:4";
  double spacing_ = 1e-3, density_ = 1000.0, min_softness_ = 1e-3;
  int k_samples_ = 8, threads_ = 0;
  bool no_prune_ = false;
  std::string output_dir_ = "advice";
  std::vector<Mat<2>> states_list_;

  std::vector<double> supports() const {
    if (supports_.find(':') != std::string::npos) {
      const GridRange g = GridRange::parse(supports_, "--supports");
      std::vector<double> v;
      for (int i = 0; i < g.n; ++i)
        v.push_back(g.value(i));
      return v;
    }
    return list_of<double>(supports_, "--supports", [](const std::string& t) {
      char* end = nullptr;
      const double v = std::strtod(t.c_str(), &end);
      if (*end || !std::isfinite(v)) throw InvalidInput("--supports: '" + t + "' is not a number");
      return v;
    });
  }

  // Fills states_list_ from the one range given; returns its description.
  std::string states() {
    const int given = (!lambda1_.empty() || !lambda2_.empty()) + !states_.empty() + !run_.empty();
    if (given != 1)
      throw InvalidInput("give the deformation range once: --lambda1/--lambda2 (a box), --states "
                         "or --run (" +
                         std::to_string(given) + " given)");
    if (!run_.empty()) {
      AuditOptions o;
      o.threads = threads_;
      o.stability.k_samples = k_samples_;
      const RunAudit audit = audit_run(run_, all_scene_kinds(), o);
      if (audit.dim != 2)
        throw InvalidInput("--run '" + run_ + "': a " + std::to_string(audit.dim) +
                           "D run; the advisor takes plane (2D) runs");
      std::set<std::vector<double>> seen;
      for (const AuditSample& s : audit.samples) {
        const std::vector<double> key{s.F(0, 0), s.F(0, 1), s.F(1, 0), s.F(1, 1)};
        if (seen.insert(key).second) states_list_.push_back(s.F.topLeftCorner<2, 2>());
      }
      return "the " + std::to_string(states_list_.size()) + " distinct states of the run " + run_;
    }
    if (!states_.empty()) {
      for (const std::string& item : split(states_, ';')) {
        const auto v = split(item, ',');
        if (v.size() != 4)
          throw InvalidInput("--states: '" + item + "' has " + std::to_string(v.size()) +
                             " numbers, expected F11,F12,F21,F22");
        Mat<2> F;
        for (int i = 0; i < 4; ++i) {
          char* end = nullptr;
          F(i / 2, i % 2) = std::strtod(v[i].c_str(), &end);
          if (*end || !std::isfinite(F(i / 2, i % 2)))
            throw InvalidInput("--states: '" + v[i] + "' is not a finite number");
        }
        states_list_.push_back(F);
      }
      return std::to_string(states_list_.size()) + " listed states";
    }
    const GridRange g1 = GridRange::parse(lambda1_.empty() ? "1:1:1" : lambda1_, "--lambda1");
    const GridRange g2 = GridRange::parse(lambda2_.empty() ? "1:1:1" : lambda2_, "--lambda2");
    if (double(g1.n) * g2.n > 1e6)
      throw InvalidInput("--lambda1 x --lambda2: " + num(double(g1.n) * g2.n) +
                         " states, allowed up to 1e6");
    for (int j = 0; j < g2.n; ++j)
      for (int i = 0; i < g1.n; ++i)
        states_list_.push_back(plane_stretch(g1.value(i), g2.value(j)));
    return "lambda1 " + (lambda1_.empty() ? std::string("1") : lambda1_) + " x lambda2 " +
           (lambda2_.empty() ? std::string("1") : lambda2_);
  }

  static void print(const Advice& a, const std::string& range) {
    std::cout << "advise over " << range << " (" << a.material_stable_states
              << " states where the material is stable)\n"
              << "rank  candidate (kernel/gradient/quadrature/arrangement/weight/support)  "
                 "coverage  e-fold/step  softest   cost (ns/particle-step)\n";
    const std::size_t shown = std::min<std::size_t>(a.ranked.size(), 15);
    for (std::size_t i = 0; i < shown; ++i) {
      const CandidateScore& s = a.ranked[i];
      char line[256];
      std::snprintf(line, sizeof line, "%4zu  %-62s %7.3f%s %11.4g %9.3g%s %10.4g\n", i + 1,
                    s.label.c_str(), s.coverage, s.coverage_estimated ? "~" : " ",
                    s.worst_e_foldings, s.softest, s.soft ? "*" : " ", 1e9 * s.cost_s);
      std::cout << line;
    }
    if (a.ranked.size() > shown)
      std::cout << "      ... " << a.ranked.size() - shown << " more in advice.csv\n";
    const CandidateScore& best = a.ranked[a.recommended];
    std::cout << "recommended: " << best.label
              << (!best.full_coverage() ? " (none covers the whole range: the best coverage)"
                  : best.soft           ? " (the cheapest stable over the whole range; every such "
                                          "candidate has spurious soft modes)"
                              : " (the cheapest stable over the whole range without spurious "
                                "soft modes)")
              << "\nstates analysed: " << a.states_analysed << " of the brute-force "
              << a.brute_force_states << " ("
              << fmt(double(a.brute_force_states) / std::max(1L, a.states_analysed))
              << " x fewer) in " << fmt(a.analysis_s) << " s; costs: " << a.costs_measured
              << " measured, " << a.costs_cached << " from this machine's cache, " << fmt(a.cost_s)
              << " s (~: coverage estimated on every 4th state, a candidate "
              << "that failed at a decisive state; *: spurious soft modes)\n";
  }

  void write(const Advice& a, const AdviceRequest& r, const std::string& range) const {
    std::filesystem::create_directories(output_dir_);
    std::ostringstream csv, front;
    csv << "rank,label,kernel,gradient,integration,arrangement,weight,support,coverage,"
           "coverage_estimated,method_only_states,worst_e_foldings_per_step,softest_mode,"
           "cost_s_per_particle_step,states_analysed,soft_modes\n";
    nlohmann::json j = provenance(invocation_.argc, invocation_.argv);
    j["what"] = "discretisation advice: stable coverage against cost";
    j["range"] = range;
    j["states"] = r.states.size();
    j["material"] = to_json(r.material);
    j["material_stable_states"] = a.material_stable_states;
    j["states_analysed"] = a.states_analysed;
    j["brute_force_states"] = a.brute_force_states;
    j["analysis_s"] = a.analysis_s;
    j["cost_measurement_s"] = a.cost_s;
    j["recommended"] = a.ranked[a.recommended].label;
    j["columns"] = {{"coverage", "fraction of the material-stable states where the method is "
                                 "stable or neutral"},
                    {"worst_e_foldings_per_step", "max Im(omega) 2/omega_max of the method-only "
                                                  "instabilities"},
                    {"softest_mode", "min over covered states of min Re(mu)/(mu0 V0 |k|^2)"},
                    {"cost_s_per_particle_step", "force assembly, s per particle per step"}};
    nlohmann::json rows = nlohmann::json::array();
    std::vector<std::pair<double, double>> points;
    for (std::size_t i = 0; i < a.ranked.size(); ++i) {
      const CandidateScore& s = a.ranked[i];
      csv << i + 1 << ',' << s.label << ',' << to_string(s.spec.kernel.frame) << ','
          << to_string(s.spec.kernel.gradient) << ',' << to_string(s.spec.integration) << ','
          << to_string(s.spec.arrangement) << ',' << to_string(s.spec.kernel.weight) << ','
          << fmt(s.spec.kernel.support_ratio) << ',' << fmt(s.coverage) << ','
          << (s.coverage_estimated ? 1 : 0) << ',' << s.method_only << ','
          << fmt(s.worst_e_foldings) << ',' << fmt(s.softest) << ',' << fmt(s.cost_s) << ','
          << s.states_analysed << ',' << (s.soft ? 1 : 0) << '\n';
      rows.push_back({{"label", s.label},
                      {"coverage", s.coverage},
                      {"coverage_estimated", s.coverage_estimated},
                      {"method_only_states", s.method_only},
                      {"worst_e_foldings_per_step", s.worst_e_foldings},
                      {"softest_mode", s.softest},
                      {"soft_modes", s.soft},
                      {"cost_s_per_particle_step", s.cost_s}});
      points.emplace_back(s.cost_s, s.coverage);
    }
    j["candidates"] = rows;
    // the Pareto front: no cheaper candidate covers more
    std::sort(points.begin(), points.end());
    front << "cost_s_per_particle_step,coverage\n";
    double best = -1.0;
    for (const auto& [c, v] : points)
      if (v > best) front << fmt(c) << ',' << fmt(v) << '\n', best = v;
    const std::string stem = output_dir_ + "/advice";
    write_file_atomically(stem + "_front.csv", front.str());
    write_file_atomically(stem + ".json", j.dump(2) + "\n");
    write_file_atomically(stem + ".csv", csv.str());
    const CandidateScore& rec = a.ranked[a.recommended];
    figures::plot_advice(stem + ".csv", 14, 9, stem + "_front.csv", rec.cost_s, rec.coverage,
                         "advice: " + material_name(r.material) + " over " + range, stem);
    std::cout << "wrote " << stem << ".csv, .json, .png, .svg\n";
  }
};

} // namespace

std::unique_ptr<Command> add_advise_command(CLI::App& app, Invocation inv) {
  return std::make_unique<AdviseCommand>(app, inv);
}

} // namespace mfstab::cli
