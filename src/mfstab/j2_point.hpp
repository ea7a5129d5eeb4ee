// A J2 material at a given plastic state, with its history frozen: the material the stability
// analysis linearises, P(F) = j2_update(m, F, committed, branch).P (the solver's own return,
// j2_plasticity.hpp), so that its tangent dP/dF, by forward AD, is the algorithmic consistent
// tangent of the solver's return map at that state.
//
// A state is F with the committed history h_n = (C^p^-1, eps_p), as the solver holds it when it
// evaluates the force at F. Two linearisations (j2_point_pair):
//   plastic loading    branch loading at h_n when the trial f = q_tr - sigma_y(eps_p) >= -tol
//                      sigma_y (on or beyond the yield surface; tol = yield_tolerance), else the
//                      elastic one (the state is inside: no plastic loading);
//   elastic unloading  branch elastic at the returned history h_n+1 (Hencky at the same b^e).
// Both give the same stress P at F. The material's own stability is the acoustic tensor of each
// tangent (the localisation criterion for the loading one).
//   J2PointPair p = j2_point_pair(copper, F, history);   // p.loading, p.unloading: Materials
#pragma once

#include "mfstab/j2_plasticity.hpp"

#include <string>

namespace mfstab {

struct J2Point {
  J2Plasticity plasticity;
  J2State committed; // h_n, frozen
  J2Branch branch = J2Branch::solver;
  /// Elastic energy of the returned state at F (J/m^3).
  double energy(const Mat3& F) const;
  template <class S>
  Mat<3, S> first_piola(const Mat<3, S>& F) const {
    return j2_update<S>(plasticity, F, committed, branch).P;
  }
  /// dP/dF by forward AD of first_piola (row i*3+J, column k*3+L; only i, J, k, L < plane_dim).
  Tensor4<3> tangent(const Mat3& F, int plane_dim) const;
  double shear_modulus() const { return plasticity.shear_modulus(); }
  double lame_lambda() const { return plasticity.lame_lambda(); }
};

/// |f| / sigma_y below which a trial state counts as on the yield surface.
constexpr double yield_tolerance = 1e-8;

struct J2PointPair {
  J2Point loading, unloading;
  J2Update update;           // the solver's update at F from h_n
  double yield_function = 0; // f / sigma_y(eps_p,n) of the trial state
  /// inside (f < -tol), on the yield surface (|f| <= tol) or plastic (f > tol: dgamma > 0).
  std::string position() const;
};
J2PointPair j2_point_pair(const J2Plasticity& m, const Mat3& F, const J2State& committed);

/// |det C^p - 1| allowed in a given history (plastic flow is isochoric).
constexpr double plastic_volume_tolerance = 1e-6;

/// Checks a history given by C^p^-1: symmetric, positive definite, det = 1 (within
/// plastic_volume_tolerance), eps_p >= 0 and finite; F with det F > 0. InvalidInput naming the
/// value and what is allowed.
void require_j2_history(const Mat3& F, const J2State& h);
/// The history from the elastic left Cauchy-Green tensor b^e instead: C^p^-1 = F^-1 b^e F^-T;
/// b^e symmetric positive definite with det b^e = (det F)^2 (within the same tolerance).
J2State j2_history_from_elastic(const Mat3& F, const Mat3& be, double eps_p);

} // namespace mfstab
