// The logarithm of a symmetric positive definite 3 x 3 matrix in its principal frame, for doubles
// and for forward-mode AD (Eigen's AutoDiffScalar), so that the Hencky materials (hencky.hpp) and
// the J2 return (j2_plasticity.hpp) differentiate exactly, also at repeated eigenvalues.
//
// The frame (V, lambda_A) is that of the matrix's value (computeDirect, eigenvalues as Rayleigh
// quotients: see j2_update). In it B^ = V^T B V is diagonal in value; its half-logarithm
//   L^ = 1/2 ln B^,  value 1/2 ln lambda_A on the diagonal,
// has the first-order part given by the Daleckii-Krein formula (the exact derivative of an
// isotropic matrix function; eigenvectors themselves are not differentiable at double roots):
//   dL^_AB = g_AB dB^_AB,  g_AB = 1/2 (ln lambda_A - ln lambda_B) / (lambda_A - lambda_B),
//   g_AA = 1 / (2 lambda_A)   (the divided difference of 1/2 ln, evaluated by log1p).
// ln B = V (2 L^) V^T. The same first-order part applied to the off-diagonal values of B^ (the
// computed eigenvectors' error) makes the value exact to second order in that error.
#pragma once

#include "mfstab/types.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace mfstab {

/// The principal frame of a symmetric matrix's value: B = V diag(lambda) V^T.
struct PrincipalFrame {
  Mat3 V;
  Vec3 lambda;
};

/// V from computeDirect, made orthonormal; lambda_A = v_A . B v_A (Rayleigh quotients: their error
/// is quadratic in that of the eigenvectors, so near-double roots keep their digits).
inline PrincipalFrame principal_frame(const Mat3& B) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig;
  eig.computeDirect(B);
  Mat3 V = eig.eigenvectors();
  // near a double root computeDirect's vectors of the pair are orthogonal only to ~1e-11; made
  // orthonormal from the isolated one (Gram-Schmidt, then the cross product), the rest of their
  // error is the off-diagonal of V^T B V, which principal_half_log takes to first order
  const Vec3& l = eig.eigenvalues();
  const int first = l(1) - l(0) > l(2) - l(1) ? 0 : 2, last = 2 - first;
  V.col(first).normalize();
  V.col(1) = (V.col(1) - V.col(first).dot(V.col(1)) * V.col(first)).normalized();
  V.col(last) = V.col(first).cross(V.col(1));
  PrincipalFrame p{V, Vec3::Zero()};
  p.lambda = (V.transpose() * B * V).diagonal();
  return p;
}

/// The divided difference of 1/2 ln x between a and b (1/(2a) at a = b), a, b > 0:
///   g = (1/(2b)) ln(1 + y) / y,  y = (a - b) / b,
/// by the series ln(1 + y)/y = sum_k=0..8 (-y)^k / (k + 1) for |y| < 1e-2 (truncation below
/// |y|^9/10 = 1e-19 relative: exact to round-off without a log1p call; the elastic stretches of
/// metals are that close), by log1p otherwise.
inline double half_log_divided_difference(double a, double b) {
  if (a == b) return 0.5 / b;
  const double y = (a - b) / b;
  if (std::abs(y) < 1e-2) {
    double series = 1.0 / 9.0;
    for (int k = 8; k >= 1; --k)
      series = 1.0 / k - y * series; // Horner: 1 - y/2 + y^2/3 - ... + y^8/9
    return (0.5 / b) * series;
  }
  return 0.5 * std::log1p(y) / (a - b);
}

/// L^ = 1/2 ln B^ for B^ = V^T B V, to first order about diag(lambda) (see the header):
/// L^_AB = delta_AB 1/2 ln lambda_A + g_AB (B^_AB - delta_AB lambda_A). Exact in value up to the
/// square of the eigenvectors' error (the first-order part corrects it), exact in derivative.
/// g_AB = g_BA is evaluated once per pair, in the order (larger, smaller) of the eigenvalues.
template <class S>
Mat<3, S> principal_half_log(const Mat<3, S>& B_hat, const Vec3& lambda) {
  Mat<3, S> L;
  for (int a = 0; a < 3; ++a) {
    L(a, a) = S(0.5 * std::log(lambda(a))) + (0.5 / lambda(a)) * (B_hat(a, a) - lambda(a));
    for (int b = a + 1; b < 3; ++b) {
      const double g = half_log_divided_difference(std::max(lambda(a), lambda(b)),
                                                   std::min(lambda(a), lambda(b)));
      L(a, b) = g * B_hat(a, b);
      L(b, a) = g * B_hat(b, a);
    }
  }
  return L;
}

/// sinh(x) / x, by its series 1 + x^2/3! + x^4/5! + x^6/7! + x^8/9! for |x| < 0.1 (truncation
/// below x^10/11! < 3e-18: exact to round-off), else by sinh.
inline double sinh_over_x(double x) {
  const double x2 = x * x;
  if (std::abs(x) < 0.1)
    return 1.0 + x2 / 6.0 * (1.0 + x2 / 20.0 * (1.0 + x2 / 42.0 * (1.0 + x2 / 72.0)));
  return std::sinh(x) / x;
}

/// The inverse for values: exp(2 E^) to first order about diag(E^_AA), the off-diagonal part by
/// the divided difference of exp(2 x), 2 exp(e_A + e_B) sinh(e_A - e_B) / (e_A - e_B), with
/// exp(e_A + e_B) = sqrt(exp(2 e_A)) sqrt(exp(2 e_B)) (roundings, not three more exp calls) and
/// the factor evaluated once per pair (it is symmetric in A, B).
inline Mat3 principal_exp2(const Mat3& E_hat) {
  Mat3 B;
  Vec3 root;
  for (int a = 0; a < 3; ++a) {
    B(a, a) = std::exp(2.0 * E_hat(a, a));
    root(a) = std::sqrt(B(a, a));
  }
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      const double factor = 2.0 * root(a) * root(b) * sinh_over_x(E_hat(a, a) - E_hat(b, b));
      B(a, b) = factor * E_hat(a, b);
      B(b, a) = factor * E_hat(b, a);
    }
  return B;
}

/// The value part of a matrix of scalars.
template <class S>
Mat3 value_matrix(const Mat<3, S>& M) {
  Mat3 v;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      v(i, j) = value_of(M(i, j));
  return v;
}

} // namespace mfstab
