// The audit of J2 states (j2_state_auditor.hpp): every cluster is analysed at its first point's
// own state, equal to analyse_j2_state on the discretisation spec (a path that builds its own
// analyser); points on the yield surface take the consistent tangent, points inside the elastic
// one; the stabilisation criterion (stabilisation_criterion.hpp) equals the brute force over its
// alpha grid; a scheme whose points do not carry F and a negative plastic strain are refused.
#include "mfstab/j2_state_analysis.hpp"
#include "mfstab/j2_state_auditor.hpp"
#include "mfstab/stabilisation_criterion.hpp"

#include <catch2/catch.hpp>

using namespace mfstab;

namespace {

const J2Plasticity copper{117e9, 0.35, 400e6, 100e6};

DiscretisationSpec lattice() {
  DiscretisationSpec s;
  s.density = 8930.0;
  return s;
}

AuditOptions quick() {
  AuditOptions o;
  o.stability.k_samples = 6;
  o.threads = 2;
  return o;
}

// Plane states driven from the virgin history by the solver's update: each F with the history
// h_n+1 it commits (on the yield surface when it yielded), and the virgin state at a small strain.
std::vector<J2AuditedPoint> plane_states() {
  std::vector<J2AuditedPoint> out;
  for (const double c : {0.999, 0.97, 0.9, 0.8, 0.7})
    for (const double shear : {0.0, 0.05, 0.2}) {
      Mat3 F = Mat3::Identity();
      F(0, 0) = c, F(1, 1) = 1.0 / c, F(0, 1) = shear; // plane, isochoric stretch and shear
      out.push_back({F, j2_update(copper, F, J2State{}).state});
    }
  return out;
}

std::vector<Mat3> all_F(const std::vector<J2AuditedPoint>& p) {
  std::vector<Mat3> F;
  for (const auto& x : p)
    F.push_back(x.F);
  return F;
}

std::vector<J2State> all_h(const std::vector<J2AuditedPoint>& p) {
  std::vector<J2State> h;
  for (const auto& x : p)
    h.push_back(x.history);
  return h;
}

} // namespace

TEST_CASE("The J2 audit analyses each point's own plastic state", "[j2][audit]") {
  std::vector<J2AuditedPoint> states = plane_states();
  J2AuditedPoint twin = states[7]; // within the tolerance of a state: the same cluster
  twin.F(0, 1) += 2e-5;
  twin.history = j2_update(copper, twin.F, J2State{}).state;
  states.push_back(twin);
  const AuditOptions o = quick();
  J2StateAuditor<2> auditor(lattice(), copper, o);
  const std::vector<int> c = auditor.audit(all_F(states), all_h(states));
  REQUIRE(auditor.clusters() == int(states.size()) - 1);
  CHECK(c.back() == c[7]);
  int loading = 0;
  for (std::size_t p = 0; p + 1 < states.size(); ++p) {
    const AuditedState& s = auditor.state(c[p]);
    const Mat<2> F = states[p].F.topLeftCorner<2, 2>();
    const J2StateVerdicts<2> v =
        analyse_j2_state<2>(lattice(), copper, F, states[p].history, o.stability);
    INFO("state " << p << ": eps_p " << states[p].history.eps_p << ", " << v.pair.position());
    CHECK(s.verdict == v.loading.verdict);
    CHECK(s.min_normalised == Approx(v.loading.min_normalised).epsilon(1e-9).margin(1e-12));
    CHECK(s.material == v.loading_material.verdict);
    CHECK(s.material_min_normalised == Approx(v.loading_material.min_normalised).epsilon(1e-9));
    CHECK(s.unloading == v.unloading.verdict);
    CHECK(s.plastic == (states[p].history.eps_p > 0.0 ? 1 : 0));
    loading += s.plastic;
    if (s.plastic == 1) { // the consistent tangent is far softer than the elastic one
      CHECK(std::abs(v.pair.yield_function) <= yield_tolerance);
      CHECK(s.material_min_normalised < 0.1 * v.unloading_material.min_normalised);
    }
  }
  CHECK(loading >= 10);
}

TEST_CASE("The stabilisation criterion equals the brute force over its grid", "[j2][audit]") {
  const std::vector<J2AuditedPoint> states = plane_states();
  AuditOptions o = quick();
  o.min_softness = 0.5;
  const GridRange alphas{0.0, 0.4, 5};
  const StabilisationChoice c = choose_stabilisation<2>(lattice(), copper, states, alphas, o);
  // brute force: every state at every alpha
  int need_mo = 0, need_soft = 0;
  for (int a = alphas.n - 1; a >= 0; --a) {
    DiscretisationSpec s = lattice();
    s.kernel.stabilisation = alphas.value(a);
    const StateAnalyser<2> analyser(s, J2Point{copper, J2State{}, J2Branch::elastic}, o.stability);
    for (const J2AuditedPoint& p : states) {
      const AuditedState r = audit_j2_state<2>(analyser, copper, p, o.stability.zero_tolerance);
      if (r.method_only_unstable()) need_mo = std::max(need_mo, a + 1);
      if (r.method_only_unstable() || r.soft_mode(o.min_softness))
        need_soft = std::max(need_soft, a + 1);
    }
  }
  INFO("brute force: " << need_mo << ", " << need_soft);
  REQUIRE(need_soft > 0); // the grid's first alpha has a soft mode: the search has work to do
  CHECK(c.no_method_only.value_or(alphas.n) == need_mo);
  CHECK(c.no_soft_mode.value_or(alphas.n) == need_soft);
  CHECK(c.analyses < long(states.size()) * alphas.n);
}

TEST_CASE("The J2 audit refuses schemes without history and negative plastic strains",
          "[j2][audit]") {
  DiscretisationSpec shepard = lattice();
  shepard.kernel.gradient = GradientKind::shepard;
  CHECK_THROWS_WITH(J2StateAuditor<2>(shepard, copper, quick()),
                    Catch::Contains("one history cannot be every point's"));
  J2StateAuditor<2> auditor(lattice(), copper, quick());
  J2State negative;
  negative.eps_p = -0.1;
  CHECK_THROWS_WITH(auditor.audit({Mat3::Identity(), Mat3::Identity()}, {J2State{}, negative}),
                    Catch::Contains("point 1") && Catch::Contains("eps_p = -0.1"));
}
