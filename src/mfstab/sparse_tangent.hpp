// The exact sparse tangent of the internal force, K = d f_int / d x (paper eq. 8 differentiated),
// assembled quadrature point by quadrature point from quadrature_tangent (tangent.hpp, forward-mode
// AD of the force routine). It belongs to the discretisation: the finite-body stability analysis
// (analysis/) takes its eigenvalues, the quasi-static solver (solver/) its Newton steps.
// Units: N/m per m^(3-dim) (force per unit displacement, per unit thickness in 2D).
//
// For the Lagrangian kernel with a hyperelastic material the same K has a closed form: F_q =
// sum_J x_J (x) g_J + C_q is linear in the positions and f_J = V_q P(F_q) g_J (eq. 8, 15), so
//   K_JaKb = sum_q V_q g_J,B A_aBbD(F_q) g_K,D     (A = dP/dF, the material's analytic tangent),
// which assemble_lagrangian_tangent evaluates with one material tangent per quadrature point
// instead of the AD of the whole contribution (about ten times faster; equal to round-off, tested),
// plus the non-affine stabilisation's constant block (stabilisation.hpp) when it is on.
//
// Example:
//   Eigen::SparseMatrix<double> K = assemble_tangent<2>(force, configuration);
#pragma once

#include "mfstab/internal_force.hpp"

#include <Eigen/Sparse>

namespace mfstab {

/// Sparse K = d f_int / d x (row I*dim+a, column J*dim+b), assembled quadrature point by quadrature
/// point from quadrature_tangent (tangent.hpp).
template <int dim>
Eigen::SparseMatrix<double> assemble_tangent(const InternalForce<dim>& force,
                                             const Configuration<dim>& c);

/// The closed form above (Lagrangian kernel, hyperelastic material only: InvalidInput otherwise).
/// Throws DegenerateDiscretisation as the force does.
template <int dim>
Eigen::SparseMatrix<double> assemble_lagrangian_tangent(const InternalForce<dim>& force,
                                                        const Configuration<dim>& c);

/// The closed form on a fixed sparsity pattern (the Lagrangian stencils do not change), restricted
/// to the unknowns with slot[i] >= 0 (row and column slot[i]; an empty slot keeps them all): the
/// pattern and every entry's place are found once, each assemble() only refreshes the values, so
/// that a Newton loop can also keep its symbolic factorisation.
template <int dim>
class LagrangianTangent {
public:
  LagrangianTangent(const InternalForce<dim>& force, std::vector<int> slot = {});
  /// K (or K restricted) at configuration c; the reference stays valid until the next call.
  const Eigen::SparseMatrix<double>& assemble(const Configuration<dim>& c);

private:
  const InternalForce<dim>* force_;
  std::vector<int> slot_;
  Eigen::SparseMatrix<double> K_;
  std::vector<int> place_;         // per (q, j, k, a, b), in loop order: value index or -1
  std::vector<std::size_t> first_; // first place of quadrature point q
};

/// Whether assemble_lagrangian_tangent applies to this force (Lagrangian kernel, no history, no
/// pair penalty: pair_penalty.hpp's term is not in the closed form).
template <int dim>
bool has_closed_form_tangent(const InternalForce<dim>& force) {
  return force.settings().frame == KernelFrame::lagrangian && force.history_material() == nullptr &&
         !force.pair_penalty().active();
}

} // namespace mfstab
