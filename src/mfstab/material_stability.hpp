// Material (PDE) stability: the acoustic tensor and loss of strong ellipticity (paper section 2.3).
//
// Plane waves exp(i(kappa N.X - omega t)) in the continuum give
//   rho0 omega^2 g = kappa^2 Q(N) g   with   Q_ik(N) = A_iJkL N_J N_L,   A = dP/dF.
// The material is stable at F iff Q(N) is positive definite for every unit N. For a dim-dimensional
// analysis (plane strain for dim = 2: F = diag(lambda1, lambda2, 1), in-plane displacements), i, k,
// J, L and N are restricted to the first dim directions.
#pragma once

#include "mfstab/material.hpp"

namespace mfstab {

/// Q_ik(N) = A_iJkL N_J N_L (Pa), dim x dim, from the tangent A (3D, row i*3+J) (section 2.3).
template <int dim>
Mat<dim> acoustic_tensor(const Tensor4<3>& A, const Vec<dim>& N);

template <int dim>
struct AcousticMinimum {
  double min_eigenvalue; // min over N of the least eigenvalue of Q(N), Pa
  Vec<dim> direction;    // the minimising N
  Vec<dim> polarisation; // its eigenvector g
};

/// Least eigenvalue of Q over all in-plane directions: sampling of `samples` angles over [0, pi)
/// and golden-section refinement of the best bracket to 1e-8 rad. In 1D there is one direction.
template <int dim>
AcousticMinimum<dim> minimum_acoustic_eigenvalue(const Tensor4<3>& A, int samples = 36);

} // namespace mfstab
