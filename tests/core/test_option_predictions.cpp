// Predictions of the analysis checked against independent computations, for every option of the
// 2D table (option_combination.hpp): the dispersion matrix against the finite-body spectrum of a
// periodic patch, and the explicit solver's growth of an unstable state against the predicted
// rate. The 1D uncorrected chain against its closed-form dispersion relations: Lagrangian, and
// Eulerian (Shepard normalisation moved with the particles; Swegle's rule with omega^2 itself).
#include "option_combination.hpp"

#include "mfstab/eigenvalues.hpp"
#include "mfstab/finite_body.hpp"
#include "mfstab/leapfrog.hpp"
#include "mfstab/particle_system.hpp"
#include "mfstab/stability.hpp"
#include "mfstab/swegle.hpp"

#include <catch2/catch.hpp>

#include <optional>

using namespace mfstab;
using mfstab::test::all_combinations;
using mfstab::test::Combination;

TEST_CASE("every option: D(k) equals the finite-body spectrum of a periodic patch at its "
          "commensurate wave vectors") {
  const Material mat = PaperHyperelastic{};
  for (const Combination& c : all_combinations({2.0}, {WeightKind::quartic})) {
    INFO(c.name());
    const DiscretisationSpec s = c.spec();
    Mat<2> F;
    F << 1.12, 0.08, 0.0, 0.96;
    const int cells = patch_cells_needed<2>(s, F);
    const InternalForce<2> force(periodic_patch<2>(s, cells), s.kernel, mat);
    ModesOptions o;
    o.modes = 2 * cells * cells;
    o.solver = ModesOptions::Solver::dense;
    const ModesResult<2> body =
        lowest_modes<2>(force, homogeneous_configuration(force.model(), F), s.density, {}, o);
    const auto blocks = stiffness_blocks<2>(s, mat, F);
    const double mass = particle_mass(s);
    std::vector<std::complex<double>> predicted;
    for (int i = 0; i < cells; ++i)
      for (int j = 0; j < cells; ++j) {
        const Vec<2> k(2 * M_PI * i / (cells * s.spacing), 2 * M_PI * j / (cells * s.spacing));
        for (auto mu : lapack_eigenvalues(dispersion_matrix<2>(blocks, k), false))
          predicted.push_back(mu / mass);
      }
    REQUIRE(body.modes.size() == predicted.size());
    double worst = 0, scale = 0;
    std::vector<char> used(body.modes.size(), 0);
    for (const auto& p : predicted) {
      std::size_t best = 0;
      double d = 1e300;
      for (std::size_t b = 0; b < body.modes.size(); ++b)
        if (!used[b] && std::abs(body.modes[b].omega2 - p) < d)
          d = std::abs(body.modes[b].omega2 - p), best = b;
      used[best] = 1;
      worst = std::max(worst, d);
      scale = std::max(scale, std::abs(p));
    }
    INFO(cells << " x " << cells << " cells: max |omega^2_body - omega^2(k)| = " << worst << " of "
               << scale << " rad^2/s^2");
    CHECK(worst < 1e-8 * scale);
  }
}

TEST_CASE("every option: the explicit solver grows an unstable state at the predicted rate") {
  // Twin check on a periodic patch: the largest growth rate over the patch's commensurate wave
  // vectors, from D(k) of the analysis, against the growth of a small random perturbation
  // integrated by the leapfrog solver on the same InternalForce (measured between two late times).
  const Material mat = PaperHyperelastic{};
  const std::vector<Mat<2>> candidates = {plane_stretch(2.2, 1.4), plane_stretch(1.1, 1.0),
                                          plane_stretch(1.5, 1.8), plane_stretch(1.0, 0.97)};
  for (const Combination& c : all_combinations({2.0}, {WeightKind::quartic})) {
    if (c.integration == Integration::nodal && c.arrangement == Arrangement::triangles) continue;
    INFO(c.name());
    const DiscretisationSpec s = c.spec();
    const StateAnalyser<2> an(s, mat);
    std::optional<Mat<2>> state;
    for (const Mat<2>& F : candidates)
      if (an.analyse(F).verdict == Verdict::unstable) {
        state = F;
        break;
      }
    REQUIRE(state);
    const Mat<2> F = *state;
    const int cells = std::max(patch_cells_needed<2>(s, F), 12);
    const double mass = particle_mass(s);
    // prediction: the fastest commensurate mode, its wave vector and polarisation
    const auto blocks = stiffness_blocks<2>(s, mat, F);
    double predicted = 0.0, omega_max = 0.0;
    Vec<2> k_fast = Vec<2>::Zero();
    ComplexVec<2> g_fast = ComplexVec<2>::Zero();
    for (int i = 0; i < cells; ++i)
      for (int j = 0; j < cells; ++j) {
        const Vec<2> k(2 * M_PI * i / (cells * s.spacing), 2 * M_PI * j / (cells * s.spacing));
        const ComplexMat<2> D = dispersion_matrix<2>(blocks, k);
        for (auto mu : small_eigenvalues<2>(D, false)) {
          const double growth = std::sqrt(std::max(0.0, 0.5 * (std::abs(mu) - mu.real())) / mass);
          if (growth > predicted)
            predicted = growth, k_fast = k, g_fast = small_eigenvector<2>(D, mu);
          omega_max = std::max(omega_max, std::sqrt(std::abs(mu) / mass));
        }
      }
    REQUIRE(predicted > 0.0);
    // measurement: seeded with that plane wave, u_J = Re(g exp(i k.X_J)), 1e-10 h
    InternalForce<2> force(periodic_patch<2>(s, cells), s.kernel, mat);
    ParticleSystem<2> system(force, s.density, F);
    LeapfrogState st;
    st.x = system.homogeneous_positions();
    const Eigen::VectorXd x0 = st.x;
    const ParticleModel<2>& m = system.force().model();
    for (std::size_t J = 0; J < m.num_particles(); ++J) {
      const std::complex<double> phase(std::cos(k_fast.dot(m.X[J])), std::sin(k_fast.dot(m.X[J])));
      for (int a = 0; a < 2; ++a)
        st.x(2 * J + a) += 1e-10 * s.spacing * (g_fast(a) * phase).real() / g_fast.norm();
    }
    st.v = Eigen::VectorXd::Zero(st.x.size());
    const Leapfrog lf(0.2 / omega_max);
    lf.start(system, st);
    // integrate 14 e-foldings of the predicted mode, measure over the last 6
    const long steps = static_cast<long>(std::ceil(14.0 / (predicted * lf.dt())));
    const long mark = static_cast<long>(std::ceil(8.0 / (predicted * lf.dt())));
    double a_mark = 0.0;
    for (long n = 0; n < steps; ++n) {
      lf.advance(system, st);
      if (n + 1 == mark) a_mark = (st.x - x0).norm();
    }
    const double measured = std::log((st.x - x0).norm() / a_mark) / ((steps - mark) * lf.dt());
    INFO("state (" << F(0, 0) << ", " << F(1, 1) << "): predicted " << predicted
                   << " 1/s, measured " << measured << " 1/s over " << steps << " steps");
    CHECK(measured == Approx(predicted).epsilon(0.02));
  }
}

TEST_CASE("the Eulerian kernel with SPH gradients is refused with the reason") {
  KernelSettings k;
  k.frame = KernelFrame::eulerian;
  k.gradient = GradientKind::sph;
  CHECK_THROWS_WITH(k.validate(), Catch::Contains("sph") && Catch::Contains("Eulerian"));
}

TEST_CASE("1D uncorrected chain, nodal integration: D(k) is the closed form written from W' and "
          "the modulus at the points' own F") {
  // Lagrangian kernel at particle I, neighbours n = J - I at distance |n| h inside R0:
  //   g_n = -sign(n) W'(|n| h / R0) / (R0 Z),  Z = sum_n W(|n| h / R0) (Shepard) or c_1 R0 / h
  //   (SPH, c_1 = int W), sum_n g_n = 0 by symmetry;
  //   M = sum_n n h g_n,  F_q = 1 + (lambda - 1) M,  beta(k) = 2 i sum_{n>0} g_n sin(k n h),
  //   D(k) = h A(F_q) |beta(k)|^2   (A = dP/dF of the uniaxial plane-strain state, V0 = h).
  const Material mat = NeoHookean{1e6, 2e6};
  for (GradientKind g : {GradientKind::shepard, GradientKind::sph})
    for (double R : {1.5, 2.0, 3.2})
      for (WeightKind w : all_weight_kinds) {
        DiscretisationSpec s;
        s.dim = 1;
        s.integration = Integration::nodal;
        s.kernel.gradient = g;
        s.kernel.weight = w;
        s.kernel.support_ratio = R;
        const double h = s.spacing, R0 = R * h, lam = 1.15;
        const int nmax = static_cast<int>(std::ceil(R));
        double Z = 1.0; // W(0)
        for (int n = 1; n <= nmax; ++n)
          Z += 2.0 * weight_value(w, n / R);
        if (g == GradientKind::sph) Z = weight_integral(w, 1) * R0 / h;
        std::vector<double> gn(nmax + 1, 0.0);
        double M = 0.0;
        for (int n = 1; n <= nmax; ++n) {
          gn[n] = -weight_slope(w, n / R) / (R0 * Z);
          M += 2.0 * n * h * gn[n]; // n and -n: (-n h)(-g_n) = n h g_n
        }
        const double Fq = 1.0 + (lam - 1.0) * M;
        const double A = tangent_moduli(mat, embed_in_3d<1, double>(Mat<1>::Constant(Fq)), 1)(0, 0);
        const auto blocks = stiffness_blocks<1>(s, mat, Mat<1>::Constant(lam));
        for (double kh : {0.3, 1.0, 2.0, 2.9}) {
          double beta = 0.0;
          for (int n = 1; n <= nmax; ++n)
            beta += 2.0 * gn[n] * std::sin(kh * n);
          const double expected = h * A * beta * beta;
          const double D = dispersion_matrix<1>(blocks, Vec<1>(kh / h))(0, 0).real();
          INFO(to_string(g) << ", " << to_string(w) << ", R0 = " << R << " h, kh = " << kh
                            << ": M = " << M << ", D = " << D << ", closed form " << expected);
          CHECK(D == Approx(expected).epsilon(1e-9).margin(1e-12 * A / h));
        }
      }
}

namespace {

/// The Eulerian-kernel 1D chain with uncorrected Shepard gradients and nodal integration,
/// linearised by hand about x_J = lambda X_J (the derivation is in the test below). Rc is the
/// current support radius (EulerianSupport::fixed), the quadrature volume V = h.
struct EulerianShepardChain {
  WeightKind weight;
  double h, Rc, lambda;
  int nmax;         // neighbours n = 1 .. nmax on each side may lie inside the support
  double S0 = 0.0;  // sum_n W_n, W_0 = 1
  double m = 0.0;   // current moment sum_n (x_{I+n} - x_I) gamma_n
  double F = 0.0;   // F_q: F^-1 = 1 - (1 - 1/lambda) m
  double P = 0.0;   // first Piola at F_q (Pa)
  double A = 0.0;   // dP/dF at F_q (Pa)
  double tau = 0.0; // Kirchhoff stress P F (Pa)

  EulerianShepardChain(WeightKind w, double ratio, double spacing, double stretch,
                       const Material& mat)
      : weight(w), h(spacing), Rc(ratio * spacing), lambda(stretch),
        nmax(static_cast<int>(std::ceil(ratio / stretch)) + 1) {
    S0 = 1.0;
    double sum_nW1 = 0.0;
    for (int n = 1; n <= nmax; ++n) {
      S0 += 2.0 * W(n);
      sum_nW1 += n * W1(n);
    }
    m = -2.0 * lambda * h * sum_nW1 / (Rc * S0);
    F = 1.0 / (1.0 - (1.0 - 1.0 / lambda) * m);
    const Mat3 F3 = embed_in_3d<1, double>(Mat<1>::Constant(F));
    P = first_piola(mat, F3)(0, 0);
    A = tangent_moduli(mat, F3, 1)(0, 0);
    tau = P * F;
  }
  double q(int n) const { return n * lambda * h / Rc; }
  double W(int n) const { return weight_value(weight, q(n)); }
  double W1(int n) const { return weight_slope(weight, q(n)); }
  double W2(int n) const { return weight_curvature(weight, q(n)); }

  /// D(k) (Pa/m), step (6) of the derivation.
  double D(double k) const {
    double b = 0.0, T = 0.0, ds = 0.0, C = 1.0;
    for (int n = 1; n <= nmax; ++n) {
      const double s = std::sin(k * n * h), c = std::cos(k * n * h);
      b += -2.0 * W1(n) * s / (Rc * S0);
      T += 2.0 * n * W2(n) * s / (Rc * Rc);
      ds += 2.0 * W2(n) * (1.0 - c) / (Rc * Rc);
      C += 2.0 * W(n) * c;
    }
    const double material =
        (A * F + P) * F * F *
        (b * b * (1.0 + (1.0 - 1.0 / lambda) * m) - (lambda - 1.0) * h * b * T / S0);
    const double stress = tau * (b * b - (S0 + C) * ds / (S0 * S0));
    return h * (material + stress);
  }
};

} // namespace

TEST_CASE("1D Eulerian Shepard chain with nodal integration: D(k) is the closed form written from "
          "W W' W'' the stress and the modulus and gives Swegle's rule") {
  // Particle I at x_I = lambda I h, quadrature point q = I with V = h, neighbours n = J - I.
  // (1) Shepard functions at x_I with signed r_n = x_I - x_{I+n}: w(r) = W(|r|/Rc),
  //     w'(r) = sgn(r) W'/Rc, w''(r) = W''/Rc^2; S = sum_n w(r_n), s = sum_n w'(r_n),
  //     gamma_n = (w'(r_n) - w(r_n) s / S) / S   (kernel.hpp).
  // (2) Homogeneous state, r_n = -n lambda h, W_n = W(|n| lambda h / Rc) (W'_n, W''_n alike):
  //     s = 0 by symmetry, S0 = sum_n W_n, gamma_n = -sgn(n) W'_n / (Rc S0),
  //     m = sum_n n lambda h gamma_n = -(2 lambda h / (Rc S0)) sum_{n>0} n W'_n,
  //     F^-1 = 1 - sum_n (u_{I+n} - u_I) gamma_n = 1 - (lambda - 1) h sum_n n gamma_n
  //          = 1 - (1 - 1/lambda) m.
  // (3) Plane wave delta x_J = exp(i k X_J): every variation at point I is exp(i k X_I) times
  //     delta r_n = 1 - e^{iknh},  delta(u_{I+n} - u_I) = e^{iknh} - 1, so that
  //     delta S = sum_n w'_n delta r_n = -i S0 b,  b = -(2/(Rc S0)) sum_{n>0} W'_n sin(knh),
  //     delta s = sum_n w''_n delta r_n = (2/Rc^2) sum_{n>0} W''_n (1 - cos(knh)),
  //     delta gamma_n = w''_n delta r_n / S0 - W_n delta s / S0^2 - w'_n delta S / S0^2
  //     (the normalisation: every neighbour's motion moves every gamma_n).
  // (4) beta = sum_n gamma_n e^{iknh} = i b, and with T = (2/Rc^2) sum_{n>0} n W''_n sin(knh),
  //     sum_n n delta gamma_n = -i T / S0 + beta m / (lambda h), hence
  //     delta F^-1 = -beta - (lambda - 1) h sum_n n delta gamma_n
  //                = -beta (1 + (1 - 1/lambda) m) + i (lambda - 1) h T / S0,
  //     delta F = -F^2 delta F^-1.
  // (5) f_0 = sum_I h tau(F_I) gamma^I_{0-I}, tau = P F; the point I = -n carries e^{-iknh}:
  //     D = h [tau'(F) delta F sum_n gamma_n e^{-iknh} + tau sum_n delta gamma_n e^{-iknh}],
  //     sum_n gamma_n e^{-iknh} = conj(beta) = -beta,  tau' = d(P F)/dF = A F + P, and from
  //     sum_n w''_n (e^{-iknh} - 1) = -delta s, sum_n W_n e^{-iknh} = C = sum_n W_n cos(knh),
  //     sum_n w'_n e^{-iknh} = delta S:
  //     sum_n delta gamma_n e^{-iknh} = b^2 - (S0 + C) delta s / S0^2.
  // (6) D(k) = h { (A F + P) F^2 [b^2 (1 + (1 - 1/lambda) m) - (lambda - 1) h b T / S0]
  //              + tau [b^2 - (S0 + C) delta s / S0^2] },   F, P, A, tau at the point's own F.
  //     At lambda = 1 it is h A b^2, the Lagrangian chain's form.
  const Material mat = NeoHookean{1e6, 2e6};
  double worst = 0.0;
  for (WeightKind w : all_weight_kinds)
    for (double R : {1.5, 2.0, 2.7})
      for (double lam : {0.9, 1.0, 1.15}) {
        DiscretisationSpec s;
        s.dim = 1;
        s.integration = Integration::nodal;
        s.kernel.frame = KernelFrame::eulerian;
        s.kernel.gradient = GradientKind::shepard;
        s.kernel.eulerian_support = EulerianSupport::fixed;
        s.kernel.weight = w;
        s.kernel.support_ratio = R;
        const EulerianShepardChain chain(w, R, s.spacing, lam, mat);
        const double h = s.spacing, scale = chain.A / h;
        const Mat<1> F = Mat<1>::Constant(lam);
        // the point carries F^-1 = 1 - (1 - 1/lambda) m, not lambda
        const double Fq = cell_point_states<1>(s, mat, F)[0].F(0, 0);
        INFO(to_string(w) << ", R0 = " << R << " h, lambda = " << lam << ": m = " << chain.m
                          << ", F_q = " << Fq << ", closed form " << chain.F);
        CHECK(Fq == Approx(chain.F).epsilon(1e-13));
        const auto blocks = stiffness_blocks<1>(s, mat, F);
        for (double kh : {0.3, 1.0, 2.0, 2.9, M_PI}) {
          const double D = dispersion_matrix<1>(blocks, Vec<1>(kh / h))(0, 0).real();
          const double expected = chain.D(kh / h);
          INFO("kh = " << kh << ": D = " << D << ", closed form " << expected << " Pa/m");
          CHECK(D == Approx(expected).epsilon(1e-8).margin(1e-12 * scale));
          if (std::abs(expected) > 1e-6 * scale)
            worst = std::max(worst, std::abs(D - expected) / std::abs(expected));
        }
      }
  INFO("max |D_AD - D_closed| / |D_closed| = " << worst);
  CHECK(worst < 1e-8);

  // Swegle's rule. Support 1.5 h, 0.8 <= lambda <= 1.3: only n = +-1 inside (lambda/1.5 < 1 <=
  // 2 lambda/1.5). At kh = pi, b = T = 0, C = 1 - 2 W_1, S0 + C = 2, delta s = 4 W''_1 / Rc^2:
  //   omega^2(pi/h) = D / (rho0 h) = -8 tau W''_1 / (rho0 Rc^2 S0^2),
  // negative exactly where W''(lambda h/Rc) sigma > 0 (sigma = tau / J has tau's sign). Where it
  // is positive the material term dominates the stress term tau b^2 at every k for this material.
  const Material soft = NeoHookean{1e6, 0.5e6};
  for (WeightKind w : all_weight_kinds)
    for (double lam : {0.8, 0.9, 0.95, 1.05, 1.1, 1.2, 1.3}) {
      DiscretisationSpec s;
      s.dim = 1;
      s.integration = Integration::nodal;
      s.kernel.frame = KernelFrame::eulerian;
      s.kernel.gradient = GradientKind::shepard;
      s.kernel.weight = w;
      s.kernel.support_ratio = 1.5;
      const double h = s.spacing, rho = s.density, mass = particle_mass(s);
      const EulerianShepardChain chain(w, 1.5, h, lam, soft);
      REQUIRE(chain.W(1) > 0.0);
      REQUIRE(chain.W(2) == 0.0);
      const double W2 = chain.W2(1);
      const double omega2_pi =
          -8.0 * chain.tau * W2 / (rho * chain.Rc * chain.Rc * chain.S0 * chain.S0);
      const auto blocks = stiffness_blocks<1>(s, soft, Mat<1>::Constant(lam));
      const double omega2_scale = chain.A / (h * mass);
      double min_omega2 = 1e300, worst_swegle = 0.0;
      for (int t = 1; t <= 64; ++t) {
        const double k = t * M_PI / (64 * h);
        const double omega2 = chain.D(k) / mass;
        const double omega2_AD = dispersion_matrix<1>(blocks, Vec<1>(k))(0, 0).real() / mass;
        CHECK(omega2_AD == Approx(omega2).epsilon(1e-8).margin(1e-12 * omega2_scale));
        worst_swegle =
            std::max(worst_swegle, std::abs(omega2_AD - omega2) / (std::abs(omega2) + 1e-12));
        min_omega2 = std::min(min_omega2, omega2);
      }
      const SweglePrediction p = swegle_prediction(w, lam, h, 1.5 * h, chain.tau / chain.F);
      INFO(to_string(w) << ", lambda = " << lam << ": tau = " << chain.tau << " Pa, W''_1 = " << W2
                        << ", omega^2(pi/h) = " << omega2_pi << " (closed form "
                        << chain.D(M_PI / h) / mass << "), min omega^2 = " << min_omega2
                        << " rad^2/s^2, max rel. error against AD " << worst_swegle);
      CHECK(chain.D(M_PI / h) / mass == Approx(omega2_pi).epsilon(1e-12));
      CHECK((omega2_pi < 0.0) == (W2 * chain.tau > 0.0));
      CHECK((min_omega2 < 0.0) == (W2 * chain.tau > 0.0));
      CHECK((min_omega2 < 0.0) == p.destabilising);
    }
}
