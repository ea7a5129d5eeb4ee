// The --scheme presets (src/mfstab/ulsph_scheme.hpp): every default the help prints is the default
// the analysis uses, each PySPH name sets its own field, and bad values are refused by name.
#include "mfstab/ulsph_scheme.hpp"

#include <catch2/catch.hpp>

using namespace mfstab;

namespace {

// Every field of the settings, for comparison.
std::vector<double> fields(const UlsphSettings& s) {
  return {s.youngs_modulus,
          s.poisson_ratio,
          s.reference_density,
          static_cast<double>(s.kernel),
          static_cast<double>(s.kernel_code),
          s.hdx,
          s.spacing,
          s.artificial_stress_eps,
          static_cast<double>(s.artificial_stress_exponent),
          s.deltap_over_dx,
          s.alpha,
          s.beta,
          s.eta,
          s.sound_speed,
          static_cast<double>(s.viscosity_switch),
          s.xsph_eps};
}

} // namespace

TEST_CASE("pysph-elastic: the printed defaults are the settings' defaults", "[ulsph]") {
  const RateScheme& scheme = rate_scheme("pysph-elastic");
  REQUIRE(scheme.parameters.size() == 12);
  for (const SchemeParameter& p : scheme.parameters) {
    INFO(p.name << " = " << p.default_value);
    UlsphSettings s = scheme.defaults;
    assign_scheme_parameter(scheme, p.name + "=" + p.default_value, s);
    CHECK(fields(s) == fields(scheme.defaults));
    CHECK(scheme_help(scheme).find(p.name + " = " + p.default_value) != std::string::npos);
  }
}

TEST_CASE("pysph-elastic: each name sets its own field, artificial_stress_n = n", "[ulsph]") {
  const RateScheme& scheme = rate_scheme("pysph-elastic");
  const UlsphSettings s = scheme_settings(
      scheme, {"E=1e7", "nu=0.3", "rho_ref=1", "dx=5e-4", "hdx=1.5", "kernel=WendlandQuinticC6",
               "artificial_stress_eps=0.2", "artificial_stress_n=6", "deltap=0.9", "alpha=0.5",
               "beta=0", "xsph_eps=0"});
  CHECK(s.youngs_modulus == 1e7);
  CHECK(s.poisson_ratio == 0.3);
  CHECK(s.reference_density == 1.0);
  CHECK(s.spacing == 5e-4);
  CHECK(s.hdx == 1.5);
  CHECK(s.kernel == WeightKind::wendland_c6);
  CHECK(s.artificial_stress_eps == 0.2);
  CHECK(s.artificial_stress_exponent == 6);
  CHECK(s.deltap_over_dx == 0.9);
  CHECK(s.alpha == 0.5);
  CHECK(s.beta == 0.0);
  CHECK(s.xsph_eps == 0.0);
  CHECK(scheme_settings(scheme, {"n=3"}).artificial_stress_exponent == 3);
}

TEST_CASE("pysph-elastic: bad names and values are refused, naming them", "[ulsph]") {
  const RateScheme& scheme = rate_scheme("pysph-elastic");
  CHECK_THROWS_WITH(rate_scheme("lammps"), Catch::Contains("allowed pysph-elastic"));
  CHECK_THROWS_WITH(scheme_settings(scheme, {"eps=1"}), Catch::Contains("no parameter 'eps'"));
  CHECK_THROWS_WITH(scheme_settings(scheme, {"alpha=-1"}), Catch::Contains("alpha = -1"));
  CHECK_THROWS_WITH(scheme_settings(scheme, {"n=0"}), Catch::Contains("n >= 1"));
  CHECK_THROWS_WITH(scheme_settings(scheme, {"n=1.5"}), Catch::Contains("whole number"));
  CHECK_THROWS_WITH(scheme_settings(scheme, {"hdx=1.3x"}), Catch::Contains("not a finite number"));
  CHECK_THROWS_WITH(scheme_settings(scheme, {"E=inf"}), Catch::Contains("not a finite number"));
  CHECK_THROWS_WITH(scheme_settings(scheme, {"=1"}), Catch::Contains("NAME=VALUE"));
  CHECK_THROWS_WITH(scheme_settings(scheme, {"kernel=Gaussian"}), Catch::Contains("Gaussian"));
}
