// The positive part of a symmetric 3 x 3 tensor, sigma+ = sum_k max(s_k, 0) n_k n_k^T (s_k, n_k its
// eigenpairs): the spectral function of Monaghan's artificial stress (R = -eps sigma+ / rho^2,
// PySPH's MonaghanArtificialStress: full 3 x 3 eigen-decomposition of S - p I).
//
// Written so that one routine serves the solver (double) and forward-mode automatic differentiation
// (a first-order AD scalar): the eigen-decomposition sigma0 = N diag(s) N^T is taken of the plain
// values, and with B = N^T sigma N (carrying the derivatives)
//   sigma+ = N T N^T,   T_ii = f(s_i) + f1_ii (B_ii - s_i),   T_ij = f1_ij B_ij (i != j),
// f(s) = max(s, 0) and f1 its divided differences (Daleckii-Krein):
//   f1_ij = 1 if s_i, s_j > 0;  0 if s_i, s_j <= 0;  (f(s_i) - f(s_j)) / (s_i - s_j) otherwise.
// Its value is sigma+ (B - diag s vanishes to round-off) and its first derivative is the exact
// derivative of the spectral function, d sigma+ = N (f1 o (N^T d sigma N)) N^T, for any
// multiplicity of the eigenvalues. Precondition: first derivatives only (not for nested AD). At a
// principal stress exactly 0, where f has a kink, the derivative taken is the compressive side's
// (f' = 0): the artificial stress is then not smooth and no linearisation is exact.
#pragma once

#include "mfstab/types.hpp"

#include <Eigen/Eigenvalues>

namespace mfstab {

template <class S>
Mat<3, S> positive_part(const Mat<3, S>& sigma) {
  Mat3 plain;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      plain(i, j) = value_of(sigma(i, j));
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(plain);
  const Mat3& N = eig.eigenvectors();
  const Vec3& s = eig.eigenvalues();
  auto f = [](double x) { return x > 0.0 ? x : 0.0; };
  const Mat<3, S> B = N.transpose().template cast<S>() * sigma * N.template cast<S>();
  Mat<3, S> T;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double f1;
      if (s(i) > 0.0 && s(j) > 0.0)
        f1 = 1.0;
      else if (!(s(i) > 0.0) && !(s(j) > 0.0))
        f1 = 0.0;
      else
        f1 = (f(s(i)) - f(s(j))) / (s(i) - s(j));
      T(i, j) = i == j ? S(f(s(i)) + f1 * (B(i, i) - s(i))) : S(f1 * B(i, j));
    }
  return N.template cast<S>() * T * N.transpose().template cast<S>();
}

} // namespace mfstab
