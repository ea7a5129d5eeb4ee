// What `mfstab kernel` reports (kernel_report.hpp): the points where W'' changes sign (Swegle's
// criterion) against the published ones, and the verdicts at the neighbour.
#include "mfstab/kernel_report.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mfstab;

TEST_CASE("Swegle: W'' changes sign at q = 2/3 for the cubic spline and q = 1/2 for Wendland C2",
          "[kernel]") {
  // in PySPH's q = r/h, support 2h: q = 2 u, u = r/R0
  const double s = kernel_convention(KernelCode::pysph, WeightKind::cubic).support_in_h;
  const std::vector<double> cubic = curvature_sign_changes(WeightKind::cubic);
  const std::vector<double> c2 = curvature_sign_changes(WeightKind::wendland_c2);
  REQUIRE(cubic.size() == 1);
  REQUIRE(c2.size() == 1);
  CHECK(s * cubic[0] == Approx(2.0 / 3.0).epsilon(1e-12));
  CHECK(s * c2[0] == Approx(0.5).epsilon(1e-12));
  // C4: roots of 1 + 4u - 35u^2; the quartic (1D Wendland C2): u = 1/3; spiky: convex throughout
  const std::vector<double> c4 = curvature_sign_changes(WeightKind::wendland_c4);
  REQUIRE(c4.size() == 1);
  CHECK(c4[0] == Approx((4.0 + std::sqrt(156.0)) / 70.0).epsilon(1e-12));
  // PySPH's own inflection points (get_deltap of WendlandQuinticC4 and C6, in q = 2u, 8 and 10
  // digits as it gives them)
  const std::vector<double> c6 = curvature_sign_changes(WeightKind::wendland_c6);
  REQUIRE(c6.size() == 1);
  CHECK(s * c4[0] == Approx(0.47114274).margin(1e-8));
  CHECK(s * c6[0] == Approx(0.4305720757).margin(1e-10));
  const std::vector<double> quartic = curvature_sign_changes(WeightKind::quartic);
  REQUIRE(quartic.size() == 1);
  CHECK(quartic[0] == Approx(1.0 / 3.0).epsilon(1e-12));
  CHECK(curvature_sign_changes(WeightKind::spiky).empty());
  // every change is a sign change of the second difference of W itself (not of weight_curvature)
  for (WeightKind w : all_weight_kinds)
    for (double u : curvature_sign_changes(w)) {
      INFO(to_string(w) << " u = " << u);
      const double e = 1e-3;
      auto d2 = [w, e](double x) {
        return weight_value(w, x + e) - 2 * weight_value(w, x) + weight_value(w, x - e);
      };
      CHECK(d2(u - 5 * e) * d2(u + 5 * e) < 0.0);
    }
}

TEST_CASE("the Swegle verdict at the neighbour follows the sign change", "[kernel]") {
  KernelReportRequest r;
  r.weight = WeightKind::cubic;
  r.code = KernelCode::pysph;
  r.support_ratio = 2 * 1.3; // hdx = 1.3: the neighbour at q = 1/1.3 > 2/3
  KernelReport at_13 = kernel_report(r);
  CHECK(at_13.tension.destabilising);
  CHECK_FALSE(at_13.compression.destabilising);
  r.support_ratio = 2 * 1.6; // q = 0.625 < 2/3: tension stable, compression not
  KernelReport at_16 = kernel_report(r);
  CHECK_FALSE(at_16.tension.destabilising);
  CHECK(at_16.compression.destabilising);
  CHECK(std::abs(at_16.normalisation.value - 1.0) < 1e-12);
  r.dim = 4;
  CHECK_THROWS_WITH(kernel_report(r), Catch::Contains("dimension 4"));
}
