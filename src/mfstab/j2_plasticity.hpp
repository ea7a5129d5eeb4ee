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

#include "mfstab/principal_log.hpp"
#include "mfstab/types.hpp"

#include <cmath>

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

/// Which branch of the return a stress update takes.
///   solver   the solver's rule: plastic iff f = q_tr - sigma_y(eps_p) > 0, else elastic;
///   loading  the plastic formula also for f <= 0 (dgamma = f / (3 G + H)): at f = 0 its
///            derivative is the return's one-sided (plastic loading) derivative;
///   elastic  elastic whatever f (tau = Hencky at b^e_tr): the elastic-unloading derivative.
enum class J2Branch { solver, loading, elastic };

/// The radial return in log-strain space: from the trial logarithmic strain and eps_p,n.
template <class S>
struct J2ReturnOf {
  Mat<3, S> tau;            // Kirchhoff stress (Pa)
  Mat<3, S> elastic_strain; // eps^e after the return
  S dgamma = S(0.0);        // plastic increment
};
using J2Return = J2ReturnOf<double>;
/// For doubles or forward-mode AD scalars (the branch is chosen on the value).
template <class S>
J2ReturnOf<S> j2_return(const J2Plasticity& m, const Mat<3, S>& trial_strain, double eps_p,
                        J2Branch branch);
J2Return j2_return(const J2Plasticity& m, const Mat3& trial_strain, double eps_p);
/// Consistent tangent d tau_ij / d eps_tr,kl of j2_return (row i*3+j, column k*3+l), Pa.
Tensor4<3> j2_return_tangent(const J2Plasticity& m, const Mat3& trial_strain, double eps_p);

template <class S>
struct J2UpdateOf {
  Mat<3, S> P;   // first Piola-Kirchhoff stress (Pa)
  Mat<3, S> tau; // Kirchhoff stress (Pa)
  J2State state; // the updated history (values)
  double dgamma = 0.0;
};
using J2Update = J2UpdateOf<double>;
/// One stress update at F from the committed state (see the header). Throws
/// DegenerateDiscretisation for det F <= 0 or a trial b^e that is not positive definite.
J2Update j2_update(const J2Plasticity& m, const Mat3& F, const J2State& committed);
/// The same for any scalar (doubles, or forward-mode AD for the consistent tangent dP/dF with the
/// committed history frozen: the log's derivative by principal_log.hpp), on the given branch.
template <class S>
J2UpdateOf<S> j2_update(const J2Plasticity& m, const Mat<3, S>& F, const J2State& committed,
                        J2Branch branch);

/// von Mises stress sqrt(3/2 dev s : dev s) of a stress tensor (Pa).
double von_mises(const Mat3& stress);
/// Elastic energy psi^e of a state (J/m^3 of reference volume): from b^e = F C^p^-1 F^T.
double j2_elastic_energy(const J2Plasticity& m, const Mat3& F, const J2State& s);
/// Plastic work w^p = sigma_y eps_p + H/2 eps_p^2 (J/m^3).
double j2_plastic_work(const J2Plasticity& m, double eps_p);

// ---- implementation (in the header: the analysis instantiates it with AD scalars) ----

namespace j2_detail {
template <class S>
Mat<3, S> deviator(const Mat<3, S>& a) {
  return a - (a.trace() / 3.0) * Mat<3, S>::Identity();
}
} // namespace j2_detail

template <class S>
J2ReturnOf<S> j2_return(const J2Plasticity& m, const Mat<3, S>& trial_strain, double eps_p,
                        J2Branch branch) {
  using std::sqrt;
  const double G = m.shear_modulus(), K = m.bulk_modulus(), H = m.hardening_modulus;
  const Mat<3, S> e = j2_detail::deviator(trial_strain);
  const S tr = trial_strain.trace();
  const Mat<3, S> s_tr = (2.0 * G) * e;
  const S q_tr = sqrt(1.5 * s_tr.cwiseProduct(s_tr).sum());
  const S f = q_tr - m.flow_stress(eps_p);
  J2ReturnOf<S> r;
  const bool plastic =
      branch == J2Branch::loading || (branch == J2Branch::solver && value_of(f) > 0.0);
  if (!plastic) { // elastic: tau = K tr(eps) I + 2 G dev(eps)
    r.tau = (K * tr) * Mat<3, S>::Identity() + s_tr;
    r.elastic_strain = trial_strain;
    return r;
  }
  // radial return, exact in one step for linear hardening: q = q_tr - 3 G dgamma = sigma_y(eps_p)
  r.dgamma = f / (3.0 * G + H);
  const S theta = 1.0 - 3.0 * G * r.dgamma / q_tr;
  r.tau = (K * tr) * Mat<3, S>::Identity() + theta * s_tr;
  r.elastic_strain = trial_strain - (1.5 * r.dgamma / q_tr) * s_tr; // flow along n = 3/2 s / q
  return r;
}

template <class S>
J2UpdateOf<S> j2_update(const J2Plasticity& m, const Mat<3, S>& F, const J2State& committed,
                        J2Branch branch) {
  const double J = value_of(F.determinant());
  if (!(J > 0.0))
    throw DegenerateDiscretisation("J2 stress update at det F = " + num(J) + ": must be > 0");
  const Mat<3, S> Finv = F.inverse();
  const Mat3& Cpinv_n = committed.plastic_metric_inverse;
  Mat<3, S> be_tr = F * Cpinv_n.cast<S>() * F.transpose();
  be_tr = 0.5 * (be_tr + be_tr.transpose());
  // principal frame of the trial b^e's value (principal_frame: near a double root the
  // eigenvalues as Rayleigh quotients). tau and b^e are isotropic functions of be_tr: where
  // eigenvalues nearly coincide the choice of eigenvectors within their plane does not reach them.
  const PrincipalFrame pf = principal_frame(value_matrix(be_tr));
  if (!(pf.lambda.minCoeff() > 0.0))
    throw DegenerateDiscretisation("J2 stress update: trial b^e not positive definite");
  const Mat<3, S> V = pf.V.cast<S>();
  // trial logarithmic strain in that frame, eps_A = 1/2 ln lambda_A^2; the return is coaxial
  const Mat<3, S> eps_hat = principal_half_log<S>(V.transpose() * be_tr * V, pf.lambda);
  const J2ReturnOf<S> r = j2_return<S>(m, eps_hat, committed.eps_p, branch);
  J2UpdateOf<S> u;
  u.tau = V * r.tau * V.transpose();
  u.P = u.tau * Finv.transpose();
  // the updated history (values): b^e = exp(2 eps^e), C^p^-1 = F^-1 b^e F^-T
  const Mat3 be = pf.V * principal_exp2(value_matrix(r.elastic_strain)) * pf.V.transpose();
  const Mat3 Finv_v = value_matrix(Finv);
  const Mat3 Cpinv = Finv_v * be * Finv_v.transpose();
  u.state.plastic_metric_inverse = 0.5 * (Cpinv + Cpinv.transpose());
  u.dgamma = value_of(r.dgamma);
  u.state.eps_p = committed.eps_p + u.dgamma;
  return u;
}

} // namespace mfstab
