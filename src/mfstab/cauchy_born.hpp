// Cauchy-Born materials: the continuum energy density of a homogeneously deformed Bravais lattice
// with a pair potential, paper eq. (13)-(14) with the LJ 6-12 potential of eq. (19).
//
// The Cauchy-Born rule maps every reference lattice vector A to a = F A (paper Figure 4), so the
// energy per unit reference volume is
//   w_c(F) = 1/V0 sum_{A in half lattice} phi(|F A|)          (|F A| < cutoff only)
// (each bond shared by its two atoms: one of every +-A pair counted per atom of volume V0), and
//   P_iJ  = dw_c/dF_iJ  = 1/V0 sum phi'(r)/r a_i A_J,
//   A_iJkL = dP_iJ/dF_kL = 1/V0 sum [(phi''(r) - phi'(r)/r) a_i a_k / r^2 + phi'(r)/r delta_ik]
//                                    A_J A_L,       r = |a|, a = F A.
// The half lattice holds every vector of the lattice shorter than `reach` (two cutoffs), with
// the cutoff tested on the deformed length: so w_c is exactly the energy per atom of the periodic
// lattice whose bonds are found in the deformed state (find_bonds + pair_energy, atoms.hpp) as
// long as no principal stretch falls below 1/2. With the default cutoff (1.5 r0, between the first
// and second shells) only the nearest neighbours interact in all but strongly compressed states.
//
// Two lattices:
//   CauchyBornTriangular   2D triangular (hexagonal) lattice of spacing a, one bond along x:
//                          A1 = a (1, 0), A2 = a (1/2, sqrt(3)/2), A3 = a (-1/2, sqrt(3)/2);
//                          V0 = sqrt(3)/2 a^2 (area per atom). This is LAMMPS' `lattice hex`.
//   CauchyBornChain        1D chain of spacing a, A = a; V0 = a; psi = sum_n phi(n a F11) / a
//                          (= phi(F11 a)/a with nearest neighbours only), for the bridging domain.
// Both are anisotropic in general and written directly in F; they use only the top-left 2 x 2
// (1 x 1) block of the 3D F the library passes and return zero stress and stiffness in the other
// components (a plane or uniaxial model; do not use them in a 3D discretisation).
//
// Units: reduced LJ units. Lengths in sigma, energies in epsilon; w_c and P in epsilon/sigma^2
// (per reference area) for the triangle, epsilon/sigma (per reference length) for the chain. The
// meshfree model then uses lengths in sigma and areas in sigma^2, and its energies are in epsilon.
// The paper's nanoplate constants are inconsistent (86,915 atoms on 270 x 280 nm means a spacing
// a = 1.002 nm, against r0 = 2^(1/6) x 1.833 nm = 2.057 nm, a factor 2.05): see the README
// section "Nanoscale"; we keep the plate size and atom count, put the relaxed spacing
// a = r0 = 2^(1/6) sigma, and so sigma = a / 2^(1/6) = 0.893 nm when converting back.
//
// Example:
//   CauchyBornTriangular cb;                     // epsilon = sigma = 1, a = r0, cutoff 1.5 r0
//   double w = cb.energy(F);  Mat3 P = cb.first_piola(F);  Tensor4<3> A = cb.tangent(F, 2);
#pragma once

#include "mfstab/lennard_jones.hpp"
#include "mfstab/types.hpp"

#include <array>
#include <cmath>

namespace mfstab {

/// One reference lattice vector of the half lattice, A, in the plane.
using LatticeVector = Eigen::Vector2d;

/// The half lattice {A : |A| < 2 cutoff, one of each +-A}, held by value (a material is a small
/// value type): at most `capacity` vectors, enough for cutoffs up to about 2.9 spacings.
struct HalfLattice {
  static constexpr int capacity = 64;
  std::array<LatticeVector, capacity> vectors;
  int count = 0;
  bool overflow = false; // more vectors than capacity: check() reports it
  const LatticeVector* begin() const { return vectors.data(); }
  const LatticeVector* end() const { return vectors.data() + count; }
};

struct CauchyBornTriangular {
  LennardJones potential;                    // reduced units by default
  double spacing = std::pow(2.0, 1.0 / 6.0); // a (sigma); r0: stress-free at F = I
  HalfLattice half_lattice = make_half();    // one of each +-A, |A| < reach

  /// Reference area per atom V0 = sqrt(3)/2 a^2 (sigma^2).
  double reference_volume() const { return 0.5 * std::sqrt(3.0) * spacing * spacing; }
  /// Eq. 13: w_c(F), epsilon/sigma^2.
  template <class S>
  S energy(const Mat<3, S>& F) const;
  /// Eq. 14: P = dw_c/dF, epsilon/sigma^2; zero outside the top-left 2 x 2 block.
  template <class S>
  Mat<3, S> first_piola(const Mat<3, S>& F) const;
  /// A_iJkL = dP_iJ/dF_kL, row i*3+J, column k*3+L; entries with an index >= min(plane_dim, 2)
  /// are zero.
  Tensor4<3> tangent(const Mat3& F, int plane_dim) const;
  /// Small-strain moduli read off the tangent at F = I: mu = A_1212, lambda = A_1111 - 2 A_1212
  /// (for the stress-free lattice with nearest neighbours, mu = lambda = sqrt(3)/4 phi''(r0)).
  double shear_modulus() const { return tangent(Mat3::Identity(), 2)(1, 1); }
  double lame_lambda() const {
    const Tensor4<3> A = tangent(Mat3::Identity(), 2);
    return A(0, 0) - 2.0 * A(1, 1);
  }
  /// Throws InvalidInput naming the value unless the potential is valid and a > 0.
  void check() const;
  /// Rebuilds half_lattice for the current spacing and cutoff (call after changing them).
  void update() { half_lattice = make_half(); }

private:
  HalfLattice make_half() const;
};

struct CauchyBornChain {
  LennardJones potential;
  double spacing = std::pow(2.0, 1.0 / 6.0); // a (sigma)
  /// Neighbour orders n with n a < reach: bonds n a F11.
  int shells() const;
  double reference_volume() const { return spacing; }
  /// psi = sum_n phi(n a F11)/a (epsilon/sigma), bonds with n a F11 < cutoff.
  template <class S>
  S energy(const Mat<3, S>& F) const;
  template <class S>
  Mat<3, S> first_piola(const Mat<3, S>& F) const;
  Tensor4<3> tangent(const Mat3& F, int plane_dim) const;
  /// 1D: only A_1111(I) = lambda + 2 mu is meaningful; it is split as mu = lambda = A_1111/3.
  double shear_modulus() const { return tangent(Mat3::Identity(), 1)(0, 0) / 3.0; }
  double lame_lambda() const { return shear_modulus(); }
  void check() const;
};

// ---- implementation
// --------------------------------------------------------------------------------

template <class S>
S CauchyBornTriangular::energy(const Mat<3, S>& F) const {
  using std::sqrt;
  const Mat<2, S> F2 = F.template topLeftCorner<2, 2>();
  S w = S(0.0);
  for (const LatticeVector& A : half_lattice) {
    const Vec<2, S> a = F2 * A.cast<S>();
    const S r = sqrt(a.squaredNorm());
    if (value_of(r) < potential.cutoff) w += potential.energy(r);
  }
  return w / reference_volume();
}

template <class S>
Mat<3, S> CauchyBornTriangular::first_piola(const Mat<3, S>& F) const {
  using std::sqrt;
  const Mat<2, S> F2 = F.template topLeftCorner<2, 2>();
  Mat<2, S> P2 = Mat<2, S>::Zero();
  for (const LatticeVector& A : half_lattice) {
    const Vec<2, S> a = F2 * A.cast<S>();
    const S r = sqrt(a.squaredNorm());
    if (value_of(r) < potential.cutoff) P2 += (potential.derivative(r) / r) * (a * A.transpose());
  }
  Mat<3, S> P = Mat<3, S>::Zero();
  P.template topLeftCorner<2, 2>() = P2 / reference_volume();
  return P;
}

template <class S>
S CauchyBornChain::energy(const Mat<3, S>& F) const {
  S w = S(0.0);
  const int n_max = shells();
  for (int n = 1; n <= n_max; ++n) {
    const S r = (n * spacing) * F(0, 0);
    if (value_of(r) > 0.0 && value_of(r) < potential.cutoff) w += potential.energy(r);
  }
  return w / spacing;
}

template <class S>
Mat<3, S> CauchyBornChain::first_piola(const Mat<3, S>& F) const {
  Mat<3, S> P = Mat<3, S>::Zero();
  const int n_max = shells();
  for (int n = 1; n <= n_max; ++n) {
    const S r = (n * spacing) * F(0, 0);
    if (value_of(r) > 0.0 && value_of(r) < potential.cutoff)
      P(0, 0) += double(n) * potential.derivative(r); // d/dF11 [phi(n a F11)/a] = n phi'
  }
  return P;
}

} // namespace mfstab
