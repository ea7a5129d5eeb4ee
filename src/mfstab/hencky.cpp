#include "mfstab/hencky.hpp"

namespace mfstab {

double Hencky::energy(const Mat3& F) const {
  const Vec3 l2 = principal_frame(F.transpose() * F).lambda;
  const Vec3 eps = 0.5 * l2.array().log().matrix();
  return 0.5 * lambda * eps.sum() * eps.sum() + mu * eps.squaredNorm();
}

Tensor4<3> Hencky::tangent(const Mat3& F, int plane_dim) const {
  if (plane_dim < 1 || plane_dim > 3)
    throw InvalidInput("plane dimension " + std::to_string(plane_dim) + ": allowed 1, 2, 3");
  const PrincipalFrame right = principal_frame(F.transpose() * F);
  const Mat3& N = right.V;
  const Vec3& l2 = right.lambda;
  const Vec3 l = l2.cwiseSqrt();
  Mat3 n;
  for (int a = 0; a < 3; ++a)
    n.col(a) = F * N.col(a) / l(a);
  const Vec3 eps = 0.5 * l2.array().log().matrix();
  const Vec3 tau = Vec3::Constant(lambda * eps.sum()) + 2.0 * mu * eps;
  // principal components A(a, b, c, d) of n_a (x) N_b (x) n_c (x) N_d
  double A[3][3][3][3] = {};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      A[a][a][b][b] =
          (lambda + (a == b ? 2.0 * mu : 0.0)) / (l(a) * l(b)) - (a == b ? tau(a) / l2(a) : 0.0);
      if (a == b) continue;
      const double g = half_log_divided_difference(l2(a), l2(b));
      A[a][b][a][b] = 2.0 * mu * g;
      A[a][b][b][a] = (2.0 * mu * g * l2(b) - tau(b)) / (l(a) * l(b));
    }
  Tensor4<3> T = Tensor4<3>::Zero();
  const int d = plane_dim;
  for (int i = 0; i < d; ++i)
    for (int J = 0; J < d; ++J)
      for (int k = 0; k < d; ++k)
        for (int L = 0; L < d; ++L) {
          double v = 0.0;
          for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
              for (int c = 0; c < 3; ++c)
                for (int e = 0; e < 3; ++e)
                  if (A[a][b][c][e] != 0.0)
                    v += A[a][b][c][e] * n(i, a) * N(J, b) * n(k, c) * N(L, e);
          T(i * 3 + J, k * 3 + L) = v;
        }
  return T;
}

} // namespace mfstab
