// The rate-form SPH solver (solver/mfstab/ulsph_system.hpp) against the analysis
// (analysis/mfstab/ulsph_analysis.hpp, amplification.hpp):
//   - twin: the solver's measured growth rate of a seeded mode on a periodic patch equals the
//     analysis' prediction (within 5 %; unstable and damped, the switched viscosity included);
//   - the blow-up time step of the solver, bisected on a periodic patch of a stable viscous state,
//     equals the predicted critical step (within 3 %), for EPEC and the leapfrog form;
//   - the leapfrog form's growth equals ln rho(G) / dt of its amplification matrix.
#include "mfstab/rate_integrators.hpp"
#include "mfstab/ulsph_analysis.hpp"
#include "mfstab/ulsph_system.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace mfstab;

namespace {

constexpr int m = UlsphLayout<2>::unknowns;

// x by dx, v by c_L, rho by rho, S by rho c_L^2.
Eigen::VectorXd unit_scales(const UlsphSettings& s, double rho) {
  const double c = s.longitudinal_speed();
  Eigen::VectorXd u(m);
  u << s.spacing, s.spacing, c, c, rho, rho * c * c, rho * c * c, rho * c * c, rho * c * c;
  return u;
}

// The deviation of y from the lattice state y0 (positions by their minimal image).
Eigen::VectorXd deviation(const UlsphLattice<2>& lat, const Eigen::VectorXd& y) {
  Eigen::VectorXd d = y - lat.state;
  for (int a = 0; a < lat.patch.particles(); ++a)
    d.segment<2>(a * m) = minimal_image<2>(lat.patch.box.cell, Vec<2>(d.segment<2>(a * m)));
  return d;
}

// sum_a dy_a exp(-i pi xi.n_a) / N: the component of the deviation at xi.
Eigen::VectorXcd component(const UlsphLattice<2>& lat, const Eigen::VectorXd& y, const Vec<2>& xi) {
  const Eigen::VectorXd d = deviation(lat, y);
  const double pi = std::acos(-1.0);
  Eigen::VectorXcd c = Eigen::VectorXcd::Zero(m);
  const int n = lat.patch.particles();
  for (int a = 0; a < n; ++a) {
    const Vec<2> index(a % lat.cells, a / lat.cells);
    c +=
        d.segment<m>(a * m).cast<std::complex<double>>() * std::polar(1.0 / n, -pi * xi.dot(index));
  }
  return c;
}

// The state y0 + amplitude Re(u exp(i pi xi.n_a)) for the mode vector u (units of unit_scales).
Eigen::VectorXd seeded(const UlsphLattice<2>& lat, const Eigen::VectorXcd& u, const Vec<2>& xi,
                       const Eigen::VectorXd& scale, double amplitude) {
  Eigen::VectorXd y = lat.state;
  const double pi = std::acos(-1.0);
  for (int a = 0; a < lat.patch.particles(); ++a) {
    const Vec<2> index(a % lat.cells, a / lat.cells);
    const Eigen::VectorXcd v = u * std::polar(1.0, pi * xi.dot(index));
    y.segment<m>(a * m) += amplitude * v.real().cwiseProduct(scale);
  }
  return y;
}

// Least-squares slope of v over its second half, per step.
double slope(const std::vector<double>& v) {
  const std::size_t a = v.size() / 2, n = v.size() - a;
  double st = 0, sv = 0, stt = 0, stv = 0;
  for (std::size_t i = a; i < v.size(); ++i) {
    const double t = static_cast<double>(i);
    st += t, sv += v[i], stt += t * t, stv += t * v[i];
  }
  return (n * stv - st * sv) / (n * stt - st * st);
}

} // namespace

TEST_CASE("ULSPH twin: the solver's growth of a seeded mode is the analysis' prediction",
          "[ulsph]") {
  struct Case {
    double stretch, eps, alpha;
    ViscositySwitch sw;
    Vec<2> xi, g; // g = 0: the fastest root of the always-on analysis at xi
  };
  for (const Case& c :
       {Case{1.05, 0.0, 0.0, ViscositySwitch::approaching, {1, 0}, {1, 0}}, // grows
        Case{1.05, 0.3, 1.0, ViscositySwitch::approaching, {1, 0}, {1, 0}}, // damped, switched
        Case{1.05, 0.3, 1.0, ViscositySwitch::approaching, {1, 1}, {1, 0}}, // damped oscillation
        Case{1.05, 0.0, 1.0, ViscositySwitch::always, {1, 0.25}, {0, 0}},   // grows, general k
        Case{1.05, 0.0, 1.0, ViscositySwitch::always, {0.75, 0.75}, {0, 0}},
        Case{1.05, 0.0, 1.0, ViscositySwitch::always, {0.75, 0.25}, {0, 0}}, // rho, S coupled
        Case{1.05, 0.3, 1.0, ViscositySwitch::always, {0.25, 0.75}, {0, 0}},
        Case{1.05, 0.3, 1.0, ViscositySwitch::always, {0.5, 0.25}, {0, 0}},
        Case{0.95, 0.0, 1.0, ViscositySwitch::always, {0.75, 0.5}, {0, 0}}}) {
    UlsphSettings s;
    s.artificial_stress_eps = c.eps, s.alpha = s.beta = c.alpha, s.viscosity_switch = c.sw;
    const Mat<2> cell = s.spacing * Mat<2>::Identity();
    const UlsphUniformState st = prestressed_state<2>(s, plane_stretch(c.stretch, 1.0));
    const UlsphAnalyser<2> analyser(s, cell, st);
    const BlochOperator<2> op = c.g.isZero() ? analyser.bloch(ViscosityLinearisation::always_on)
                                             : analyser.bloch_on_pattern(c.xi, c.g);
    ComplexDynMat vectors;
    const std::vector<std::complex<double>> roots = rate_roots(op, c.xi, &vectors);
    const Eigen::VectorXd scale = unit_scales(s, st.rho);
    // the fastest root that is no rest root (polarised along g when given)
    double largest = 0.0;
    for (const std::complex<double>& l : roots)
      largest = std::max(largest, std::abs(l));
    std::size_t pick = roots.size();
    for (std::size_t r = 0; r < roots.size(); ++r) {
      const Eigen::VectorXcd u = vectors.col(r).cwiseQuotient(scale.cast<std::complex<double>>());
      const double motion = u.head(4).squaredNorm();
      const bool along = c.g.isZero() || std::norm(c.g(0) * u(0) + c.g(1) * u(1)) +
                                                 std::norm(c.g(0) * u(2) + c.g(1) * u(3)) >
                                             0.5 * motion;
      if (std::abs(roots[r]) > 1e-6 * largest && along &&
          (pick == roots.size() || roots[r].real() > roots[pick].real()))
        pick = r;
    }
    REQUIRE(pick < roots.size());
    const std::complex<double> lambda = roots[pick];
    // the left eigenvector w (J^H w = conj(lambda) w), w^H u = 1
    ComplexDynMat left;
    const ComplexDynMat J = bloch_matrix(op, c.xi);
    const std::vector<std::complex<double>> lr = lapack_eigenvalues(J.adjoint(), false, &left);
    std::size_t lp = 0;
    for (std::size_t r = 1; r < lr.size(); ++r)
      if (std::abs(lr[r] - std::conj(lambda)) < std::abs(lr[lp] - std::conj(lambda))) lp = r;
    const Eigen::VectorXcd u = vectors.col(pick);
    const Eigen::VectorXcd w = left.col(lp) / std::conj(left.col(lp).dot(u));
    // the patch, seeded with Re(u) at 1e-9 of the units, run by EPEC at 0.1 dx/c_L
    const UlsphModel<2> model(s);
    const UlsphLattice<2> lat = uniform_lattice<2>(cell, 8, st);
    UlsphSystem<2> system(s, lat.patch);
    const double dt = 0.1 * s.spacing / s.longitudinal_speed();
    RateState state;
    state.y = seeded(lat, u.cwiseQuotient(scale.cast<std::complex<double>>()).normalized(), c.xi,
                     scale, 1e-7);
    const std::complex<double> z = lambda * dt;
    const double predicted = std::log(std::abs(1.0 + z + 0.5 * z * z)) / dt;
    // e^6 at most, 400 steps at most: far from round-off and from the nonlinear range
    const int steps = std::min(400, static_cast<int>(6.0 / std::abs(predicted * dt)));
    std::vector<double> log_amplitude;
    const Epec epec(dt);
    for (int n = 0; n <= steps; ++n) {
      log_amplitude.push_back(std::log(std::abs(w.dot(component(lat, state.y, c.xi)))));
      epec.advance(system, state);
    }
    const double measured = slope(log_amplitude) / dt;
    INFO("stretch " << c.stretch << " eps " << c.eps << " alpha " << c.alpha << " xi "
                    << format_point(c.xi) << ": lambda " << lambda << " 1/s");
    CHECK(std::abs(measured - predicted) <= 0.05 * std::abs(predicted));
    CHECK(std::abs(predicted - lambda.real()) <= 0.05 * std::abs(lambda.real()));
    WARN("twin, xi " << format_point(c.xi) << " stretch " << c.stretch << " eps " << c.eps
                     << " alpha " << c.alpha << " " << to_string(c.sw) << ": solver " << measured
                     << " 1/s, analysis " << predicted << " 1/s (Re lambda " << lambda.real()
                     << "), relative gap " << (measured - predicted) / predicted);
  }
}

namespace {

// Whether a random perturbation (1e-8 of the units, every unknown) of the lattice state grows by
// 1e3 within `steps` steps of dt.
bool blows_up(const UlsphSettings& s, const UlsphLattice<2>& lat, RateIntegrator integrator,
              double dt, int steps) {
  UlsphSystem<2> system(s, lat.patch);
  const Eigen::VectorXd unit = unit_scales(s, lat.state(UlsphLayout<2>::density));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RateState st;
  st.y = lat.state;
  for (int i = 0; i < st.y.size(); ++i)
    st.y(i) += 1e-8 * unit(i % m) * u(rng);
  auto size = [&] {
    const Eigen::VectorXd d = deviation(lat, st.y);
    double n = 0.0;
    for (int i = 0; i < d.size(); ++i)
      n += std::pow(d(i) / unit(i % m), 2);
    return std::sqrt(n);
  };
  const double start = size();
  const Epec epec(dt);
  const RateLeapfrog leapfrog(dt, VelocityEstimate::extrapolated);
  if (integrator == RateIntegrator::leapfrog) leapfrog.start(system, st);
  for (int n = 0; n < steps; ++n) {
    if (integrator == RateIntegrator::epec)
      epec.advance(system, st);
    else
      leapfrog.advance(system, st);
    if (!(size() < 1e3 * start)) return true;
  }
  return false;
}

} // namespace

TEST_CASE("ULSPH: the solver's blow-up time step is the predicted critical step", "[ulsph]") {
  struct Case {
    WeightKind kernel;
    double hdx;
  };
  for (const Case& c : {Case{WeightKind::wendland_c2, 1.5}, Case{WeightKind::cubic, 1.2}}) {
    UlsphSettings s;
    s.kernel = c.kernel, s.hdx = c.hdx, s.viscosity_switch = ViscositySwitch::always;
    const Mat<2> cell = s.spacing * Mat<2>::Identity();
    const UlsphUniformState st = prestressed_state<2>(s, plane_stretch(0.97, 1.0));
    const UlsphAnalyser<2> analyser(s, cell, st);
    const BlochOperator<2> op = analyser.bloch(ViscosityLinearisation::always_on);
    RateStabilityOptions ro;
    ro.k_samples = 8;
    REQUIRE(analyse_rates(op, analyser.reference_speed(), ro).verdict == Verdict::stable);
    const UlsphLattice<2> lat = uniform_lattice<2>(cell, 8, st);
    for (RateIntegrator integrator : {RateIntegrator::epec, RateIntegrator::leapfrog}) {
      TimeStepOptions o;
      o.integrator = integrator;
      const TimeStepLimit<2> limit = critical_time_step(op, patch_zone_samples<2>(8), o);
      REQUIRE_FALSE(limit.unstable_for_every_dt);
      const double predicted = limit.critical_dt;
      double lo = 0.5 * predicted, hi = 2.0 * predicted;
      REQUIRE_FALSE(blows_up(s, lat, integrator, lo, 1000));
      REQUIRE(blows_up(s, lat, integrator, hi, 1000));
      while (hi - lo > 2e-3 * predicted) {
        const double mid = 0.5 * (lo + hi);
        (blows_up(s, lat, integrator, mid, 1000) ? hi : lo) = mid;
      }
      const double measured = 0.5 * (lo + hi);
      CHECK(std::abs(measured / predicted - 1.0) <= 0.03);
      WARN(to_string(c.kernel) << " hdx " << c.hdx << ", compression 0.97, "
                               << to_string(integrator) << ": blow-up dt "
                               << measured * s.longitudinal_speed() / s.spacing
                               << " dx/c_L, predicted "
                               << predicted * s.longitudinal_speed() / s.spacing
                               << " dx/c_L (ratio " << measured / predicted << ") at xi "
                               << format_point(limit.xi_critical));
    }
  }
}

TEST_CASE("ULSPH twin, leapfrog form: the solver's growth is ln rho(G) / dt", "[ulsph]") {
  for (double alpha : {0.0, 1.0}) {
    UlsphSettings s;
    s.artificial_stress_eps = 0.0, s.alpha = s.beta = alpha;
    s.viscosity_switch = ViscositySwitch::always;
    const Mat<2> cell = s.spacing * Mat<2>::Identity();
    const UlsphUniformState st = prestressed_state<2>(s, plane_stretch(1.05, 1.0));
    const UlsphAnalyser<2> analyser(s, cell, st);
    const BlochOperator<2> op = analyser.bloch(ViscosityLinearisation::always_on);
    const Vec<2> xi(1.0, 0.25);
    const double dt = 0.1 * s.spacing / s.longitudinal_speed();
    const double predicted =
        std::log(step_spectral_radius(bloch_matrix(op, xi), op.kicked, dt, RateIntegrator::leapfrog,
                                      VelocityEstimate::extrapolated)) /
        dt;
    REQUIRE(predicted > 0.0);
    const UlsphLattice<2> lat = uniform_lattice<2>(cell, 8, st);
    UlsphSystem<2> system(s, lat.patch);
    const Eigen::VectorXd scale = unit_scales(s, st.rho);
    ComplexDynMat vectors;
    const std::vector<std::complex<double>> roots = rate_roots(op, xi, &vectors);
    Eigen::Index fastest = 0; // seed the growing root's eigenvector
    for (std::size_t r = 1; r < roots.size(); ++r)
      if (roots[r].real() > roots[fastest].real()) fastest = static_cast<Eigen::Index>(r);
    RateState state;
    state.y = seeded(
        lat, vectors.col(fastest).cwiseQuotient(scale.cast<std::complex<double>>()).normalized(),
        xi, scale, 1e-9);
    const RateLeapfrog leapfrog(dt, VelocityEstimate::extrapolated);
    leapfrog.start(system, state);
    std::vector<double> log_size;
    const int steps = static_cast<int>(12.0 / (predicted * dt));
    for (int n = 0; n <= steps; ++n) {
      log_size.push_back(std::log(
          component(lat, state.y, xi).cwiseQuotient(scale.cast<std::complex<double>>()).norm()));
      leapfrog.advance(system, state);
    }
    const double measured = slope(log_size) / dt;
    CHECK(std::abs(measured - predicted) <= 0.05 * predicted);
    WARN("leapfrog twin, xi (1, 0.25), alpha "
         << alpha << ": solver " << measured << " 1/s, analysis " << predicted
         << " 1/s, relative gap " << (measured - predicted) / predicted);
  }
}
