#include "mfstab/stabilisation_criterion.hpp"

#include "mfstab/timing.hpp"

#include <algorithm>
#include <memory>

namespace mfstab {

namespace {

// A state's first good index from `from` upwards (n: none), by `bad` at each alpha index.
template <class Bad>
int first_good(int from, int n, Bad bad) {
  int i = from;
  while (i < n && bad(i))
    ++i;
  return i;
}

} // namespace

template <int dim>
StabilisationChoice choose_stabilisation(const DiscretisationSpec& spec, const J2Plasticity& j2,
                                         const std::vector<J2AuditedPoint>& states,
                                         const GridRange& alphas, const AuditOptions& options) {
  alphas.validate("--stabilisation", false);
  if (spec.kernel.frame != KernelFrame::lagrangian)
    throw InvalidInput("--stabilisation: the run's kernel is " + to_string(spec.kernel.frame) +
                       "; the non-affine stabilisation is a term of the Lagrangian kernel");
  const auto t0 = Clock::now();
  StabilisationChoice c;
  std::vector<std::unique_ptr<StateAnalyser<dim>>> analysers; // one per alpha
  for (int a = 0; a < alphas.n; ++a) {
    c.alphas.push_back(alphas.value(a));
    DiscretisationSpec s = spec;
    s.kernel.stabilisation = c.alphas.back();
    analysers.push_back(std::make_unique<StateAnalyser<dim>>(
        s, J2Point{j2, J2State{}, J2Branch::elastic}, options.stability));
  }
  const int n = alphas.n;
  int lo_mo = 0, lo_soft = 0; // the largest first good indices so far
  const std::size_t chunk = 64;
  for (std::size_t c0 = 0; c0 < states.size(); c0 += chunk) {
    const std::size_t nc = std::min(chunk, states.size() - c0);
    std::vector<int> mo(nc), soft(nc);
    std::vector<long> count(nc, 0);
    parallel_for(int(nc), options.threads, [&](int i) {
      const J2AuditedPoint& p = states[c0 + std::size_t(i)];
      std::vector<std::optional<AuditedState>> at(static_cast<std::size_t>(n)); // by alpha index
      auto state = [&](int a) -> const AuditedState& {
        if (!at[std::size_t(a)]) {
          at[std::size_t(a)] = audit_j2_state<dim>(*analysers[std::size_t(a)], j2, p,
                                                   options.stability.zero_tolerance);
          ++count[std::size_t(i)];
        }
        return *at[std::size_t(a)];
      };
      mo[std::size_t(i)] =
          first_good(lo_mo, n, [&](int a) { return state(a).method_only_unstable(); });
      soft[std::size_t(i)] = first_good(std::max(lo_soft, mo[std::size_t(i)]), n, [&](int a) {
        return state(a).method_only_unstable() || state(a).soft_mode(options.min_softness);
      });
    });
    for (std::size_t i = 0; i < nc; ++i) {
      c.analyses += count[i];
      const J2AuditedPoint& p = states[c0 + i];
      auto below = [&](int a) {
        return audit_j2_state<dim>(*analysers[std::size_t(a)], j2, p,
                                   options.stability.zero_tolerance);
      };
      if (mo[i] > lo_mo)
        lo_mo = mo[i], c.decided_method_only = p, c.method_only_below = below(mo[i] - 1);
      if (soft[i] > lo_soft)
        lo_soft = soft[i], c.decided_soft_mode = p, c.soft_mode_below = below(soft[i] - 1);
    }
  }
  if (lo_mo < n) c.no_method_only = lo_mo;
  if (lo_soft < n) c.no_soft_mode = lo_soft;
  c.states = long(states.size());
  c.seconds = seconds_since(t0);
  return c;
}

namespace {

nlohmann::json matrix_json(const Mat3& M) {
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 3; ++i)
    rows.push_back({M(i, 0), M(i, 1), M(i, 2)});
  return rows;
}

nlohmann::json decided_json(const std::optional<J2AuditedPoint>& p,
                            const std::optional<AuditedState>& below) {
  if (!p) return nullptr;
  return {{"F", matrix_json(p->F)},
          {"plastic_metric_inverse", matrix_json(p->history.plastic_metric_inverse)},
          {"equivalent_plastic_strain", p->history.eps_p},
          {"one_step_below",
           {{"verdict", to_string(below->verdict)},
            {"material_verdict", to_string(below->material)},
            {"min_normalised", below->min_normalised},
            {"material_min_normalised", below->material_min_normalised},
            {"growth_rate_1_s", below->growth_rate},
            {"plastic_loading", below->plastic == 1}}}};
}

} // namespace

nlohmann::json stabilisation_json(const StabilisationChoice& c, double min_softness) {
  auto alpha = [&](const std::optional<int>& i) -> nlohmann::json {
    if (!i) return nullptr;
    return c.alphas[std::size_t(*i)];
  };
  return {{"what", "the smallest alpha of the grid with no method-only instability (and with no "
                   "soft mode either) at any audited J2 state of the run"},
          {"alphas", c.alphas},
          {"min_softness", min_softness},
          {"no_method_only_alpha", alpha(c.no_method_only)},
          {"no_soft_mode_alpha", alpha(c.no_soft_mode)},
          {"decided_method_only", decided_json(c.decided_method_only, c.method_only_below)},
          {"decided_soft_mode", decided_json(c.decided_soft_mode, c.soft_mode_below)},
          {"states", c.states},
          {"analyses", c.analyses},
          {"seconds", c.seconds}};
}

template StabilisationChoice choose_stabilisation<2>(const DiscretisationSpec&, const J2Plasticity&,
                                                     const std::vector<J2AuditedPoint>&,
                                                     const GridRange&, const AuditOptions&);
template StabilisationChoice choose_stabilisation<3>(const DiscretisationSpec&, const J2Plasticity&,
                                                     const std::vector<J2AuditedPoint>&,
                                                     const GridRange&, const AuditOptions&);

} // namespace mfstab
