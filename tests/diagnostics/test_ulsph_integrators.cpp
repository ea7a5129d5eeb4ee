// The rate integrators (solver/mfstab/rate_integrators.hpp) against the analysis
// (analysis/mfstab/amplification.hpp):
//   - one solver step of EPEC and of the leapfrog form on a linear system is the analysis'
//     amplification matrix;
//   - the critical steps of a damped oscillator: Belytschko's (2/omega)(sqrt(1 + xi^2) - xi) for
//     the leapfrog form with the half-step velocity, 2/omega undamped with either estimate, EPEC
//     unstable for every dt without damping (|g|^2 = 1 + (omega dt)^4 / 4).
#include "mfstab/amplification.hpp"
#include "mfstab/rate_integrators.hpp"
#include "mfstab/ulsph_analysis.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace mfstab;

namespace {

constexpr int m = UlsphLayout<2>::unknowns;

// y' = J y for complex J, as the real system (Re y, Im y).
class LinearSystem : public FirstOrderSystem {
public:
  LinearSystem(ComplexDynMat J, std::vector<bool> kicked) : J_(std::move(J)) {
    kicked_ = kicked;
    kicked_.insert(kicked_.end(), kicked.begin(), kicked.end());
  }
  int size() const override { return static_cast<int>(2 * J_.rows()); }
  void rate(double, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) override {
    const int n = static_cast<int>(J_.rows());
    const Eigen::VectorXcd z = y.head(n).cast<std::complex<double>>() +
                               std::complex<double>(0, 1) * y.tail(n).cast<std::complex<double>>();
    const Eigen::VectorXcd r = J_ * z;
    dydt.resize(2 * n);
    dydt << r.real(), r.imag();
  }
  std::vector<bool> kicked() const override { return kicked_; }

private:
  ComplexDynMat J_;
  std::vector<bool> kicked_;
};

Eigen::VectorXd real_of(const Eigen::VectorXcd& z) {
  Eigen::VectorXd y(2 * z.size());
  y << z.real(), z.imag();
  return y;
}

} // namespace

TEST_CASE("rate integrators: one solver step is the analysis' amplification matrix", "[ulsph]") {
  UlsphSettings s;
  const UlsphAnalyser<2> a(s, s.spacing * Mat<2>::Identity(),
                           prestressed_state<2>(s, plane_stretch(1.05, 1.0)));
  const BlochOperator<2> op = a.bloch();
  const Vec<2> xi(0.5, 0.25);
  const ComplexDynMat J = bloch_matrix(op, xi);
  const double dt = 0.2 * s.spacing / s.longitudinal_speed();
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::VectorXcd y0(m);
  for (int i = 0; i < m; ++i)
    y0(i) = std::complex<double>(n(rng), n(rng));
  LinearSystem system(J, op.kicked);
  const int steps = 7;
  {
    RateState st;
    st.y = real_of(y0);
    const Epec epec(dt);
    for (int i = 0; i < steps; ++i)
      epec.advance(system, st);
    Eigen::VectorXcd expected = y0;
    const ComplexDynMat G = epec_amplification(J, dt);
    for (int i = 0; i < steps; ++i)
      expected = G * expected;
    CHECK((st.y - real_of(expected)).norm() <= 1e-12 * st.y.norm());
  }
  for (VelocityEstimate e : {VelocityEstimate::half_step, VelocityEstimate::extrapolated}) {
    RateState st;
    st.y = real_of(y0);
    const RateLeapfrog leapfrog(dt, e);
    leapfrog.start(system, st);
    for (int i = 0; i < steps; ++i)
      leapfrog.advance(system, st);
    Eigen::VectorXcd z(m + 2);
    z << y0, y0.segment<2>(UlsphLayout<2>::velocity); // (y, v*), v*_0 = v_0
    const ComplexDynMat G = leapfrog_amplification(J, op.kicked, dt, e);
    for (int i = 0; i < steps; ++i)
      z = G * z;
    CHECK((st.y - real_of(z.head(m))).norm() <= 1e-12 * st.y.norm());
    const Eigen::VectorXcd v_star = z.tail(2);
    CHECK(std::abs(st.estimate(2) - v_star(0).real()) <= 1e-12 * st.y.norm());
  }
}

TEST_CASE("rate integrators: critical steps of a damped oscillator", "[ulsph]") {
  const double omega = 3.0;
  for (double xi : {0.0, 0.1, 0.5}) {
    BlochOperator<2> op;
    op.unknowns = 2;
    op.lattice = Mat<2>::Identity();
    Eigen::MatrixXd J(2, 2);
    J << 0.0, 1.0, -omega * omega, -2.0 * xi * omega;
    op.blocks.push_back({Eigen::Vector2i::Zero(), J});
    op.kicked = {false, true};
    const std::vector<Vec<2>> samples{Vec<2>::Zero()};
    TimeStepOptions o;
    o.integrator = RateIntegrator::leapfrog;
    o.estimate = VelocityEstimate::half_step;
    const double belytschko = 2.0 / omega * (std::sqrt(1.0 + xi * xi) - xi);
    CHECK(critical_time_step(op, samples, o).critical_dt == Approx(belytschko).epsilon(1e-6));
    o.estimate = VelocityEstimate::extrapolated;
    const double extrapolated = critical_time_step(op, samples, o).critical_dt;
    if (xi == 0.0) CHECK(extrapolated == Approx(2.0 / omega).epsilon(1e-6));
    WARN("leapfrog, damping ratio " << xi << ": omega dt_crit = " << omega * belytschko
                                    << " (half-step velocity), " << omega * extrapolated
                                    << " (extrapolated, LAMMPS)");
    o.integrator = RateIntegrator::epec;
    const TimeStepLimit<2> e = critical_time_step(op, samples, o);
    if (xi == 0.0) {
      CHECK(e.unstable_for_every_dt);
      const ComplexDynMat Jc = J.cast<std::complex<double>>();
      for (double w : {0.01, 0.1, 1.0}) // |g|^2 = 1 + (omega dt)^4 / 4
        CHECK(std::pow(step_spectral_radius(Jc, op.kicked, w / omega, RateIntegrator::epec,
                                            VelocityEstimate::half_step),
                       2) == Approx(1.0 + std::pow(w, 4) / 4.0).epsilon(1e-12));
    } else {
      // independent: bisect |1 + z + z^2/2| = 1 on the scalar roots z = lambda dt
      const std::complex<double> lambda(-xi * omega, omega * std::sqrt(1.0 - xi * xi));
      auto g = [&](double dt) {
        const std::complex<double> z = lambda * dt;
        return std::abs(1.0 + z + 0.5 * z * z);
      };
      double lo = 1e-6, hi = 10.0;
      for (int i = 0; i < 200; ++i)
        (g(0.5 * (lo + hi)) > 1.0 ? hi : lo) = 0.5 * (lo + hi);
      CHECK_FALSE(e.unstable_for_every_dt);
      CHECK(e.critical_dt == Approx(lo).epsilon(1e-5));
    }
  }
}
