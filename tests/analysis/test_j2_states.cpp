// The analysis of J2 states (j2_state_analysis.hpp): a virgin state inside the yield surface gives
// the Hencky material's verdicts on every scheme and both paths (the closed form with Hencky's
// own closed-form tangent, the general path by AD of the force through the J2 return); a state on
// the yield surface softens the acoustic tensor on loading and not on unloading; the schemes that
// cannot carry one history are refused.
#include "mfstab/j2_state_analysis.hpp"

#include <catch2/catch.hpp>

using namespace mfstab;

namespace {

const J2Plasticity copper{117e9, 0.35, 400e6, 100e6};

DiscretisationSpec scheme(KernelFrame frame, Integration integration) {
  DiscretisationSpec s;
  s.kernel.frame = frame;
  s.integration = integration;
  s.density = 8930.0;
  return s;
}

void require_same(const StateResult<2>& a, const StateResult<2>& b) {
  CHECK(a.verdict == b.verdict);
  CHECK(a.min_normalised == Approx(b.min_normalised).epsilon(1e-7).margin(1e-9));
  CHECK(a.growth_rate == Approx(b.growth_rate).epsilon(1e-6).margin(1e-6 * (1.0 + b.max_omega)));
}

} // namespace

TEST_CASE("A virgin J2 state inside the yield surface has the Hencky verdicts", "[j2][analysis]") {
  const Mat<2> F = (Mat<2>() << 0.998, 0.001, 0.0, 1.001).finished();
  const Hencky hencky{copper.shear_modulus(), copper.lame_lambda()};
  for (const KernelFrame frame : {KernelFrame::lagrangian, KernelFrame::eulerian})
    for (const Integration integration : {Integration::stress_points, Integration::nodal})
      for (const bool fast : {true, false}) {
        const DiscretisationSpec spec = scheme(frame, integration);
        StabilityOptions options;
        options.fast_path = fast;
        options.k_samples = 8;
        const J2StateVerdicts<2> v = analyse_j2_state<2>(spec, copper, F, J2State{}, options);
        REQUIRE(v.pair.yield_function < -0.1);
        const StateResult<2> h = StateAnalyser<2>(spec, hencky, options).analyse(F);
        const StateResult<2> hm = exact_state<2>(hencky, spec.density, F, options.zero_tolerance);
        INFO(to_string(frame) << " kernel, " << to_string(integration) << ", fast " << fast);
        require_same(v.loading, h);
        require_same(v.unloading, h);
        require_same(v.loading_material, hm);
        require_same(v.unloading_material, hm);
      }
}

TEST_CASE("On the yield surface the consistent tangent softens the acoustic tensor",
          "[j2][analysis]") {
  // plane-strain shear to beyond yield from the virgin state; the history committed at F
  Mat3 F3 = Mat3::Identity();
  F3(0, 1) = 0.01;
  const J2State h = j2_update(copper, F3, J2State{}).state;
  REQUIRE(h.eps_p > 0.0);
  const Mat<2> F = F3.topLeftCorner<2, 2>();
  StabilityOptions options;
  options.k_samples = 8;
  const J2StateVerdicts<2> v = analyse_j2_state<2>(
      scheme(KernelFrame::lagrangian, Integration::stress_points), copper, F, h, options);
  CHECK(std::abs(v.pair.yield_function) <= yield_tolerance);
  CHECK(v.pair.position() == "on the yield surface");
  // elastic unloading: shear modulus G; plastic loading: the shear stiffness drops towards
  // G H / (3 G + H) in the flow direction
  CHECK(v.unloading_material.min_normalised > 0.5);
  CHECK(v.loading_material.min_normalised < 0.1 * v.unloading_material.min_normalised);
}

TEST_CASE("J2 states are refused on schemes whose points do not carry F", "[j2][analysis]") {
  DiscretisationSpec spec = scheme(KernelFrame::lagrangian, Integration::stress_points);
  spec.kernel.gradient = GradientKind::shepard;
  const Mat<2> F = (Mat<2>() << 1.01, 0.0, 0.0, 1.0).finished();
  CHECK_THROWS_WITH(analyse_j2_state<2>(spec, copper, F, J2State{}, StabilityOptions{}),
                    Catch::Contains("carries F_q != F") && Catch::Contains("shepard gradients"));
  J2State negative;
  negative.eps_p = -1e-3;
  CHECK_THROWS_AS(analyse_j2_state<2>(scheme(KernelFrame::lagrangian, Integration::stress_points),
                                      copper, F, negative, StabilityOptions{}),
                  InvalidInput);
}
