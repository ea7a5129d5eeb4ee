#include "mfstab/j2_plasticity.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace mfstab {

void J2Plasticity::validate() const {
  if (!(youngs_modulus > 0.0) || !std::isfinite(youngs_modulus))
    throw InvalidInput("Young's modulus E = " + num(youngs_modulus) + " Pa: must be > 0");
  if (!(poisson_ratio > -1.0 && poisson_ratio < 0.5))
    throw InvalidInput("Poisson's ratio nu = " + num(poisson_ratio) +
                       ": allowed (-1, 0.5) (nu >= 0.5 has no finite bulk modulus)");
  if (!(yield_stress > 0.0) || !std::isfinite(yield_stress))
    throw InvalidInput("yield stress sigma_y = " + num(yield_stress) + " Pa: must be > 0");
  if (!(hardening_modulus >= 0.0) || !std::isfinite(hardening_modulus))
    throw InvalidInput("hardening modulus H = " + num(hardening_modulus) + " Pa: must be >= 0");
}

void J2State::store(double* h) const {
  const Mat3& C = plastic_metric_inverse;
  h[0] = C(0, 0), h[1] = C(1, 1), h[2] = C(2, 2), h[3] = C(0, 1), h[4] = C(1, 2), h[5] = C(2, 0);
  h[6] = eps_p;
}

J2State J2State::load(const double* h) {
  J2State s;
  Mat3& C = s.plastic_metric_inverse;
  C << h[0], h[3], h[5], h[3], h[1], h[4], h[5], h[4], h[2];
  s.eps_p = h[6];
  return s;
}

double von_mises(const Mat3& stress) {
  const Mat3 s = j2_detail::deviator<double>(0.5 * (stress + stress.transpose()));
  return std::sqrt(1.5 * s.cwiseProduct(s).sum());
}

J2Return j2_return(const J2Plasticity& m, const Mat3& trial_strain, double eps_p) {
  return j2_return<double>(m, trial_strain, eps_p, J2Branch::solver);
}

Tensor4<3> j2_return_tangent(const J2Plasticity& m, const Mat3& trial_strain, double eps_p) {
  // D = K I (x) I + 2 G theta I_dev - 6 G^2 sigma_y(eps_p,n) / ((3 G + H) q_tr) n^ (x) n^,
  // n^ = s_tr / |s_tr|, theta = 1 - 3 G dgamma / q_tr (Simo & Taylor 1985); elastic: theta = 1.
  const double G = m.shear_modulus(), K = m.bulk_modulus(), H = m.hardening_modulus;
  const Mat3 s_tr = 2.0 * G * j2_detail::deviator(trial_strain);
  const double norm = s_tr.norm(), q_tr = std::sqrt(1.5) * norm;
  const double f = q_tr - m.flow_stress(eps_p);
  const bool plastic = f > 0.0;
  const double theta = plastic ? 1.0 - 3.0 * G * (f / (3.0 * G + H)) / q_tr : 1.0;
  const double beta = plastic ? 6.0 * G * G * m.flow_stress(eps_p) / ((3.0 * G + H) * q_tr) : 0.0;
  Tensor4<3> D;
  auto d = [](int a, int b) { return a == b ? 1.0 : 0.0; };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        for (int l = 0; l < 3; ++l) {
          const double Idev =
              0.5 * (d(i, k) * d(j, l) + d(i, l) * d(j, k)) - d(i, j) * d(k, l) / 3.0;
          double v = K * d(i, j) * d(k, l) + 2.0 * G * theta * Idev;
          if (plastic) v -= beta * s_tr(i, j) * s_tr(k, l) / (norm * norm);
          D(i * 3 + j, k * 3 + l) = v;
        }
  return D;
}

J2Update j2_update(const J2Plasticity& m, const Mat3& F, const J2State& committed) {
  return j2_update<double>(m, F, committed, J2Branch::solver);
}

double j2_elastic_energy(const J2Plasticity& m, const Mat3& F, const J2State& s) {
  Mat3 be = F * s.plastic_metric_inverse * F.transpose();
  be = 0.5 * (be + be.transpose());
  const Vec3 lam2 = Eigen::SelfAdjointEigenSolver<Mat3>(be, Eigen::EigenvaluesOnly).eigenvalues();
  const Vec3 eps = 0.5 * lam2.array().log().matrix();
  const double tr = eps.sum();
  const Vec3 e = eps - Vec3::Constant(tr / 3.0);
  return 0.5 * m.bulk_modulus() * tr * tr + m.shear_modulus() * e.squaredNorm();
}

double j2_plastic_work(const J2Plasticity& m, double eps_p) {
  return m.yield_stress * eps_p + 0.5 * m.hardening_modulus * eps_p * eps_p;
}

} // namespace mfstab
