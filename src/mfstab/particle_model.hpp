// A particle model: master particles, quadrature points and (optionally) a periodic box.
//
// Quadrature of the internal force (paper eq. 7 and 8): every quadrature point carries a reference
// position and a reference volume. Quadrature points located at particles ("nodal" points, V^M in
// eq. 8) name their particle; stress points (V^S) do not, and their motion is slaved to the
// particles through the approximation eq. (2): x_s = sum_J w_J(X_s) x_J with reference-frame
// Shepard functions. Nodal integration (eq. 7) is the case without stress points, with V^M = V^0.
// The lumped mass of particle I is m_I = rho0 V^0_I (eq. 5); V^0 is separate from the quadrature
// volumes.
#pragma once

#include "mfstab/enum_names.hpp"
#include "mfstab/mirror_planes.hpp"
#include "mfstab/types.hpp"

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace mfstab {

enum class Integration { nodal, stress_points };
constexpr std::array<EnumName<Integration>, 2> names_of(Integration) {
  return {{{Integration::nodal, "nodal"}, {Integration::stress_points, "stress-points"}}};
}

/// A parallelepiped cell; periodic along the directions flagged. Columns of `cell` are the cell
/// vectors (m).
template <int dim>
struct PeriodicBox {
  Mat<dim> cell = Mat<dim>::Identity();
  std::array<bool, dim> periodic{};
  bool any_periodic() const {
    for (bool p : periodic)
      if (p) return true;
    return false;
  }
};

/// Minimal image of the offset d (m) in the lattice spanned by the columns of `cell`: with
/// s = cell^-1 d, s_a -= round(s_a) along each axis flagged periodic (all by default); cell s.
template <int dim>
Vec<dim> minimal_image(const Mat<dim>& cell, const Vec<dim>& d,
                       const std::array<bool, dim>& periodic) {
  Vec<dim> s = cell.inverse() * d;
  for (int a = 0; a < dim; ++a)
    if (periodic[a]) s(a) -= std::round(s(a));
  return cell * s;
}
template <int dim>
Vec<dim> minimal_image(const Mat<dim>& cell, const Vec<dim>& d) {
  std::array<bool, dim> all;
  all.fill(true);
  return minimal_image<dim>(cell, d, all);
}

template <int dim>
struct QuadraturePoint {
  Vec<dim> X;    // reference position (m)
  double volume; // reference volume (m^dim)
  int particle;  // index of the particle it sits at, or -1 for a stress point
  bool is_stress_point() const { return particle < 0; }
};

/// A crack as a segment a-b in the reference configuration (2D). An end inside the body is a tip;
/// an end on or outside the boundary (an edge crack) is not, and no kernel bends around it.
template <int dim>
struct CrackSegment {
  Vec<dim> a, b;
  bool a_is_tip = true, b_is_tip = true;
};

/// How a kernel neighbour whose line of sight to the evaluation point crosses a crack is treated
/// (Belytschko, Lu & Gu 1994; Organ, Fleming, Terry & Belytschko 1996, Comput. Mech. 18):
///   visibility:  dropped;
///   diffraction: kept with its distance bent around the nearer tip c,
///                r = ((s1 + s2) / s0)^lambda s0,  s0 = |X - X_J|, s1 = |X_J - c|, s2 = |X - c|,
///                so that the weight is continuous across the ray ahead of the tip and fades
///                behind it (lambda >= 1; lambda = 1 is the path length s1 + s2). A line of
///                sight that crosses several cracks keeps the longest of their bent distances;
///                whether a detour around one tip crosses another crack is not checked.
enum class CrackRule { visibility, diffraction };

/// "visibility", "diffraction".
constexpr std::array<EnumName<CrackRule>, 2> names_of(CrackRule) {
  return {{{CrackRule::visibility, "visibility"}, {CrackRule::diffraction, "diffraction"}}};
}

template <int dim>
struct ParticleModel {
  std::vector<Vec<dim>> X;         // reference positions of the master particles (m)
  std::vector<double> mass_volume; // V^0_I, m_I = rho0 V^0_I (m^dim)
  std::vector<QuadraturePoint<dim>> quadrature;
  PeriodicBox<dim> box; // reference cell, for periodic models
  double spacing = 0.0; // characteristic particle spacing h (m); support R0 = ratio * h
  Integration integration = Integration::nodal;
  std::vector<CrackSegment<dim>> cracks; // 2D, Lagrangian kernel
  CrackRule crack_rule = CrackRule::visibility;
  double diffraction_exponent = 1.0; // lambda of the diffraction rule, in [1, 10]
  /// Symmetry planes by mirror particles (mirror_planes.hpp; not with periodic directions or cracks).
  MirrorPlanes<dim> mirrors;

  std::size_t num_particles() const { return X.size(); }
  /// Sum of the quadrature volumes (m^dim); equals the body's volume for a consistent model.
  double quadrature_volume() const;
  /// Sum of the lumped volumes V^0 (m^dim).
  double total_mass_volume() const;
};

extern template struct ParticleModel<1>;
extern template struct ParticleModel<2>;
extern template struct ParticleModel<3>;

} // namespace mfstab
