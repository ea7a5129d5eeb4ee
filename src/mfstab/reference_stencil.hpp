// The reference-frame stencil of a quadrature point, built once per model (internal_force.hpp):
// the neighbours within R0 = ratio * h of X_q with their periodic images (mirror_planes.hpp: and
// their mirror images beside symmetry planes), dropped or bent where a crack cuts the line of
// sight (CrackRule, 2D), their Shepard functions w_J(X_q) (eq. 3; they slave stress points,
// eq. 2) and gradients g_J (eq. 3; the Lagrangian kernel's, eq. 15).
//
// Uncorrected gradients (shepard, sph) are made to sum to zero, g^_J = g_J - phi_J G_q with
// G_q = sum_J g_J and phi_J the point's own interpolation (delta_JI at particle I, w_J(X_s) at a
// stress point), and the lattice moment M_q = sum_J (X_J - X_q) (x) g^_J is kept as
// C_q = I - M_q: F_q = sum_J (x_J - x_c) (x) g^_J + C_q for any x_c (internal_force.hpp).
// Offsets in m, gradients in 1/m.
#pragma once

#include "mfstab/kernel.hpp"
#include "mfstab/particle_model.hpp"

#include <string>
#include <vector>

namespace mfstab {

/// The reference-frame stencil of a quadrature point: neighbours with their periodic or mirror
/// images, Shepard functions (used for slaving stress points) and gradients (Lagrangian kernel; for
/// uncorrected gradients the zero-sum g^_J above).
template <int dim>
struct ReferenceStencil {
  std::vector<int> particle;
  std::vector<Eigen::Matrix<int, dim, 1>> image;
  /// Per entry the mirror mask m (mirror_planes.hpp): the entry is particle J's image R_m X_J, its
  /// force acts on J as S_m f; 0 = the particle itself. Empty unless the model has mirror planes.
  std::vector<unsigned char> mirror;
  bool any_mirror = false;      // some entry is a mirror image
  std::vector<Vec<dim>> offset; // X_J + cell * image - X_q (R_m X_J - X_q for a mirror image)
  std::vector<double> w;
  std::vector<Vec<dim>> grad;
  /// C_q = I - M_q, M_q = sum_J offset_J (x) grad_J: F_q = sum_J (x_J - x_c) (x) grad_J + C_q for
  /// any x_c. Exactly zero for corrected gradients (M_q = I is their defining identity).
  Mat<dim> deformation_offset = Mat<dim>::Zero();
};

/// The stencil of every quadrature point of `model` for the support ratio R0/h, weight and
/// gradient; a particle within plane_tolerance (m) of a mirror plane lies on it. Throws
/// DegenerateDiscretisation naming the point where the kernel cannot be evaluated.
template <int dim>
std::vector<ReferenceStencil<dim>>
build_reference_stencils(const ParticleModel<dim>& model, double support_ratio, WeightKind weight,
                         GradientKind gradient, double plane_tolerance);

/// "stress point q at X = (...)" or "particle quadrature point q (particle I) at X = (...)".
template <int dim>
std::string describe_quadrature_point(const ParticleModel<dim>& model, std::size_t q);

} // namespace mfstab
