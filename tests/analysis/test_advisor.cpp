// The advisor: coverage equals the direct count of the analyser's and the material's verdicts,
// the Lagrangian kernel beats the Eulerian one under tension, pruning keeps the ranking with
// fewer states, the material's own instabilities do not count, and bad ranges are refused.
#include "mfstab/advisor.hpp"

#include <catch2/catch.hpp>

using namespace mfstab;

namespace {

Mat<2> stretch(double l1, double l2) {
  Mat<2> F;
  F << l1, 0.0, 0.0, l2;
  return F;
}

AdviceRequest small_request() {
  AdviceRequest r;
  r.material = NeoHookean{1e6, 0.2e6};
  for (double l2 : {0.95, 1.0, 1.05})
    for (double l1 : {0.9, 1.0, 1.1, 1.2})
      r.states.push_back(stretch(l1, l2));
  r.gradients = {GradientKind::corrected};
  r.integrations = {Integration::stress_points};
  r.arrangements = {Arrangement::triangles};
  r.weights = {WeightKind::quartic};
  r.supports = {2.0};
  r.threads = 1;
  return r;
}

} // namespace

TEST_CASE("Advisor: coverage is the direct count; the Lagrangian kernel is recommended",
          "[advise]") {
  AdviceRequest r = small_request();
  r.prune = false;
  const Advice a = advise(r);
  REQUIRE(a.ranked.size() == 2);
  CHECK(a.brute_force_states == 2 * 12);
  CHECK(a.states_analysed == a.brute_force_states);
  for (const CandidateScore& s : a.ranked) {
    // independent path: the analyser and the material verdict state by state
    const StateAnalyser<2> analyser(s.spec, r.material, r.stability);
    long covered = 0, counted = 0;
    for (const Mat<2>& F : r.states) {
      if (!in_stable_domain(exact_state<2>(r.material, r.density, F).verdict)) continue;
      ++counted;
      covered += in_stable_domain(analyser.analyse(F).verdict);
    }
    CHECK(s.coverage == Approx(double(covered) / double(counted)));
    CHECK(s.cost_s > 0.0);
  }
  CHECK(a.ranked[a.recommended].spec.kernel.frame == KernelFrame::lagrangian);
  CHECK(a.ranked[a.recommended].full_coverage());
  const CandidateScore& eulerian = a.ranked[1];
  CHECK(eulerian.spec.kernel.frame == KernelFrame::eulerian);
  CHECK(eulerian.coverage < 1.0);
  CHECK(eulerian.method_only > 0);
  CHECK(eulerian.worst_e_foldings > 0.0);
  // pruning: the same ranking, fewer states, the failing candidate's coverage flagged estimated
  r.prune = true;
  const Advice p = advise(r);
  CHECK(p.ranked[p.recommended].label == a.ranked[a.recommended].label);
  CHECK(p.states_analysed < a.states_analysed);
  CHECK(p.ranked[1].coverage_estimated);
}

TEST_CASE("Advisor: the material's own instabilities do not count; bad ranges refused",
          "[advise]") {
  AdviceRequest r = small_request();
  r.material = PaperHyperelastic{};
  r.kernels = {KernelFrame::lagrangian};
  r.states = {stretch(1.0, 1.0), stretch(2.2, 2.2), stretch(1.1, 0.95)}; // (2.2, 2.2): the
  const Advice a = advise(r); // material loses ellipticity there (Figure 1's exact domain)
  CHECK(a.material_stable_states == 2);
  CHECK(a.ranked[0].full_coverage());
  AdviceRequest bad = small_request();
  bad.kernels.clear();
  CHECK_THROWS_AS(advise(bad), InvalidInput);
  bad = small_request();
  bad.states.push_back(stretch(-0.5, 1.0));
  CHECK_THROWS_AS(advise(bad), InvalidInput);
  bad = small_request();
  bad.states = {};
  CHECK_THROWS_AS(advise(bad), InvalidInput);
}
