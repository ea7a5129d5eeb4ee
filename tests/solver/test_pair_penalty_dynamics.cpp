// The solver and the analysis see the same pairwise hourglass penalty (pair_penalty.hpp): on a
// periodic patch of LAMMPS's shipped TLSPH setting (hg = 10, h = 2.01 dx, spiky kernel, corrected
// gradient, nodal), the zone-boundary mode (pi, 0), longitudinal, seeded in the explicit solver
// oscillates at the analysis' omega (from D(k) by AD of the force), as leapfrog's discrete
// frequency sin(w dt / 2) = omega dt / 2 predicts; without hg the same mode is a zero-energy mode
// and stays where it was put.
#include "mfstab/dispersion.hpp"
#include "mfstab/leapfrog.hpp"
#include "mfstab/particle_system.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mfstab;
using Vec2 = Vec<2>;
using Mat2 = Mat<2>;

namespace {

constexpr double dx = 1e-3, rho = 1000.0; // m, kg/m^3
const StVenantKirchhoff material{1.0e6, 1.5e6};

DiscretisationSpec lammps_tlsph(double hg) {
  DiscretisationSpec s;
  s.dim = 2;
  s.integration = Integration::nodal;
  s.spacing = dx;
  s.density = rho;
  s.kernel.weight = WeightKind::spiky;
  s.kernel.support_ratio = 2.01;
  s.kernel.pair_penalty = {PairPenaltyKind::lammps, hg};
  return s;
}

// omega^2 of the longitudinal (pi, 0) mode from the analysis (rad^2/s^2)
double analysed_omega2(const DiscretisationSpec& s, const Vec2& k) {
  const ComplexMat<2> D =
      dispersion_matrix<2>(stiffness_blocks<2>(s, material, Mat2::Identity()), k);
  return D(0, 0).real() / particle_mass(s);
}

// u_0(t) / u_0(0) of particle 0 after `steps` leapfrog steps of dt, the mode seeded at rest
double solver_ratio(const DiscretisationSpec& s, const Vec2& k, double dt, int steps) {
  ParticleSystem<2> sys(InternalForce<2>(periodic_patch<2>(s, 8), s.kernel, material), rho,
                        Mat2::Identity());
  LeapfrogState st;
  st.x = sys.homogeneous_positions();
  st.v = Eigen::VectorXd::Zero(st.x.size());
  const double amplitude = 1e-6 * dx;
  const ParticleModel<2>& m = sys.force().model();
  for (std::size_t J = 0; J < m.X.size(); ++J)
    st.x(2 * J) += amplitude * std::cos(k.dot(m.X[J]));
  const double x0 = m.X[0](0);
  Leapfrog lf(dt);
  lf.start(sys, st);
  for (int n = 0; n < steps; ++n) {
    lf.advance(sys, st);
    sys.accept_step();
  }
  return (st.x(0) - x0) / (amplitude * std::cos(k.dot(m.X[0])));
}

} // namespace

TEST_CASE("pair penalty dynamics: the seeded (pi, 0) mode oscillates at the analysis' omega",
          "[pair_penalty]") {
  const Vec2 k(M_PI / dx, 0.0);
  const DiscretisationSpec on = lammps_tlsph(10.0);
  const double omega = std::sqrt(analysed_omega2(on, k));
  REQUIRE(omega > 0.0);
  const double dt = 0.1 / omega;
  const double w = 2.0 / dt * std::asin(0.5 * omega * dt); // leapfrog's frequency
  const int steps = 20;                                    // 2 rad of phase
  const double ratio = solver_ratio(on, k, dt, steps);
  INFO("omega = " << omega << " rad/s, u(t)/u(0) = " << ratio
                  << ", cos(w t) = " << std::cos(w * steps * dt));
  CHECK(ratio == Approx(std::cos(w * steps * dt)).margin(2e-5));
  CHECK(std::abs(ratio - std::cos(omega * steps * dt)) > 3e-4); // leapfrog's w, not omega
  // without hg: omega^2 = 0 in the analysis, and the mode does not move in the solver
  const DiscretisationSpec off = lammps_tlsph(0.0);
  CHECK(std::abs(analysed_omega2(off, k)) < 1e-9 * omega * omega);
  CHECK(solver_ratio(off, k, dt, steps) == Approx(1.0).margin(1e-6));
}
