// The divided differences of principal_log.hpp against long-double references: their series
// branches (close arguments) and their library branches agree with the closed forms to round-off.
#include "mfstab/principal_log.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mfstab;

namespace {
// (1/2)(ln a - ln b) / (a - b) in long double (a != b): 64-bit mantissa, 11 more bits than double
double half_log_reference(double a, double b) {
  const long double la = std::log((long double)a), lb = std::log((long double)b);
  return double(0.5L * (la - lb) / ((long double)a - (long double)b));
}
double sinhc_reference(double x) {
  return double(std::sinh((long double)x) / (long double)x);
}
} // namespace

TEST_CASE("half-log divided difference: series and log1p branches equal the closed form",
          "[j2][principal_log]") {
  // y = (a - b) / b over both branches (|y| < 1e-2 by series) and across the switch
  for (double y : {-0.5, -0.02, -0.0101, -0.0099, -3e-3, -1e-5, 1e-7, 4e-4, 0.0099, 0.0101, 0.3}) {
    const double b = 1.0 + 0.37 * y * y, a = b * (1.0 + y);
    const double ref = half_log_reference(a, b);
    CHECK(std::abs(half_log_divided_difference(a, b) - ref) <= 4e-16 * ref);
    CHECK(std::abs(half_log_divided_difference(b, a) - ref) <= 4e-16 * ref);
  }
  CHECK(half_log_divided_difference(2.0, 2.0) == 0.25);
}

TEST_CASE("sinh(x)/x: the series branch and the sinh branch equal the closed form",
          "[j2][principal_log]") {
  for (double x : {-2.0, -0.11, -0.0999, -1e-3, -1e-9, 1e-6, 0.05, 0.0999, 0.1001, 1.5}) {
    const double ref = sinhc_reference(x);
    CHECK(std::abs(sinh_over_x(x) - ref) <= 4e-16 * ref);
  }
}

TEST_CASE("principal exp2 off the diagonal is the divided difference of exp(2 x)",
          "[j2][principal_log]") {
  Mat3 E = Mat3::Zero();
  E.diagonal() << 0.004, -0.0015, 0.30;
  E(0, 1) = E(1, 0) = 2e-12, E(0, 2) = E(2, 0) = -3e-12, E(1, 2) = E(2, 1) = 1e-12;
  const Mat3 B = principal_exp2(E);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      const long double ea = E(a, a), eb = E(b, b);
      const long double dd = a == b ? 2.0L * std::exp(2.0L * ea)
                                    : (std::exp(2.0L * ea) - std::exp(2.0L * eb)) / (ea - eb);
      const long double ref = a == b ? std::exp(2.0L * ea) : dd * E(a, b);
      CHECK(std::abs(B(a, b) - double(ref)) <= 1e-15 * std::abs(double(ref)));
    }
}
