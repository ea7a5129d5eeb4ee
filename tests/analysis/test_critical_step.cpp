// The critical-step rules (analysis/mfstab/critical_step.hpp, code_time_steps.hpp) against
// independent paths:
//   - the damped leapfrog limit (2/omega)(sqrt(1 + xi^2) - xi) equals the blow-up step of the
//     scalar lagged-velocity recurrence, bisected, and the spectral radius of amplification.hpp's
//     leapfrog matrix (half-step velocity estimate) on the oscillator's first-order form; with
//     the extrapolated velocity, (2/omega)(sqrt(1 + 4 xi^2) - 2 xi) equals that matrix's limit;
//   - the Runge-Kutta mode steps on the real and imaginary axes are the textbook stability limits
//     (EPEC: 2 on the real axis; RK4: 2.7853 and 2 sqrt 2), and EPEC's step over a rate-form
//     operator's roots equals amplification.hpp's scan-and-bisect critical_time_step;
//   - each code's rule reproduces the figures of production-schemes.md section 6, and bad input
//     names the value and what is allowed.
#include "mfstab/amplification.hpp"
#include "mfstab/code_time_steps.hpp"
#include "mfstab/critical_step.hpp"
#include "mfstab/ulsph_analysis.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mfstab;

namespace {

// Whether x_{n+1} = 2 x_n - x_{n-1} - W^2 x_n - 2 xi W (x_n - x_{n-1}) (W = omega dt) grows by
// 1e6 in 2e6 steps from x_0 = x_1 = 1 (past the limit by eps, |g| - 1 ~ eps: 1e-5 resolved).
bool lagged_recurrence_blows_up(double omega, double xi, double dt) {
  const double W = omega * dt;
  double prev = 1.0, x = 1.0;
  for (int n = 0; n < 2000000; ++n) {
    const double next = 2.0 * x - prev - W * W * x - 2.0 * xi * W * (x - prev);
    prev = x, x = next;
    if (!(std::abs(x) < 1e6)) return true;
  }
  return false;
}

template <class Blows>
double bisect_blow_up(double lo, double hi, Blows blows) {
  REQUIRE_FALSE(blows(lo));
  REQUIRE(blows(hi));
  while (hi - lo > 1e-7 * hi)
    (blows(0.5 * (lo + hi)) ? hi : lo) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

} // namespace

TEST_CASE("damped leapfrog: (2/omega)(sqrt(1 + xi^2) - xi) is the blow-up step", "[dtcrit]") {
  const double omega = 3.0e4; // rad/s
  for (const double xi : {0.0, 0.05, 0.3, 1.0}) {
    const double rule = damped_leapfrog_critical_step(DampedMode{omega, xi});
    const double recurrence = bisect_blow_up(0.5 * rule, 1.5 * rule, [&](double dt) {
      return lagged_recurrence_blows_up(omega, xi, dt);
    });
    // y = (x, v): x' = v, v' = -omega^2 x - 2 xi omega v; v is kicked, x drifted
    ComplexDynMat J(2, 2);
    J << 0.0, 1.0, -omega * omega, -2.0 * xi * omega;
    const double matrix = bisect_blow_up(0.5 * rule, 1.5 * rule, [&](double dt) {
      return step_spectral_radius(J, {false, true}, dt, RateIntegrator::leapfrog,
                                  VelocityEstimate::half_step) > 1.0 + 1e-9;
    });
    // LAMMPS's extrapolated velocity: the damping counts twice
    const double extrapolated_rule =
        damped_leapfrog_critical_step(DampedMode{omega, xi}, VelocityEstimate::extrapolated);
    const double extrapolated = bisect_blow_up(0.2 * rule, 1.5 * rule, [&](double dt) {
      return step_spectral_radius(J, {false, true}, dt, RateIntegrator::leapfrog,
                                  VelocityEstimate::extrapolated) > 1.0 + 1e-9;
    });
    INFO("xi " << xi << ": rule " << rule << " s, recurrence " << recurrence << " s, matrix "
               << matrix << " s; extrapolated velocity: rule " << extrapolated_rule << " s, matrix "
               << extrapolated << " s");
    CHECK(recurrence == Approx(rule).epsilon(1e-4));
    CHECK(matrix == Approx(rule).epsilon(1e-4));
    CHECK(extrapolated == Approx(extrapolated_rule).epsilon(1e-4));
  }
  CHECK(leapfrog_critical_step(omega) == Approx(2.0 / omega).epsilon(1e-15));
  // the least over modes, and the mode of a root
  const std::complex<double> lambda(-0.3 * omega, omega * std::sqrt(1.0 - 0.09));
  const DampedMode m = damped_mode(lambda);
  CHECK(m.omega == Approx(omega).epsilon(1e-12));
  CHECK(m.xi == Approx(0.3).epsilon(1e-12));
  CHECK(damped_leapfrog_critical_step({DampedMode{omega, 0.0}, DampedMode{omega, 0.3}}) ==
        damped_leapfrog_critical_step(DampedMode{omega, 0.3}));
}

TEST_CASE("Runge-Kutta mode steps: the textbook stability limits", "[dtcrit]") {
  const double a = 5.0e3; // 1/s
  // real axis: |1 - s + s^2/2| = 1 at s = 2; RK4's real-axis limit 2.785293563405...
  CHECK(runge_kutta_critical_step({{-a, 0.0}}, 2).critical_dt == Approx(2.0 / a).epsilon(1e-7));
  CHECK(runge_kutta_critical_step({{-a, 0.0}}, 4).critical_dt ==
        Approx(2.785293563405 / a).epsilon(1e-7));
  // imaginary axis: RK4 stable to 2 sqrt 2; EPEC (order 2) never, forward Euler never
  CHECK(runge_kutta_critical_step({{0.0, a}}, 4, 1e-12).critical_dt ==
        Approx(2.0 * std::sqrt(2.0) / a).epsilon(1e-6));
  CHECK(runge_kutta_critical_step({{0.0, a}}, 2).unstable_for_every_dt);
  CHECK(runge_kutta_critical_step({{0.0, a}}, 1).unstable_for_every_dt);
  // a growing root has no step; a rest root is left out
  const ModeStep g = runge_kutta_critical_step({{-a, 0.0}, {1e-3 * a, a}}, 4);
  CHECK(g.unstable_for_every_dt);
  CHECK(g.lambda_critical.real() > 0.0);
  CHECK(runge_kutta_critical_step({{-a, 0.0}, {1e-12 * a, 0.0}}, 2).critical_dt ==
        Approx(2.0 / a).epsilon(1e-7));
  // the amplification is P(z) itself
  const std::complex<double> z(-0.7, 0.4);
  CHECK(std::abs(runge_kutta_amplification(z, 4) -
                 (1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0)) < 1e-15);
}

TEST_CASE("EPEC: the per-mode step over J(k)'s roots = amplification.hpp's critical step",
          "[dtcrit][ulsph]") {
  for (const double stretch : {0.97, 1.0}) {
    UlsphSettings s;
    s.kernel = WeightKind::wendland_c2, s.hdx = 1.5, s.viscosity_switch = ViscositySwitch::always;
    const Mat<2> cell = s.spacing * Mat<2>::Identity();
    const UlsphAnalyser<2> analyser(s, cell, prestressed_state<2>(s, plane_stretch(stretch, 1.0)));
    const BlochOperator<2> op = analyser.bloch(ViscosityLinearisation::always_on);
    const std::vector<Vec<2>> samples = patch_zone_samples<2>(8);
    std::vector<std::complex<double>> roots;
    for (const Vec<2>& xi : samples)
      for (const std::complex<double>& l : rate_roots(op, xi))
        roots.push_back(l);
    const ModeStep per_mode = runge_kutta_critical_step(roots, 2);
    const TimeStepLimit<2> scanned = critical_time_step(op, samples, TimeStepOptions{});
    INFO("stretch " << stretch << ": per mode " << per_mode.critical_dt << " s, scanned "
                    << scanned.critical_dt << " s");
    REQUIRE_FALSE(per_mode.unstable_for_every_dt);
    CHECK(per_mode.critical_dt == Approx(scanned.critical_dt).epsilon(1e-6));
  }
}

TEST_CASE("each code's own rule, in its own terms", "[dtcrit]") {
  const double dx = 1e-3, cL = 5000.0; // m, m/s
  // LAMMPS's shipped examples: s_fact 0.1, h = 2.01 dx: dt = 0.201 dx / c_L
  CHECK(lammps_adjust_dt_step(0.1, 2.01 * dx, cL) == Approx(0.201 * dx / cL).epsilon(1e-14));
  // SPHinXsys: 0.6 h / c0 at rest, h = 1.3 dx; c0 / c_L = sqrt((1 + nu) / (3 (1 - nu))): 0.99
  // dx / c_L at nu = 0.3 (section 6)
  const double c0 = cL * std::sqrt(1.3 / (3.0 * 0.7));
  CHECK(sphinxsys_acoustic_step(0.6, 1.3 * dx, c0) * cL / dx == Approx(0.9905).epsilon(1e-3));
  CHECK(sphinxsys_acoustic_step(0.6, 1.3 * dx, c0, 0.0, 1e12) ==
        Approx(0.6 * std::sqrt(1.3 * dx / 1e12)).epsilon(1e-14));
  CHECK(pysph_fixed_step(1e-8) == 1e-8);
  CHECK(critical_step_usage("PySPH's fixed dt", 1e-8, 4e-8) ==
        "PySPH's fixed dt gives dt = 1e-08 s: it uses 25 % of the critical step (dt_crit = 4e-08 "
        "s)");
  CHECK_THAT(critical_step_usage("x", 1e-8, 0.0), Catch::Contains("no time step is stable"));
  CHECK_THAT(critical_step_usage("x", 1e-8, 5e-9), Catch::Contains("200 %"));
}

TEST_CASE("critical-step rules: bad input names the value and what is allowed", "[dtcrit]") {
  CHECK_THROWS_WITH(lammps_adjust_dt_step(1.5, 1e-3, 1e3),
                    Catch::Contains("s_fact = 1.5") && Catch::Contains("(0, 1]"));
  CHECK_THROWS_WITH(lammps_adjust_dt_step(0.0, 1e-3, 1e3), Catch::Contains("s_fact = 0"));
  CHECK_THROWS_WITH(sphinxsys_acoustic_step(-0.6, 1e-3, 1e3), Catch::Contains("CFL = -0.6"));
  CHECK_THROWS_WITH(pysph_fixed_step(-1e-6), Catch::Contains("dt = -1e-06"));
  CHECK_THROWS_WITH(leapfrog_critical_step(0.0), Catch::Contains("omega_max = 0"));
  CHECK_THROWS_WITH(damped_mode({1.0, 1.0}), Catch::Contains("grows"));
  CHECK_THROWS_WITH(runge_kutta_critical_step({{-1.0, 0.0}}, 5), Catch::Contains("1 to 4"));
}
