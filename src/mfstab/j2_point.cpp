#include "mfstab/j2_point.hpp"

#include <unsupported/Eigen/AutoDiff>

#include <string>

namespace mfstab {

double J2Point::energy(const Mat3& F) const {
  return j2_elastic_energy(plasticity, F,
                           j2_update<double>(plasticity, F, committed, branch).state);
}

Tensor4<3> J2Point::tangent(const Mat3& F, int plane_dim) const {
  if (plane_dim < 1 || plane_dim > 3)
    throw InvalidInput("plane dimension " + std::to_string(plane_dim) + ": allowed 1, 2, 3");
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 9, 1>>;
  Mat<3, AD> Fa;
  for (int k = 0; k < 3; ++k)
    for (int L = 0; L < 3; ++L)
      Fa(k, L) = AD(F(k, L), 9, k * 3 + L);
  const Mat<3, AD> P = first_piola<AD>(Fa);
  Tensor4<3> A = Tensor4<3>::Zero();
  for (int i = 0; i < plane_dim; ++i)
    for (int J = 0; J < plane_dim; ++J)
      for (int k = 0; k < plane_dim; ++k)
        for (int L = 0; L < plane_dim; ++L)
          A(i * 3 + J, k * 3 + L) = P(i, J).derivatives()(k * 3 + L);
  return A;
}

std::string J2PointPair::position() const {
  if (yield_function < -yield_tolerance) return "inside the yield surface";
  if (yield_function <= yield_tolerance) return "on the yield surface";
  return "plastic (dgamma = " + num(update.dgamma) + ")";
}

J2PointPair j2_point_pair(const J2Plasticity& m, const Mat3& F, const J2State& committed) {
  require_j2_history(F, committed);
  J2PointPair p;
  p.update = j2_update(m, F, committed);
  const J2Update elastic = j2_update<double>(m, F, committed, J2Branch::elastic);
  p.yield_function =
      (von_mises(elastic.tau) - m.flow_stress(committed.eps_p)) / m.flow_stress(committed.eps_p);
  const bool can_load = p.yield_function >= -yield_tolerance;
  p.loading = J2Point{m, committed, can_load ? J2Branch::loading : J2Branch::elastic};
  p.unloading = J2Point{m, p.update.state, J2Branch::elastic};
  return p;
}

namespace {
void require_spd(const Mat3& M, const std::string& what) {
  if (!M.allFinite()) throw InvalidInput(what + " has a non-finite entry: must be finite");
  const double asym = (M - M.transpose()).norm();
  if (asym > 1e-9 * M.norm())
    throw InvalidInput(what + " is not symmetric (|M - M^T| = " + num(asym) +
                       "): must be symmetric positive definite");
  const Vec3 ev = Eigen::SelfAdjointEigenSolver<Mat3>(M, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(ev.minCoeff() > 0.0))
    throw InvalidInput(what + " has eigenvalue " + num(ev.minCoeff()) +
                       ": must be symmetric positive definite");
}
} // namespace

void require_j2_history(const Mat3& F, const J2State& h) {
  if (!(F.allFinite()) || !(F.determinant() > 0.0))
    throw InvalidInput("F with det F = " + num(F.determinant()) + ": must be > 0");
  if (!(h.eps_p >= 0.0) || !std::isfinite(h.eps_p))
    throw InvalidInput("plastic strain eps_p = " + num(h.eps_p) + ": must be >= 0 and finite");
  require_spd(h.plastic_metric_inverse, "C^p^-1");
  const double det = h.plastic_metric_inverse.determinant();
  if (!(std::abs(det - 1.0) <= plastic_volume_tolerance))
    throw InvalidInput("det C^p^-1 = " + fmt(det) + ": plastic flow is isochoric, allowed 1 +- " +
                       num(plastic_volume_tolerance));
}

J2State j2_history_from_elastic(const Mat3& F, const Mat3& be, double eps_p) {
  if (!(F.allFinite()) || !(F.determinant() > 0.0))
    throw InvalidInput("F with det F = " + num(F.determinant()) + ": must be > 0");
  require_spd(be, "b^e");
  const double J2 = F.determinant() * F.determinant(), det = be.determinant();
  if (!(std::abs(det / J2 - 1.0) <= plastic_volume_tolerance))
    throw InvalidInput("det b^e = " + fmt(det) +
                       " does not match F: allowed (det F)^2 = " + fmt(J2) + " within a relative " +
                       num(plastic_volume_tolerance) + " (plastic flow is isochoric)");
  const Mat3 Finv = F.inverse();
  J2State h;
  h.plastic_metric_inverse = Finv * be * Finv.transpose();
  h.plastic_metric_inverse =
      0.5 * (h.plastic_metric_inverse + h.plastic_metric_inverse.transpose());
  h.eps_p = eps_p;
  require_j2_history(F, h);
  return h;
}

} // namespace mfstab
