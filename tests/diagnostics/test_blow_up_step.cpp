// The twin check of the critical time step (diagnostics/mfstab/blow_up_step.hpp): mfstab's solver
// blows up within 3 % of the predicted critical step, on a periodic patch, for the Xiao-Yang
// leapfrog and the rate form's EPEC (a small version: one state each, 8 cells, a coarser
// bisection); where the analysis says no dt is stable (the rate form in tension), the solver
// blows up at half the step 2 / max|lambda| too. The full study (three states per scheme) is
// `mfstab dt-study`, its committed rows in docs/validation/data/critical_steps.csv.
#include "mfstab/blow_up_step.hpp"

#include <catch2/catch.hpp>

using namespace mfstab;

TEST_CASE("dt twin: the Xiao-Yang leapfrog blows up at 2 / omega_max", "[dtcrit]") {
  BlowUpSearch search;
  search.resolution = 4e-3;
  const BlowUpStep r = xiao_yang_blow_up_step(DiscretisationSpec{}, PaperHyperelastic{},
                                              plane_stretch(1.1, 1.0), 8, search);
  INFO("predicted " << r.predicted_patch / r.dt_unit << " (zone " << r.predicted_zone / r.dt_unit
                    << ") h/c_L, bisected in [" << r.lo / r.dt_unit << ", " << r.hi / r.dt_unit
                    << "], " << r.trials << " trials, " << r.seconds << " s");
  REQUIRE(r.predicted_patch > 0.0);
  REQUIRE(r.bracketed);
  CHECK(std::abs(r.relative_difference) <= 0.03);
  CHECK(r.lo <= r.predicted_patch * 1.03);
  CHECK(std::abs(r.predicted_zone / r.predicted_patch - 1.0) <= 0.03);
}

TEST_CASE("dt twin: the rate form's EPEC blows up at its amplification limit", "[dtcrit]") {
  UlsphSettings s;
  s.kernel = WeightKind::wendland_c2, s.hdx = 1.5, s.viscosity_switch = ViscositySwitch::always;
  BlowUpSearch search;
  search.resolution = 4e-3;
  const BlowUpStep r =
      ulsph_blow_up_step(s, plane_stretch(0.99, 0.99), 8, RateIntegrator::epec, search);
  INFO("predicted " << r.predicted_patch / r.dt_unit << " (zone " << r.predicted_zone / r.dt_unit
                    << ") dx/c_L, bisected in [" << r.lo / r.dt_unit << ", " << r.hi / r.dt_unit
                    << "], " << r.trials << " trials, " << r.seconds << " s");
  REQUIRE(r.predicted_patch > 0.0);
  REQUIRE(r.bracketed);
  CHECK(std::abs(r.relative_difference) <= 0.03);
  CHECK(std::abs(r.predicted_zone / r.predicted_patch - 1.0) <= 0.03);
  // in tension no dt is stable, and the run blows up at half of 2 / max|lambda| as well
  const BlowUpStep t =
      ulsph_blow_up_step(s, plane_stretch(1.01, 1.01), 8, RateIntegrator::epec, search);
  CHECK(t.predicted_patch == 0.0);
  CHECK(t.growth_rate > 0.0);
  CHECK(t.probe_blew_up);
}

TEST_CASE("dt twin: a bad search or a switched viscosity is refused", "[dtcrit]") {
  BlowUpSearch bad;
  bad.resolution = 0.5;
  CHECK_THROWS_WITH(bad.validate(), Catch::Contains("resolution = 0.5"));
  UlsphSettings s; // PySPH's switched viscosity: the analysis' always-on J is not the run's
  CHECK_THROWS_WITH(ulsph_blow_up_step(s, plane_stretch(1.0, 1.0), 8, RateIntegrator::epec, {}),
                    Catch::Contains("viscosity_switch"));
}
