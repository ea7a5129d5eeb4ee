// Eigenvalues nearest a shift of a large sparse operator, by ARPACK in shift-invert mode.
//
// For A x = lambda x, ARPACK (implicitly restarted Lanczos, dsaupd/dseupd, for symmetric A;
// Arnoldi, dnaupd/dneupd, otherwise) iterates with OP = (A - sigma I)^-1, whose largest eigenvalues
// nu = 1 / (lambda - sigma) belong to the lambda nearest sigma. The caller supplies OP's product.
// The ARPACK entry points are declared here directly (not through arpack.hpp, whose <complex.h>
// defines a macro I that breaks other headers).
#pragma once

#include <Eigen/Dense>

#include <complex>
#include <functional>
#include <string>
#include <vector>

namespace mfstab {

struct ArpackResult {
  std::vector<std::complex<double>> lambda; // eigenvalues of A, nearest sigma first
  Eigen::MatrixXcd vectors;                 // columns: eigenvectors (normalised)
  int iterations = 0;
  int converged = 0;
};

/// y = OP x for vectors of length n.
using LinearOperator = std::function<void(const double* x, double* y)>;

/// `nev` eigenpairs of A nearest sigma; op applies (A - sigma I)^-1. Throws std::runtime_error with
/// ARPACK's info code if it fails.
ArpackResult arpack_shift_invert(int n, int nev, double sigma, const LinearOperator& op,
                                 bool symmetric, double tolerance = 1e-12,
                                 int max_iterations = 3000);

} // namespace mfstab
