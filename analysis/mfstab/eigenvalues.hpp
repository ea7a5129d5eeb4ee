// Eigenvalues of the small dispersion matrices.
//
// General path: LAPACK (zheev for Hermitian matrices, zgeev otherwise), for any size.
// Fast path for 1 x 1 and 2 x 2: closed forms, tested equal to LAPACK (3 x 3: Eigen's
// self-adjoint and complex eigensolvers, also tested):
//   Hermitian [[a, b], [conj b, d]]:  mu = (a + d)/2 -+ sqrt(((a - d)/2)^2 + |b|^2)
//   general:                          mu = tr/2 -+ sqrt(tr^2/4 - det)
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Dense>

namespace mfstab {

using ComplexDynMat = Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic>;

/// Eigenvalues by LAPACK. `hermitian` selects zheev (real eigenvalues, ascending) over zgeev.
/// With `eigenvectors`, column j of *vectors belongs to eigenvalue j.
std::vector<std::complex<double>> lapack_eigenvalues(const ComplexDynMat& D, bool hermitian,
                                                     ComplexDynMat* vectors = nullptr);

/// Eigenvalues of a 1 x 1, 2 x 2 (closed forms) or 3 x 3 matrix, ascending real parts.
template <int n>
std::array<std::complex<double>, n>
small_eigenvalues(const Eigen::Matrix<std::complex<double>, n, n>& D, bool hermitian);

/// Eigenvector of a 1 x 1, 2 x 2 or 3 x 3 matrix for the eigenvalue mu (normalised).
template <int n>
Eigen::Matrix<std::complex<double>, n, 1>
small_eigenvector(const Eigen::Matrix<std::complex<double>, n, n>& D, std::complex<double> mu);

} // namespace mfstab
