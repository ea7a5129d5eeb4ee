// Phonon stability of the homogeneously deformed atomic lattice under F: the lattice's own
// stability, against which the Cauchy-Born continuum (loss of strong ellipticity, section 2.3) and
// the meshfree discretisation of the Cauchy-Born material are compared.
//
// The triangular Bravais lattice of CauchyBornTriangular (one atom per cell, unit mass in reduced
// LJ units), deformed to a = F A, with displacements u_l = g exp(i q.A_l) (q the reference wave
// vector, 1/sigma) has the dynamical matrix
//   D(q) = 1/m sum_{A in half lattice} 2 (1 - cos(q.A)) K(F A),
//   K(a) = phi''(r) a a^T / r^2 + phi'(r)/r (I - a a^T / r^2),   r = |a| < cutoff,
// and omega^2 are its eigenvalues (epsilon / (m sigma^2)). The lattice is stable at F iff D(q) is
// positive semi-definite over the Brillouin zone. Long-wave limit (the cross-check of the tests):
// D(q) -> V0/m Q(N) |q|^2 for q = |q| N -> 0, Q the acoustic tensor of the Cauchy-Born tangent.
//
// Sampling: q = s1 b1 + s2 b2 over the reciprocal cell, s on an n x n grid of [0, 1)^2 (b_i the
// reciprocal vectors, A_i . b_j = 2 pi delta_ij), plus `long_wave_directions` directions at
// |q| = 1e-3 |b1| for the long-wave end, the best of them refined by golden section to 1e-8 rad
// (a loss of ellipticity can live in a narrow cone of directions). Verdict on r(q) = lambda_min(D) / s(q) with
// s(q) = mu0 V0 / (m a^2) sum_{nearest bonds} 2 (1 - cos(q.A)) (~ mu0 V0 |q|^2 3/2 / m at small q):
// unstable if r < -zero_tolerance somewhere, neutral if min r < zero_tolerance, else stable.
#pragma once

#include "mfstab/stability.hpp"

namespace mfstab {

struct PhononOptions {
  int q_samples = 32;            // n per reciprocal axis
  int long_wave_directions = 36; // directions over [0, pi) at small |q|
  double zero_tolerance = 1e-6;  // on r(q)
  double mass = 1.0;             // atom mass (reduced units)
  /// Throws InvalidInput naming the value unless q_samples in [2, 4096], long_wave_directions in
  /// [1, 3600], zero_tolerance >= 0 and mass > 0.
  void validate() const;
};

/// D(q) of the lattice deformed by F (2 x 2, in-plane), q the reference wave vector (1/sigma).
Mat<2> lattice_dynamical_matrix(const CauchyBornTriangular& lattice, const Mat<2>& F,
                                const Vec<2>& q, double mass = 1.0);

/// The reciprocal vectors b1, b2 (columns, 1/sigma) of the reference lattice.
Mat<2> reciprocal_cell(const CauchyBornTriangular& lattice);

/// The verdict of the lattice's phonons at F in the StateResult of the maps: min_omega2 =
/// min lambda_min(D), min_normalised = min r, k_critical = the reference q of the minimum,
/// polarisation its eigenvector, growth_rate = sqrt(-min_omega2) when unstable. Throws
/// InvalidInput for det F <= 0.
StateResult<2> phonon_state(const CauchyBornTriangular& lattice, const Mat<2>& F,
                            const PhononOptions& options = {});

} // namespace mfstab
