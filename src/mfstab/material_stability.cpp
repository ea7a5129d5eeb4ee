#include "mfstab/material_stability.hpp"

#include <cmath>

namespace mfstab {

template <int dim>
Mat<dim> acoustic_tensor(const Tensor4<3>& A, const Vec<dim>& N) {
  Mat<dim> Q = Mat<dim>::Zero();
  for (int i = 0; i < dim; ++i)
    for (int k = 0; k < dim; ++k)
      for (int J = 0; J < dim; ++J)
        for (int L = 0; L < dim; ++L)
          Q(i, k) += A(i * 3 + J, k * 3 + L) * N(J) * N(L);
  return Q;
}

namespace {

template <int dim>
std::pair<double, Vec<dim>> least_eigenpair(const Mat<dim>& Q) {
  if constexpr (dim == 2) { // closed form for the symmetric 2 x 2 case
    const double m = 0.5 * (Q(0, 0) + Q(1, 1)), h = 0.5 * (Q(0, 0) - Q(1, 1));
    const double l = m - std::sqrt(h * h + Q(0, 1) * Q(0, 1));
    Vec<2> v(Q(0, 1), l - Q(0, 0));
    if (v.squaredNorm() < 1e-300) v = Q(0, 0) <= Q(1, 1) ? Vec<2>(1.0, 0.0) : Vec<2>(0.0, 1.0);
    return {l, v.normalized()};
  } else {
    Eigen::SelfAdjointEigenSolver<Mat<dim>> es(Q);
    return {es.eigenvalues()(0), es.eigenvectors().col(0)};
  }
}

} // namespace

template <int dim>
AcousticMinimum<dim> minimum_acoustic_eigenvalue(const Tensor4<3>& A, int samples) {
  if constexpr (dim == 1) {
    const Vec<1> N(1.0);
    return {acoustic_tensor<1>(A, N)(0, 0), N, Vec<1>(1.0)};
  } else if constexpr (dim == 2) {
    auto f = [&](double t) {
      return least_eigenpair<2>(acoustic_tensor<2>(A, Vec<2>(std::cos(t), std::sin(t)))).first;
    };
    const double pi = std::acos(-1.0);
    const double dt = pi / samples;
    int best = 0;
    double fbest = f(0.0);
    for (int s = 1; s < samples; ++s) {
      const double v = f(s * dt);
      if (v < fbest) fbest = v, best = s;
    }
    // golden-section search on [t - dt, t + dt]
    double a = (best - 1) * dt, b = (best + 1) * dt;
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - g * (b - a), d = a + g * (b - a), fc = f(c), fd = f(d);
    while (b - a > 1e-8) {
      if (fc < fd)
        b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(c);
      else
        a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(d);
    }
    const double t = 0.5 * (a + b);
    const Vec<2> N(std::cos(t), std::sin(t));
    auto [lmin, g2] = least_eigenpair<2>(acoustic_tensor<2>(A, N));
    if (fbest < lmin) { // sampling point better than the refined one (flat minimum)
      const Vec<2> Nb(std::cos(best * dt), std::sin(best * dt));
      auto [lb, gb] = least_eigenpair<2>(acoustic_tensor<2>(A, Nb));
      return {lb, Nb, gb};
    }
    return {lmin, N, g2};
  } else {
    // 3D: sample the unit hemisphere on a latitude-longitude grid.
    AcousticMinimum<3> best{1e300, Vec<3>::UnitX(), Vec<3>::UnitX()};
    const double pi = std::acos(-1.0);
    for (int i = 0; i <= samples; ++i)
      for (int j = 0; j < 2 * samples; ++j) {
        const double th = 0.5 * pi * i / samples, ph = pi * j / samples;
        const Vec<3> N(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
        auto [l, g] = least_eigenpair<3>(acoustic_tensor<3>(A, N));
        if (l < best.min_eigenvalue) best = {l, N, g};
      }
    return best;
  }
}

template Mat<1> acoustic_tensor(const Tensor4<3>&, const Vec<1>&);
template Mat<2> acoustic_tensor(const Tensor4<3>&, const Vec<2>&);
template Mat<3> acoustic_tensor(const Tensor4<3>&, const Vec<3>&);
template AcousticMinimum<1> minimum_acoustic_eigenvalue<1>(const Tensor4<3>&, int);
template AcousticMinimum<2> minimum_acoustic_eigenvalue<2>(const Tensor4<3>&, int);
template AcousticMinimum<3> minimum_acoustic_eigenvalue<3>(const Tensor4<3>&, int);

} // namespace mfstab
