// The GSL wrappers (src/mfstab/numerics/): results against closed forms, and every GSL failure
// turned into an exception with a message, never an abort.
#include "mfstab/numerics/bessel.hpp"
#include "mfstab/numerics/bracketed_minimum.hpp"
#include "mfstab/numerics/bracketed_root.hpp"
#include "mfstab/numerics/numerical_failure.hpp"
#include "mfstab/numerics/quadrature.hpp"
#include "mfstab/types.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <thread>
#include <vector>

using namespace mfstab;

namespace {

const double pi = std::acos(-1.0);

// Whether `call` throws an E whose message contains `text`.
template <class E, class Call>
bool throws_with(Call call, const std::string& text) {
  try {
    call();
  } catch (const E& e) {
    const bool found = std::string(e.what()).find(text) != std::string::npos;
    if (!found) WARN("message: " << e.what());
    return found;
  }
  return false;
}

} // namespace

TEST_CASE("adaptive quadrature integrates closed forms to its tolerance", "[gsl]") {
  const QuadratureResult s = integrate({"sin", [](double x) { return std::sin(x); }}, 0.0, pi);
  INFO("int_0^pi sin = " << s.value << " +- " << s.error_estimate);
  CHECK(std::abs(s.value - 2.0) < 1e-14);
  CHECK(s.error_estimate < 1e-12);
  CHECK(s.evaluations > 0);
  // a kink at x = 1/3: the pieces put it on a breakpoint
  const Integrand kink{"|x - 1/3|", [](double x) { return std::abs(x - 1.0 / 3.0); }};
  const QuadratureResult k = integrate_pieces(kink, {0.0, 1.0 / 3.0, 1.0});
  CHECK(std::abs(k.value - (1.0 / 18.0 + 2.0 / 9.0)) < 1e-15);
}

TEST_CASE("oscillatory quadrature (qawo) matches int x cos(wx) and int x sin(wx)", "[gsl]") {
  const Integrand x{"x", [](double t) { return t; }};
  for (double w : {0.5, 7.0, 300.0}) {
    // int_a^b x cos(wx) dx = [cos(wx)/w^2 + x sin(wx)/w], int x sin(wx) = [sin(wx)/w^2 - x cos/w]
    const double a = 0.2, b = 1.7;
    auto C = [w](double t) { return std::cos(w * t) / (w * w) + t * std::sin(w * t) / w; };
    auto S = [w](double t) { return std::sin(w * t) / (w * w) - t * std::cos(w * t) / w; };
    const QuadratureTolerance tol{1e-14, 1e-12};
    INFO("omega = " << w);
    CHECK(integrate_oscillatory(x, a, b, w, Oscillation::cosine, tol).value ==
          Approx(C(b) - C(a)).epsilon(1e-11).margin(1e-14));
    CHECK(integrate_oscillatory(x, a, b, w, Oscillation::sine, tol).value ==
          Approx(S(b) - S(a)).epsilon(1e-11).margin(1e-14));
  }
}

TEST_CASE("a divergent integral is a NumericalFailure naming the integrand, the interval and "
          "GSL's reason",
          "[gsl]") {
  const Integrand inverse{"1/x", [](double x) { return 1.0 / x; }};
  try {
    integrate(inverse, 0.0, 1.0);
    FAIL("int_0^1 dx/x was accepted");
  } catch (const NumericalFailure& e) {
    const std::string m = e.what();
    INFO(m);
    CHECK(m.find("GSL qag") != std::string::npos);
    CHECK(m.find("'1/x'") != std::string::npos);
    CHECK(m.find("[0, 1]") != std::string::npos);
    CHECK(m.find("GSL status") != std::string::npos);
    CHECK(m.find("no reason given") == std::string::npos); // GSL's own reason is quoted
  }
}

TEST_CASE("a tolerance GSL cannot reach is a NumericalFailure with GSL's reason", "[gsl]") {
  const Integrand one{"1", [](double) { return 1.0; }};
  CHECK(throws_with<NumericalFailure>(
      [&] {
        integrate(one, 0.0, 1.0, {0.0, 1e-20});
      },
      "tolerance cannot be achieved"));
  // the oscillatory routine too
  CHECK_THROWS_AS(integrate_oscillatory(one, 0.0, 1.0, 3.0, Oscillation::sine, {0.0, 1e-20}),
                  NumericalFailure);
}

TEST_CASE("the integrand's own failures come back through GSL unchanged", "[gsl]") {
  const Integrand bad{"throws", [](double x) -> double {
                        if (x > 0.5) throw InvalidInput("x = " + num(x) + " refused");
                        return x;
                      }};
  CHECK(throws_with<InvalidInput>([&] { integrate(bad, 0.0, 1.0); }, "refused"));
  const Integrand nan{"log(x - 1/2)", [](double x) { return std::log(x - 0.5); }};
  CHECK(throws_with<NumericalFailure>([&] { integrate(nan, 0.0, 1.0); }, "'log(x - 1/2)' is"));
  CHECK_THROWS_AS(integrate({"1", [](double) { return 1.0; }}, 0.0, 1.0, {-1.0, 1e-10}),
                  InvalidInput);
}

TEST_CASE("failures in several threads at once each carry their own message", "[gsl]") {
  std::vector<std::string> messages(4);
  std::vector<double> values(4, 0.0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([t, &messages, &values] {
      const double p = -1.0 - 0.5 * t; // int_0^1 x^p dx diverges for p <= -1
      try {
        integrate({"x^" + num(p), [p](double x) { return std::pow(x, p); }}, 0.0, 1.0);
      } catch (const NumericalFailure& e) {
        messages[t] = e.what();
      }
      values[t] = integrate({"x", [](double x) { return x; }}, 0.0, 1.0 + t).value;
    });
  for (std::thread& t : threads)
    t.join();
  for (int t = 0; t < 4; ++t) {
    INFO(messages[t]);
    CHECK(messages[t].find("'x^" + num(-1.0 - 0.5 * t) + "'") != std::string::npos);
    CHECK(values[t] == Approx(0.5 * (1.0 + t) * (1.0 + t)).epsilon(1e-14));
  }
}

TEST_CASE("Bessel functions: J0's first zero, J1 = -J0', J_1/2 in closed form", "[gsl]") {
  CHECK(bessel_j0(0.0) == 1.0);
  CHECK(std::abs(bessel_j0(2.404825557695773)) < 1e-15);
  for (double x : {0.3, 2.0, 11.0}) {
    const double e = 1e-5;
    CHECK(bessel_j1(x) == Approx(-(bessel_j0(x + e) - bessel_j0(x - e)) / (2 * e)).epsilon(1e-8));
    CHECK(bessel_jnu(0.5, x) == Approx(std::sqrt(2.0 / (pi * x)) * std::sin(x)).epsilon(1e-13));
  }
  CHECK_THROWS_AS(bessel_jnu(-1.0, 1.0), InvalidInput);
}

TEST_CASE("Brent's root and minimum: sqrt 2 and the minimum of cos at pi", "[gsl]") {
  const RootResult r =
      find_root_bracketed({"x^2 - 2", [](double x) { return x * x - 2.0; }}, 1.0, 2.0, 1e-15);
  CHECK(std::abs(r.x - std::sqrt(2.0)) < 1e-14);
  CHECK(throws_with<InvalidInput>(
      [&] {
        find_root_bracketed({"x^2 + 1", [](double x) { return x * x + 1.0; }}, -1.0, 1.0, 1e-12);
      },
      "bracket no root"));
  const MinimumResult m =
      find_minimum_bracketed({"cos", [](double x) { return std::cos(x); }}, 3.0, 3.1, 3.5, 1e-7);
  CHECK(std::abs(m.x - pi) < 1e-7);
  CHECK(m.value == Approx(-1.0).epsilon(1e-15));
  CHECK_THROWS_AS(
      find_minimum_bracketed({"cos", [](double x) { return std::cos(x); }}, 3.0, 3.4, 3.5, 1e-7),
      InvalidInput);
  // below sqrt(machine epsilon) |x| a minimum cannot be located (f is flat there): not converged
  CHECK(throws_with<NumericalFailure>(
      [&] {
        find_minimum_bracketed({"cos", [](double x) { return std::cos(x); }}, 3.0, 3.1, 3.5, 1e-12);
      },
      "not converged after 200 iterations"));
}
