// mfstab point --scheme's analysis (analysis/mfstab/ulsph_point.hpp) against independent paths:
//   - the zone-boundary growth rates with the viscosity at half weight equal those with the switch
//     fixed to each mode's own approaching pairs (bloch_on_pattern, through the PySPH harness's
//     prediction: SCHEME.md section 10 says the two coincide there);
//   - undamped (alpha = beta = xsph_eps = 0, no artificial stress) at rest: the leapfrog form is
//     central differences, dt_crit = 2 / omega_max, and EPEC has no stable step;
//   - the reported fraction is dt / dt_crit;
//   - the map's state function gives the point's zone verdict.
#include "mfstab/ulsph_point.hpp"
#include "pysph/ulsph_harness.hpp"

#include <catch2/catch.hpp>

using namespace mfstab;

TEST_CASE("ULSPH point: zone-boundary rates at half weight = each mode's own switch pattern",
          "[ulsph]") {
  for (const double stretch : {1.05, 0.95}) {
    for (const double eps : {0.0, 0.3}) {
      UlsphPointRequest r;
      r.settings.artificial_stress_eps = eps;
      r.F = plane_stretch(stretch, 1.0);
      const UlsphPointReport p = analyse_ulsph_point(r);
      test::HarnessCase c;
      c.settings = r.settings;
      c.stretch_x = stretch, c.stretch_y = 1.0, c.reference_lattice = true;
      std::vector<std::string> names;
      for (const UlsphModeRate& m : p.modes)
        names.push_back(m.name);
      const nlohmann::json pattern = test::predict(c, names);
      const double unit = r.settings.longitudinal_speed() / r.settings.spacing;
      for (const UlsphModeRate& m : p.modes) {
        const double expected = pattern["modes"][m.name]["rate"].get<double>() * unit;
        INFO("stretch " << stretch << " eps " << eps << " " << m.name << ": " << m.growth_rate
                        << " vs " << expected << " 1/s");
        CHECK(m.growth_rate == Approx(expected).margin(1e-9 * unit));
      }
      CHECK(p.zone.growth_rate >= p.modes[0].growth_rate - 1e-9 * unit);
    }
  }
}

TEST_CASE("ULSPH point: undamped at rest, leapfrog's dt_crit = 2 / omega_max, EPEC none",
          "[ulsph]") {
  UlsphPointRequest r;
  UlsphSettings& s = r.settings;
  s.alpha = s.beta = s.xsph_eps = s.artificial_stress_eps = 0.0;
  s.kernel = WeightKind::wendland_c2;
  r.dt = 1e-5;
  const UlsphPointReport p = analyse_ulsph_point(r);
  REQUIRE_FALSE(p.leapfrog.unstable_for_every_dt);
  CHECK(p.leapfrog.critical_dt * p.leapfrog.max_abs_lambda == Approx(2.0).epsilon(1e-6));
  CHECK(p.dt_fraction_leapfrog == Approx(r.dt / p.leapfrog.critical_dt).epsilon(1e-12));
  CHECK(p.epec.unstable_for_every_dt);
  CHECK(p.dt_fraction_epec == 0.0);
}

TEST_CASE("ULSPH point: bad requests are refused", "[ulsph]") {
  UlsphPointRequest r;
  r.viscosity = ViscosityLinearisation::pattern;
  CHECK_THROWS_AS(analyse_ulsph_point(r), InvalidInput);
  r.viscosity = ViscosityLinearisation::half;
  r.dt = -1.0;
  CHECK_THROWS_WITH(analyse_ulsph_point(r), Catch::Contains("--dt = -1"));
}

TEST_CASE("ULSPH map states: the point's zone verdict and growth; det F <= 0 degenerate",
          "[ulsph]") {
  UlsphPointRequest r;
  r.F = plane_stretch(1.05, 0.98);
  const UlsphPointReport p = analyse_ulsph_point(r);
  const StateFunction state = ulsph_state_function(r.settings, r.viscosity, r.analysis);
  const StateResult<2> s = state(r.F);
  CHECK(s.verdict == p.zone.verdict);
  CHECK(s.growth_rate == p.zone.growth_rate);
  CHECK(s.max_omega == p.zone.max_abs_lambda);
  const StateResult<2> flat = state(plane_stretch(1.0, -1.0));
  CHECK(flat.verdict == Verdict::degenerate);
  CHECK_THAT(flat.reason, Catch::Contains("det F"));
}
