// The Hencky (logarithmic-strain) hyperelastic material: the elastic law of the J2 model
// (j2_plasticity.hpp) without plastic flow, as a material of its own.
//   eps = 1/2 ln b,  b = F F^T,  tau = lambda tr(eps) I + 2 mu eps  (Kirchhoff stress, Pa),
//   psi = lambda/2 (tr eps)^2 + mu eps : eps  (J/m^3),  P = tau F^-T.
// first_piola is generic in the scalar (the log's derivative by principal_log.hpp); tangent() is
// the independent principal-axis closed form of an isotropic material's elasticity (Ogden,
// Non-linear Elastic Deformations, 1984, ch. 6): with stretches l_a, Kirchhoff principal stresses
// tau_a, right and left principal directions N_a, n_a = F N_a / l_a,
//   A_aabb = (lambda + 2 mu delta_ab) / (l_a l_b) - delta_ab tau_a / l_a^2,
//   A_abab = (tau_a - tau_b) / (l_a^2 - l_b^2) = 2 mu g(l_a^2, l_b^2),
//   A_abba = (2 mu g(l_a^2, l_b^2) l_b^2 - tau_b) / (l_a l_b)       (a != b),
// g the divided difference of 1/2 ln (finite at l_a = l_b), A_iJkL = sum A_abcd n_ai N_bJ n_ck N_dL.
//   Material m = Hencky{mu, lambda};
#pragma once

#include "mfstab/principal_log.hpp"
#include "mfstab/types.hpp"

namespace mfstab {

struct Hencky {
  double mu = 1.0e6;     // Pa
  double lambda = 1.0e6; // Pa
  double energy(const Mat3& F) const;
  template <class S>
  Mat<3, S> first_piola(const Mat<3, S>& F) const;
  Tensor4<3> tangent(const Mat3& F, int plane_dim) const;
  double shear_modulus() const { return mu; }
  double lame_lambda() const { return lambda; }
};

template <class S>
Mat<3, S> Hencky::first_piola(const Mat<3, S>& F) const {
  Mat<3, S> b = F * F.transpose();
  b = 0.5 * (b + b.transpose());
  const PrincipalFrame pf = principal_frame(value_matrix(b));
  if (!(pf.lambda.minCoeff() > 0.0))
    throw DegenerateDiscretisation("Hencky stress at a b = F F^T that is not positive definite");
  const Mat<3, S> V = pf.V.cast<S>();
  const Mat<3, S> eps = principal_half_log<S>(V.transpose() * b * V, pf.lambda);
  const Mat<3, S> tau_hat = (lambda * eps.trace()) * Mat<3, S>::Identity() + (2.0 * mu) * eps;
  const Mat<3, S> Finv = F.inverse();
  return V * tau_hat * V.transpose() * Finv.transpose();
}

} // namespace mfstab
