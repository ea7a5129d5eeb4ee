#include "mfstab/cauchy_born.hpp"

namespace mfstab {

namespace {

// Lattice vectors are kept up to two cutoffs: exact while every principal stretch is >= 1/2.
constexpr double reach_in_cutoffs = 2.0;

void check_spacing(double a) {
  if (!(std::isfinite(a) && a > 0.0))
    throw InvalidInput("lattice spacing a = " + num(a) + " sigma: must be a positive number");
}

} // namespace

HalfLattice CauchyBornTriangular::make_half() const {
  HalfLattice half;
  if (!(spacing > 0.0) || !(potential.cutoff > 0.0)) return half; // check() reports it
  const double reach = reach_in_cutoffs * potential.cutoff;
  const LatticeVector a1(spacing, 0.0), a2(0.5 * spacing, 0.5 * std::sqrt(3.0) * spacing);
  // |i a1 + j a2| >= (sqrt(3)/2) a max(|i|, |j|), so n below covers the reach
  const int n = static_cast<int>(std::ceil(reach / (0.5 * std::sqrt(3.0) * spacing))) + 1;
  for (int j = 0; j <= n; ++j)
    for (int i = -n; i <= n; ++i) {
      if (j == 0 && i <= 0) continue; // one of each +-A
      const LatticeVector A = i * a1 + j * a2;
      if (!(A.norm() < reach)) continue;
      if (half.count == HalfLattice::capacity) {
        half.overflow = true;
        return half;
      }
      half.vectors[half.count++] = A;
    }
  return half;
}

void CauchyBornTriangular::check() const {
  potential.check();
  check_spacing(spacing);
  if (make_half().overflow)
    throw InvalidInput(
        "Lennard-Jones cutoff = " + num(potential.cutoff) + " with spacing a = " + num(spacing) +
        ": the Cauchy-Born sum holds lattice vectors up to 2 " + "cutoffs, at most " +
        std::to_string(HalfLattice::capacity) + "; allowed cutoff <= about 2.9 a");
}

Tensor4<3> CauchyBornTriangular::tangent(const Mat3& F, int plane_dim) const {
  if (plane_dim < 1 || plane_dim > 3)
    throw InvalidInput("plane dimension " + std::to_string(plane_dim) + ": allowed 1, 2, 3");
  const int d = std::min(plane_dim, 2);
  const Mat<2> F2 = F.topLeftCorner<2, 2>();
  Tensor4<3> T = Tensor4<3>::Zero();
  for (const LatticeVector& A : half_lattice) {
    const Vec<2> a = F2 * A;
    const double r = a.norm();
    if (!(r < potential.cutoff)) continue;
    const double d1 = potential.derivative(r) / r;
    const double c = (potential.second_derivative(r) - d1) / (r * r);
    for (int i = 0; i < d; ++i)
      for (int J = 0; J < d; ++J)
        for (int k = 0; k < d; ++k)
          for (int L = 0; L < d; ++L)
            T(i * 3 + J, k * 3 + L) += (c * a(i) * a(k) + (i == k ? d1 : 0.0)) * A(J) * A(L);
  }
  return T / reference_volume();
}

int CauchyBornChain::shells() const {
  if (!(spacing > 0.0) || !(potential.cutoff > 0.0)) return 0;
  return static_cast<int>(std::floor(reach_in_cutoffs * potential.cutoff / spacing));
}

void CauchyBornChain::check() const {
  potential.check();
  check_spacing(spacing);
}

Tensor4<3> CauchyBornChain::tangent(const Mat3& F, int plane_dim) const {
  if (plane_dim < 1 || plane_dim > 3)
    throw InvalidInput("plane dimension " + std::to_string(plane_dim) + ": allowed 1, 2, 3");
  Tensor4<3> T = Tensor4<3>::Zero();
  for (int n = 1; n <= shells(); ++n) {
    const double r = n * spacing * F(0, 0);
    if (r > 0.0 && r < potential.cutoff)
      T(0, 0) += double(n * n) * spacing * potential.second_derivative(r);
  }
  return T;
}

} // namespace mfstab
