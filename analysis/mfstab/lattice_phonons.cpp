#include "mfstab/lattice_phonons.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace mfstab {

void PhononOptions::validate() const {
  if (q_samples < 2 || q_samples > 4096)
    throw InvalidInput("phonon q samples = " + std::to_string(q_samples) +
                       ": allowed 2 to 4096 per axis");
  if (long_wave_directions < 1 || long_wave_directions > 3600)
    throw InvalidInput("phonon long-wave directions = " + std::to_string(long_wave_directions) +
                       ": allowed 1 to 3600");
  if (!(zero_tolerance >= 0.0))
    throw InvalidInput("phonon zero tolerance = " + num(zero_tolerance) + ": must be >= 0");
  if (!(mass > 0.0)) throw InvalidInput("atom mass = " + num(mass) + ": must be > 0");
}

Mat<2> lattice_dynamical_matrix(const CauchyBornTriangular& lattice, const Mat<2>& F,
                                const Vec<2>& q, double mass) {
  Mat<2> D = Mat<2>::Zero();
  for (const LatticeVector& A : lattice.half_lattice) {
    const Vec<2> a = F * A;
    const double r = a.norm();
    if (!(r < lattice.potential.cutoff)) continue;
    const double s = std::sin(0.5 * q.dot(A));
    const double w = 4.0 * s * s; // 2 (1 - cos(q.A)), without cancellation at small q
    const double d1 = lattice.potential.derivative(r) / r;
    const Mat<2> nn = a * a.transpose() / (r * r);
    D += w * (lattice.potential.second_derivative(r) * nn + d1 * (Mat<2>::Identity() - nn));
  }
  return D / mass;
}

Mat<2> reciprocal_cell(const CauchyBornTriangular& lattice) {
  const double a = lattice.spacing;
  Mat<2> cell;
  cell << a, 0.5 * a, 0.0, 0.5 * std::sqrt(3.0) * a;
  return 2.0 * M_PI * cell.inverse().transpose();
}

StateResult<2> phonon_state(const CauchyBornTriangular& lattice, const Mat<2>& F,
                            const PhononOptions& options) {
  options.validate();
  if (!(F.determinant() > 0.0))
    throw InvalidInput("deformation gradient with det F = " + num(F.determinant()) +
                       ": must be positive");
  const Mat<2> B = reciprocal_cell(lattice);
  const double a = lattice.spacing;
  const Vec<2> nearest[3] = {Vec<2>(a, 0.0), Vec<2>(0.5 * a, 0.5 * std::sqrt(3.0) * a),
                             Vec<2>(-0.5 * a, 0.5 * std::sqrt(3.0) * a)};
  const double stiffness =
      shear_modulus(Material(lattice)) * lattice.reference_volume() / (options.mass * a * a);
  StateResult<2> res;
  res.min_normalised = std::numeric_limits<double>::infinity();
  res.min_omega2 = std::numeric_limits<double>::infinity();
  auto visit = [&](const Vec<2>& q) {
    double s = 0.0;
    for (const Vec<2>& A : nearest) {
      const double t = std::sin(0.5 * q.dot(A));
      s += 4.0 * t * t;
    }
    s *= stiffness;
    const Eigen::SelfAdjointEigenSolver<Mat<2>> eig(
        lattice_dynamical_matrix(lattice, F, q, options.mass));
    const double lam = eig.eigenvalues()(0);
    res.max_omega = std::max(res.max_omega, std::sqrt(std::max(eig.eigenvalues()(1), 0.0)));
    res.min_omega2 = std::min(res.min_omega2, lam);
    if (lam / s < res.min_normalised) {
      res.min_normalised = lam / s;
      res.k_critical = q;
      res.polarisation = eig.eigenvectors().col(0).cast<std::complex<double>>();
    }
  };
  const int n = options.q_samples;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      if (i || j) visit(B * Vec<2>(double(i) / n, double(j) / n));
  // the long-wave end: sampled directions, then golden-section refinement of the best one
  const double small = 1e-3 * B.col(0).norm();
  auto long_wave = [&](double t) {
    const Vec<2> q = small * Vec<2>(std::cos(t), std::sin(t));
    double s = 0.0;
    for (const Vec<2>& A : nearest) {
      const double u = std::sin(0.5 * q.dot(A));
      s += 4.0 * u * u;
    }
    const Eigen::SelfAdjointEigenSolver<Mat<2>> eig(
        lattice_dynamical_matrix(lattice, F, q, options.mass), Eigen::EigenvaluesOnly);
    return eig.eigenvalues()(0) / (s * stiffness);
  };
  const int nd = options.long_wave_directions;
  int best = 0;
  double best_value = std::numeric_limits<double>::infinity();
  for (int d = 0; d < nd; ++d) {
    const double v = long_wave(M_PI * d / nd);
    if (v < best_value) best_value = v, best = d;
  }
  double lo = M_PI * (best - 1) / nd, hi = M_PI * (best + 1) / nd;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = long_wave(x1), f2 = long_wave(x2);
  while (hi - lo > 1e-8) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1, x1 = hi - g * (hi - lo), f1 = long_wave(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2, x2 = lo + g * (hi - lo), f2 = long_wave(x2);
    }
  }
  visit(small * Vec<2>(std::cos(0.5 * (lo + hi)), std::sin(0.5 * (lo + hi))));
  if (res.min_normalised < -options.zero_tolerance) {
    res.verdict = Verdict::unstable;
    res.growth_rate = std::sqrt(-res.min_omega2);
  } else if (res.min_normalised < options.zero_tolerance) {
    res.verdict = Verdict::neutral;
  }
  return res;
}

} // namespace mfstab
