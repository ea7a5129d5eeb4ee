// J2 (von Mises) plasticity with linear isotropic hardening at finite strain: the hyperelastic-
// plastic model with a multiplicative split F = F^e F^p, logarithmic (Hencky) elastic strain and
// the exponential-map radial return of
//   J.C. Simo, "Algorithms for static and dynamic multiplicative plasticity that preserve the
//   classical return mapping schemes of the infinitesimal theory", CMAME 99 (1992) 61-112;
//   A.L. Eterovic, K.J. Bathe, "A hyperelasticity-based large strain elasto-plastic constitutive
//   formulation with combined isotropic-kinematic hardening using the logarithmic stress and
//   strain measures", IJNME 30 (1990) 1099-1114.
// The paper (section 4.1) names "von Mises J2 flow theory with linear isotropic hardening" without
// the finite-strain form; this one is exactly objective (it sees F only through b^e = F C^p-1 F^T)
// and has an exact stored energy, so the energy balance kinetic -> elastic + plastic work closes.
//
// Per quadrature point the history is (C^p)^-1 = (F^p^T F^p)^-1 (symmetric, dimensionless) and
// the equivalent plastic strain eps_p. One update, from the committed history (n) to F_{n+1}:
//   b^e_tr = F C^p_n^-1 F^T = sum_A lambda_A^2 n_A (x) n_A,    eps_tr = 1/2 ln b^e_tr
//   tau_tr = K tr(eps_tr) I + 2 G dev(eps_tr)                  (Hencky, Kirchhoff stress, Pa)
//   q_tr = sqrt(3/2 dev tau_tr : dev tau_tr),  f = q_tr - (sigma_y + H eps_p,n)
//   f > 0:  dgamma = f / (3 G + H),  dev tau = (1 - 3 G dgamma / q_tr) dev tau_tr,
//           eps^e = eps_tr - 3/2 dgamma dev tau_tr / q_tr,  eps_p = eps_p,n + dgamma
//   b^e = exp(2 eps^e),  C^p^-1 = F^-1 b^e F^-T,  P = tau F^-T,  sigma = tau / J.
// Energies per reference volume (J/m^3): elastic psi^e = K/2 (tr eps^e)^2 + G dev eps^e : dev eps^e,
// plastic work w^p = sigma_y eps_p + H/2 eps_p^2 (the integral of the flow stress).
// The return in log-strain space (j2_return) is the small-strain radial return; its consistent
// tangent d tau / d eps_tr (Simo & Taylor 1985) is j2_return_tangent.
//
// Example:
//   J2Plasticity cu{117e9, 0.35, 400e6, 100e6};
//   J2State s;                                 // virgin: C^p^-1 = I, eps_p = 0
//   J2Update u = j2_update(cu, F, s);          // u.P, u.state, u.tau
#pragma once

#include "mfstab/types.hpp"

namespace mfstab {

struct J2Plasticity {
  double youngs_modulus = 117e9;    // E, Pa
  double poisson_ratio = 0.35;      // nu
  double yield_stress = 400e6;      // sigma_y, Pa
  double hardening_modulus = 100e6; // H = d sigma_y / d eps_p, Pa
  /// Throws InvalidInput naming the value: E > 0, -1 < nu < 0.5, sigma_y > 0, H >= 0.
  void validate() const;
  double shear_modulus() const { return youngs_modulus / (2.0 * (1.0 + poisson_ratio)); }
  double bulk_modulus() const { return youngs_modulus / (3.0 * (1.0 - 2.0 * poisson_ratio)); }
  double lame_lambda() const { return bulk_modulus() - 2.0 / 3.0 * shear_modulus(); }
  /// Flow stress sigma_y + H eps_p (Pa).
  double flow_stress(double eps_p) const { return yield_stress + hardening_modulus * eps_p; }
};

/// The history of one point: C^p^-1 and eps_p.
struct J2State {
  Mat3 plastic_metric_inverse = Mat3::Identity(); // C^p^-1
  double eps_p = 0.0;
  /// 7 numbers: C^p^-1 (xx, yy, zz, xy, yz, zx) and eps_p.
  static constexpr int size = 7;
  void store(double* h) const;
  static J2State load(const double* h);
};

/// The radial return in log-strain space: from the trial logarithmic strain and eps_p,n.
struct J2Return {
  Mat3 tau;            // Kirchhoff stress (Pa)
  Mat3 elastic_strain; // eps^e after the return
  double dgamma = 0.0; // plastic increment
};
J2Return j2_return(const J2Plasticity& m, const Mat3& trial_strain, double eps_p);
/// Consistent tangent d tau_ij / d eps_tr,kl of j2_return (row i*3+j, column k*3+l), Pa.
Tensor4<3> j2_return_tangent(const J2Plasticity& m, const Mat3& trial_strain, double eps_p);

struct J2Update {
  Mat3 P;   // first Piola-Kirchhoff stress (Pa)
  Mat3 tau; // Kirchhoff stress (Pa)
  J2State state;
  double dgamma = 0.0;
};
/// One stress update at F from the committed state (see the header). Throws
/// DegenerateDiscretisation for det F <= 0.
J2Update j2_update(const J2Plasticity& m, const Mat3& F, const J2State& committed);

/// von Mises stress sqrt(3/2 dev s : dev s) of a stress tensor (Pa).
double von_mises(const Mat3& stress);
/// Elastic energy psi^e of a state (J/m^3 of reference volume): from b^e = F C^p^-1 F^T.
double j2_elastic_energy(const J2Plasticity& m, const Mat3& F, const J2State& s);
/// Plastic work w^p = sigma_y eps_p + H/2 eps_p^2 (J/m^3).
double j2_plastic_work(const J2Plasticity& m, double eps_p);

} // namespace mfstab
