#include "mfstab/eigenvalues.hpp"

#include "mfstab/types.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>

#include <lapacke.h>

namespace mfstab {

std::vector<std::complex<double>> lapack_eigenvalues(const ComplexDynMat& D, bool hermitian,
                                                     ComplexDynMat* vectors) {
  const lapack_int n = static_cast<lapack_int>(D.rows());
  if (D.cols() != D.rows()) throw InvalidInput("eigenvalues of a non-square matrix requested");
  ComplexDynMat a = D; // column major
  std::vector<std::complex<double>> mu(n);
  lapack_int info = 0;
  if (hermitian) {
    std::vector<double> w(n);
    info = LAPACKE_zheev(LAPACK_COL_MAJOR, vectors ? 'V' : 'N', 'U', n,
                         reinterpret_cast<lapack_complex_double*>(a.data()), n, w.data());
    for (lapack_int i = 0; i < n; ++i)
      mu[i] = w[i];
    if (vectors) *vectors = a;
  } else {
    ComplexDynMat vr(n, n);
    info = LAPACKE_zgeev(LAPACK_COL_MAJOR, 'N', vectors ? 'V' : 'N', n,
                         reinterpret_cast<lapack_complex_double*>(a.data()), n,
                         reinterpret_cast<lapack_complex_double*>(mu.data()), nullptr, 1,
                         reinterpret_cast<lapack_complex_double*>(vr.data()), n);
    if (vectors) *vectors = vr;
  }
  if (info != 0)
    throw DegenerateDiscretisation("LAPACK eigenvalue solver failed, info = " +
                                   std::to_string(info));
  return mu;
}

template <int n>
std::array<std::complex<double>, n>
small_eigenvalues(const Eigen::Matrix<std::complex<double>, n, n>& D, bool hermitian) {
  static_assert(n >= 1 && n <= 3, "small matrices: 1 x 1, 2 x 2, 3 x 3");
  if constexpr (n == 3) {
    // Eigen's solvers (tested equal to LAPACK): Hermitian ascending, general by ascending real part
    std::array<std::complex<double>, 3> mu;
    if (hermitian) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3cd> es(D, Eigen::EigenvaluesOnly);
      for (int a = 0; a < 3; ++a)
        mu[a] = es.eigenvalues()(a);
    } else {
      const Eigen::ComplexEigenSolver<Eigen::Matrix3cd> es(D, false);
      for (int a = 0; a < 3; ++a)
        mu[a] = es.eigenvalues()(a);
      std::sort(mu.begin(), mu.end(), [](auto x, auto y) { return x.real() < y.real(); });
    }
    return mu;
  } else if constexpr (n == 1) {
    return {hermitian ? std::complex<double>(D(0, 0).real(), 0.0) : D(0, 0)};
  } else {
    if (hermitian) {
      const double a = D(0, 0).real(), d = D(1, 1).real();
      const double m = 0.5 * (a + d), h = 0.5 * (a - d);
      const double r = std::sqrt(h * h + std::norm(D(0, 1)));
      // the smaller root by cancellation-free product formula when m and r nearly cancel
      const double big = m >= 0.0 ? m + r : m - r;
      const double det = a * d - std::norm(D(0, 1));
      const double small = big != 0.0 ? det / big : 0.0;
      const double lo = std::min(big, small), hi = std::max(big, small);
      return {std::complex<double>(lo, 0.0), std::complex<double>(hi, 0.0)};
    }
    const std::complex<double> tr = D(0, 0) + D(1, 1);
    const std::complex<double> det = D(0, 0) * D(1, 1) - D(0, 1) * D(1, 0);
    const std::complex<double> s = std::sqrt(0.25 * tr * tr - det);
    const std::complex<double> half = 0.5 * tr;
    // choose the root of larger magnitude, then the other from the product (avoids cancellation)
    const std::complex<double> big = std::abs(half + s) >= std::abs(half - s) ? half + s : half - s;
    const std::complex<double> small = std::abs(big) > 0.0 ? det / big : std::complex<double>(0.0);
    if (big.real() <= small.real()) return {big, small};
    return {small, big};
  }
}

template <int n>
Eigen::Matrix<std::complex<double>, n, 1>
small_eigenvector(const Eigen::Matrix<std::complex<double>, n, n>& D, std::complex<double> mu) {
  Eigen::Matrix<std::complex<double>, n, 1> v;
  if constexpr (n == 3) {
    // null vector of D - mu I: the right singular vector of the least singular value
    const Eigen::Matrix3cd A = D - mu * Eigen::Matrix3cd::Identity();
    const Eigen::JacobiSVD<Eigen::Matrix3cd> svd(A, Eigen::ComputeFullV);
    v = svd.matrixV().col(2);
  } else if constexpr (n == 1) {
    v(0) = 1.0;
  } else {
    // (D - mu I) v = 0: take the row of larger norm, v orthogonal to it
    const std::complex<double> a = D(0, 0) - mu, b = D(0, 1), c = D(1, 0), d = D(1, 1) - mu;
    if (std::norm(a) + std::norm(b) >= std::norm(c) + std::norm(d))
      v << b, -a;
    else
      v << d, -c;
    if (v.norm() == 0.0) v << 1.0, 0.0;
  }
  return v / v.norm();
}

template std::array<std::complex<double>, 1>
small_eigenvalues<1>(const Eigen::Matrix<std::complex<double>, 1, 1>&, bool);
template std::array<std::complex<double>, 2>
small_eigenvalues<2>(const Eigen::Matrix<std::complex<double>, 2, 2>&, bool);
template std::array<std::complex<double>, 3>
small_eigenvalues<3>(const Eigen::Matrix<std::complex<double>, 3, 3>&, bool);
template Eigen::Matrix<std::complex<double>, 3, 1>
small_eigenvector<3>(const Eigen::Matrix<std::complex<double>, 3, 3>&, std::complex<double>);
template Eigen::Matrix<std::complex<double>, 1, 1>
small_eigenvector<1>(const Eigen::Matrix<std::complex<double>, 1, 1>&, std::complex<double>);
template Eigen::Matrix<std::complex<double>, 2, 1>
small_eigenvector<2>(const Eigen::Matrix<std::complex<double>, 2, 2>&, std::complex<double>);

} // namespace mfstab
