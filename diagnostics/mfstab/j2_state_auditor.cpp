#include "mfstab/j2_state_auditor.hpp"

#include "mfstab/j2_state_analysis.hpp"
#include "mfstab/stability_map.hpp"
#include "mfstab/timing.hpp"

#include <cmath>

namespace mfstab {

namespace {

// A strained state at which the scheme check sees whether every point carries F (at F = I every
// scheme does).
template <int dim>
Mat<dim> probe_state() {
  Mat<dim> F = Mat<dim>::Identity();
  F(0, 0) = 1.07, F(0, dim - 1) = 0.04, F(dim - 1, 0) = -0.02, F(dim - 1, dim - 1) = 0.95;
  return F;
}

template <int dim>
J2Point elastic_point(const J2Plasticity& j2) {
  return J2Point{j2, J2State{}, J2Branch::elastic};
}

} // namespace

template <int dim>
AuditedState audit_j2_state(const StateAnalyser<dim>& analyser, const J2Plasticity& j2,
                            const J2AuditedPoint& p, double zero_tolerance) {
  const Mat<dim> F = p.F.topLeftCorner<dim, dim>();
  const J2StateVerdicts<dim> v = analyse_j2_state<dim>(analyser, j2, F, p.history, zero_tolerance);
  AuditedState s;
  const StateResult<dim>& r = v.loading; // the solver's branch (elastic inside the yield surface)
  s.verdict = r.verdict;
  s.growth_rate = r.growth_rate;
  s.min_normalised = r.min_normalised;
  s.reason = r.reason;
  for (int a = 0; a < dim; ++a)
    s.k_critical(a) = r.k_critical(a);
  s.material = v.loading_material.verdict;
  s.material_min_normalised = v.loading_material.min_normalised; // min_N Q / mu0
  s.plastic = v.pair.yield_function < -yield_tolerance ? 0 : 1;  // as j2_point_pair branches
  s.unloading = v.unloading.verdict;
  return s;
}

template <int dim>
J2StateAuditor<dim>::J2StateAuditor(const DiscretisationSpec& spec, const J2Plasticity& j2,
                                    AuditOptions options)
    : analyser_(spec, elastic_point<dim>(j2), options.stability), j2_(j2),
      options_(std::move(options)) {
  options_.validate();
  require_history_carrying<dim>(spec, elastic_point<dim>(j2), probe_state<dim>());
}

template <int dim>
std::vector<int> J2StateAuditor<dim>::audit(const std::vector<Mat3>& F,
                                            const std::vector<J2State>& history) {
  if (history.size() != F.size())
    throw InvalidInput("J2 audit: " + std::to_string(history.size()) + " histories for " +
                       std::to_string(F.size()) + " points (every point carries one)");
  std::vector<int> cluster(F.size());
  std::vector<int> fresh;
  const double tol = options_.tolerance;
  for (std::size_t p = 0; p < F.size(); ++p) {
    const J2State& h = history[p];
    double f = 0.0;
    try {
      f = j2_point_pair(j2_, F[p], h).yield_function; // checks det F, C^p^-1, eps_p >= 0
    } catch (const InvalidInput& e) {
      throw InvalidInput("point " + std::to_string(p) + ": " + e.what());
    }
    Key key{};
    std::size_t n = 0;
    auto round = [&](double x) {
      if (!(std::abs(x / tol) < 1e15))
        throw InvalidInput("point " + std::to_string(p) + ": entry " + num(x) +
                           " too large for the clustering tolerance " + num(tol));
      key[n++] = std::lround(x / tol);
    };
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        round(F[p](i, j));
    const Mat3& C = h.plastic_metric_inverse;
    for (const auto& [i, j] : {std::pair{0, 0}, {1, 1}, {2, 2}, {0, 1}, {1, 2}, {0, 2}})
      round(C(i, j));
    round(h.eps_p);
    key[n] = f >= -yield_tolerance ? 1 : 0;
    const auto [it, is_new] = index_.emplace(key, int(points_.size()));
    cluster[p] = it->second;
    if (!is_new) continue;
    points_.push_back({F[p], h});
    states_.emplace_back();
    fresh.push_back(it->second);
  }
  const auto t0 = Clock::now();
  parallel_for(int(fresh.size()), options_.threads, [&](int i) {
    const int c = fresh[std::size_t(i)];
    states_[std::size_t(c)] = audit_j2_state<dim>(analyser_, j2_, points_[std::size_t(c)],
                                                  options_.stability.zero_tolerance);
  });
  seconds_ += seconds_since(t0);
  return cluster;
}

template class J2StateAuditor<2>;
template class J2StateAuditor<3>;
template AuditedState audit_j2_state<2>(const StateAnalyser<2>&, const J2Plasticity&,
                                        const J2AuditedPoint&, double);
template AuditedState audit_j2_state<3>(const StateAnalyser<3>&, const J2Plasticity&,
                                        const J2AuditedPoint&, double);

} // namespace mfstab
