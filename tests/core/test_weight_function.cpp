// Weight functions: normalisation, compact support with C2 smoothness at q = 1, and the derivatives
// against central differences of the values.
#include "mfstab/weight_function.hpp"

#include <catch2/catch.hpp>

using namespace mfstab;

TEST_CASE("weights are 1 at the centre and vanish with two derivatives at the support radius") {
  for (WeightKind k : all_weight_kinds) {
    INFO(to_string(k));
    CHECK(weight_value(k, 0.0) == Approx(1.0));
    if (k != WeightKind::spiky) CHECK(weight_slope(k, 0.0) == Approx(0.0).margin(1e-14));
    CHECK(std::abs(weight_value(k, 1.0 - 1e-9)) < 1e-20);
    CHECK(std::abs(weight_slope(k, 1.0 - 1e-9)) < 1e-12);
    CHECK(std::abs(weight_curvature(k, 1.0 - 1e-6)) < 1e-4);
    CHECK(weight_value(k, 1.5) == 0.0);
  }
}

TEST_CASE("weight derivatives equal central differences of the value") {
  const double e = 1e-5;
  for (WeightKind k : all_weight_kinds)
    for (double q : {0.05, 0.2, 0.37, 0.5, 0.63, 0.8, 0.95}) {
      INFO(to_string(k) << " q = " << q);
      const double fd1 = (weight_value(k, q + e) - weight_value(k, q - e)) / (2 * e);
      const double fd2 =
          (weight_value(k, q + e) - 2 * weight_value(k, q) + weight_value(k, q - e)) / (e * e);
      CHECK(weight_slope(k, q) == Approx(fd1).epsilon(1e-7).margin(1e-11));
      CHECK(weight_curvature(k, q) == Approx(fd2).epsilon(1e-4).margin(1e-5));
      CHECK(weight_slope_over_q(k, q) * q == Approx(weight_slope(k, q)));
    }
}

TEST_CASE("the spiky kernel has its cusp at the centre, W'(0+) = -3, and W'/q = 0 there") {
  CHECK(weight_slope(WeightKind::spiky, 0.0) == -3.0);
  CHECK(weight_slope_over_q(WeightKind::spiky, 0.0) == 0.0);
  CHECK(weight_curvature(WeightKind::spiky, 0.0) == 6.0);
}

TEST_CASE("the quartic spline is eq. (4) of the paper") {
  for (double q : {0.1, 0.4, 0.9}) {
    const double paper = 1 - 6 * q * q + 8 * q * q * q - 3 * q * q * q * q;
    CHECK(weight_value(WeightKind::quartic, q) == Approx(paper));
  }
}

TEST_CASE("unknown weight names are refused with the allowed list") {
  CHECK_THROWS_WITH(parse_enum<WeightKind>("gauss", "--weight"),
                    Catch::Contains("--weight = 'gauss': allowed are quartic, cubic, wendland-c2, "
                                    "wendland-c4, wendland-c6, spiky"));
  CHECK(parse_enum<WeightKind>("wendland-c2", "--weight") == WeightKind::wendland_c2);
}
