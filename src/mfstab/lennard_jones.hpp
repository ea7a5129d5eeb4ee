// The Lennard-Jones 6-12 pair potential, paper eq. (19):
//   phi(r) = 4 epsilon [(sigma/r)^12 - (sigma/r)^6],
// with its first and second derivatives in r, for any scalar type (automatic differentiation).
//
// Units: whatever epsilon (energy) and sigma (length) carry. The atomistic parts of mfstab work in
// reduced LJ units (epsilon = sigma = atom mass = 1; time in sigma sqrt(m/epsilon)), which avoids
// the paper's inconsistent constants (see ../shared/reference/notes.md, section 4); a scene that
// wants SI multiplies once at its boundary.
//
// The pair interacts for r < cutoff and not at all beyond: phi is not shifted, as LAMMPS' pair
// style lj/cut does not shift it either (so energies compare directly). A cutoff between the first
// and second neighbour shells of a lattice makes a nearest-neighbour model.
//
// Example:
//   LennardJones lj;                                   // epsilon = sigma = 1, cutoff 1.5 r0
//   double r0 = lj.equilibrium_distance();             // 2^(1/6) sigma, where phi'(r0) = 0
//   double k  = lj.second_derivative(r0);              // bond stiffness 72 epsilon / r0^2 (57.15)
#pragma once

#include "mfstab/types.hpp"

#include <cmath>

namespace mfstab {

struct LennardJones {
  double epsilon = 1.0; // well depth (energy)
  double sigma = 1.0;   // length at which phi = 0
  /// Pairs at r >= cutoff do not interact. The default, 1.5 r0, lies between the first (r0) and
  /// second (sqrt(3) r0 in the triangular lattice, 2 r0 in a chain) neighbour shells.
  double cutoff = 1.5 * 1.122462048309373; // 1.5 r0 for sigma = 1

  /// r0 = 2^(1/6) sigma: the minimum of phi, the nearest-neighbour spacing of a relaxed chain.
  double equilibrium_distance() const { return std::pow(2.0, 1.0 / 6.0) * sigma; }

  /// Eq. (19): phi(r), energy.
  template <class S>
  S energy(const S& r) const {
    const S s6 = pow6(S(sigma) / r);
    return 4.0 * epsilon * (s6 * s6 - s6);
  }
  /// dphi/dr = -24 epsilon/r [2 (sigma/r)^12 - (sigma/r)^6], energy / length.
  template <class S>
  S derivative(const S& r) const {
    const S s6 = pow6(S(sigma) / r);
    return -24.0 * epsilon * (2.0 * s6 * s6 - s6) / r;
  }
  /// d2phi/dr2 = 24 epsilon/r^2 [26 (sigma/r)^12 - 7 (sigma/r)^6], energy / length^2.
  template <class S>
  S second_derivative(const S& r) const {
    const S s6 = pow6(S(sigma) / r);
    return 24.0 * epsilon * (26.0 * s6 * s6 - 7.0 * s6) / (r * r);
  }

  /// Throws InvalidInput naming the value unless epsilon, sigma > 0 and cutoff > r0 (a cutoff
  /// inside the first shell leaves no bonds).
  void check() const;

private:
  template <class S>
  static S pow6(const S& x) {
    const S x2 = x * x;
    return x2 * x2 * x2;
  }
};

} // namespace mfstab
