#include "mfstab/advisor.hpp"

#include "mfstab/discretisation.hpp"
#include "mfstab/io/atomic_file.hpp"
#include "mfstab/stability_map.hpp"
#include "mfstab/timing.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <unistd.h>

namespace mfstab {

void AdviceRequest::validate() const {
  if (states.empty()) throw InvalidInput("advise: the deformation range holds no state");
  for (std::size_t i = 0; i < states.size(); ++i)
    if (!states[i].allFinite() || !(states[i].determinant() > 0.0))
      throw InvalidInput("advise: state " + std::to_string(i) + " has det F = " +
                         num(states[i].determinant()) + " (stretches must be positive, det F > 0)");
  if (kernels.empty() || gradients.empty() || integrations.empty() || arrangements.empty() ||
      weights.empty() || supports.empty())
    throw InvalidInput("advise: the candidate set is empty (every one of kernels, gradients, "
                       "integrations, arrangements, weights and supports needs a value)");
  for (double r : supports)
    if (!(std::isfinite(r) && r > 1.0 && r <= 10.0))
      throw InvalidInput("advise: support " + num(r) + ": allowed (1, 10]");
  if (!(std::isfinite(density) && density > 0.0))
    throw InvalidInput("advise: density = " + num(density) + ": must be positive");
  if (!(std::isfinite(spacing) && spacing > 0.0))
    throw InvalidInput("advise: spacing = " + num(spacing) + ": must be positive");
  if (!(std::isfinite(min_softness) && min_softness >= 0.0 && min_softness < 1.0))
    throw InvalidInput("advise: min softness = " + num(min_softness) + ": allowed [0, 1)");
  stability.validate();
}

double measure_step_cost(const DiscretisationSpec& spec, const Material& material) {
  const int cells = 16;
  const InternalForce<2> force(periodic_patch<2>(spec, cells), spec.kernel, material);
  const Configuration<2> c =
      homogeneous_configuration<2>(force.model(), Mat<2>(Mat<2>::Identity()));
  std::vector<Vec<2>> f;
  std::vector<Mat<2>> F;
  AssemblyWorkspace<2> w;
  force.assemble(c, f, &F, nullptr, &w); // warm up
  std::vector<double> t;
  for (int r = 0; r < 7; ++r) {
    const auto t0 = Clock::now();
    force.assemble(c, f, &F, nullptr, &w);
    t.push_back(seconds_since(t0));
  }
  std::nth_element(t.begin(), t.begin() + 3, t.end());
  return t[3] / double(force.model().num_particles());
}

namespace {

std::string label_of(const DiscretisationSpec& s) {
  char support[16];
  std::snprintf(support, sizeof support, "%g", s.kernel.support_ratio);
  return to_string(s.kernel.frame) + "/" + to_string(s.kernel.gradient) + "/" +
         to_string(s.integration) + "/" + to_string(s.arrangement) + "/" +
         to_string(s.kernel.weight) + "/" + support;
}

std::vector<DiscretisationSpec> candidates(const AdviceRequest& r) {
  std::vector<DiscretisationSpec> out;
  for (KernelFrame k : r.kernels)
    for (GradientKind g : r.gradients) {
      if (k == KernelFrame::eulerian && g == GradientKind::sph) continue; // refused by the kernel
      for (Integration q : r.integrations)
        for (Arrangement a : r.arrangements)
          for (WeightKind w : r.weights)
            for (double s : r.supports) {
              DiscretisationSpec d;
              d.kernel.frame = k;
              d.kernel.gradient = g;
              d.integration = q;
              d.arrangement = a;
              d.kernel.weight = w;
              d.kernel.support_ratio = s;
              d.spacing = r.spacing;
              d.density = r.density;
              d.validate();
              out.push_back(d);
            }
    }
  if (out.empty()) { // every pair refused: only the Eulerian kernel with the SPH gradient is left
    std::string kernels, gradients;
    for (KernelFrame k : r.kernels)
      kernels += (kernels.empty() ? "" : ",") + to_string(k);
    for (GradientKind g : r.gradients)
      gradients += (gradients.empty() ? "" : ",") + to_string(g);
    throw InvalidInput("advise: kernels '" + kernels + "' with gradients '" + gradients +
                       "' leave no candidate: the Eulerian kernel does not offer the sph "
                       "gradient; allowed: add lagrangian to the kernels, or corrected or shepard "
                       "to the gradients");
  }
  return out;
}

// The corners of the states' bounding box in (F11, F22) (the nearest state to each) and the two
// states of largest first Piola stress: where a discretisation fails first, if anywhere.
std::vector<int> decisive_states(const AdviceRequest& r) {
  std::vector<int> d;
  auto nearest = [&](double a, double b) {
    int best = 0;
    double dist = 1e300;
    for (std::size_t i = 0; i < r.states.size(); ++i) {
      const double e = std::hypot(r.states[i](0, 0) - a, r.states[i](1, 1) - b);
      if (e < dist) dist = e, best = int(i);
    }
    return best;
  };
  double lo1 = 1e300, hi1 = -1e300, lo2 = 1e300, hi2 = -1e300;
  for (const Mat<2>& F : r.states) {
    lo1 = std::min(lo1, F(0, 0)), hi1 = std::max(hi1, F(0, 0));
    lo2 = std::min(lo2, F(1, 1)), hi2 = std::max(hi2, F(1, 1));
  }
  for (double a : {lo1, hi1})
    for (double b : {lo2, hi2})
      d.push_back(nearest(a, b));
  std::vector<std::pair<double, int>> stress;
  for (std::size_t i = 0; i < r.states.size(); ++i)
    stress.emplace_back(-first_piola(r.material, embed_in_3d<2, double>(r.states[i])).norm(),
                        int(i));
  std::sort(stress.begin(), stress.end());
  for (std::size_t i = 0; i < std::min<std::size_t>(2, stress.size()); ++i)
    d.push_back(stress[i].second);
  std::sort(d.begin(), d.end());
  d.erase(std::unique(d.begin(), d.end()), d.end());
  return d;
}

std::string machine_key() {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  std::string cpu;
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 1);
      break;
    }
  return std::string(host) + " |" + cpu;
}

} // namespace

Advice advise(const AdviceRequest& request) {
  request.validate();
  const std::vector<DiscretisationSpec> cands = candidates(request);
  const std::size_t ns = request.states.size();
  Advice advice;
  const auto t0 = Clock::now();
  // the material, once per state
  std::vector<Verdict> material(ns);
  for (std::size_t i = 0; i < ns; ++i) {
    material[i] = exact_state<2>(request.material, request.density, request.states[i]).verdict;
    advice.material_stable_states += in_stable_domain(material[i]);
  }
  if (advice.material_stable_states == 0)
    throw InvalidInput("advise: the material is unstable at every state of the range: no "
                       "discretisation can be stable there, nor should it be");
  const std::vector<int> decisive =
      request.decisive.empty() ? decisive_states(request) : request.decisive;
  std::vector<CandidateScore> scores(cands.size());
  std::atomic<int> done{0};
  parallel_for(int(cands.size()), request.threads, [&](int c) {
    CandidateScore& s = scores[c];
    s.spec = cands[c];
    s.label = label_of(cands[c]);
    const StateAnalyser<2> analyser(cands[c], request.material, request.stability);
    std::vector<char> seen(ns, 0);
    long covered = 0, counted = 0;
    double softest = 1e300;
    auto visit = [&](std::size_t i) {
      if (seen[i]) return;
      seen[i] = 1;
      ++s.states_analysed;
      if (!in_stable_domain(material[i])) return; // the material's own instability: not counted
      const StateResult<2> r = analyser.analyse(request.states[i]);
      ++counted;
      if (in_stable_domain(r.verdict)) {
        ++covered;
        softest = std::min(softest, r.min_normalised);
      } else {
        ++s.method_only;
        if (r.verdict == Verdict::unstable && r.max_omega > 0.0)
          s.worst_e_foldings = std::max(s.worst_e_foldings, r.growth_rate * 2.0 / r.max_omega);
      }
    };
    for (int i : decisive)
      visit(std::size_t(i));
    const bool pruned = request.prune && s.method_only > 0;
    for (std::size_t i = 0; i < ns; i += pruned ? 4 : 1)
      visit(i);
    s.coverage_estimated = pruned && ns > 1;
    s.coverage = counted > 0 ? double(covered) / double(counted) : 0.0;
    s.softest = covered > 0 ? softest : 0.0;
    s.soft = covered > 0 && softest < request.min_softness;
    if (request.progress) request.progress(0.9 * double(++done) / double(cands.size()));
  });
  advice.analysis_s = seconds_since(t0);
  for (const CandidateScore& s : scores)
    advice.states_analysed += s.states_analysed;
  advice.brute_force_states = long(cands.size()) * long(ns);

  // cost per particle-step, measured here (one candidate at a time: timings must not compete)
  const auto t1 = Clock::now();
  nlohmann::json cache = nlohmann::json::object();
  const std::string machine = machine_key();
  if (!request.cost_cache.empty()) {
    std::ifstream in(request.cost_cache);
    if (in) {
      try {
        in >> cache;
      } catch (const nlohmann::json::exception&) {
        cache = nlohmann::json::object(); // a damaged cache is measured afresh and rewritten
      }
    }
  }
  nlohmann::json& mine = cache[machine];
  for (CandidateScore& s : scores) {
    if (mine.contains(s.label) && mine[s.label].is_number()) {
      s.cost_s = mine[s.label].get<double>();
      ++advice.costs_cached;
    } else {
      s.cost_s = measure_step_cost(s.spec, request.material);
      mine[s.label] = s.cost_s;
      ++advice.costs_measured;
    }
  }
  if (!request.cost_cache.empty() && advice.costs_measured > 0)
    write_file_atomically(request.cost_cache, cache.dump(1) + "\n");
  advice.cost_s = seconds_since(t1);
  if (request.progress) request.progress(1.0);

  // rank: full coverage without soft modes by cost, full coverage by cost, then by coverage
  std::sort(scores.begin(), scores.end(), [](const CandidateScore& a, const CandidateScore& b) {
    if (a.full_coverage() != b.full_coverage()) return a.full_coverage();
    if (a.full_coverage() && a.soft != b.soft) return !a.soft;
    if (a.full_coverage()) return a.cost_s < b.cost_s;
    if (a.coverage != b.coverage) return a.coverage > b.coverage;
    return a.cost_s < b.cost_s;
  });
  advice.ranked = std::move(scores);
  advice.recommended = advice.ranked.empty() ? -1 : 0;
  return advice;
}

} // namespace mfstab
