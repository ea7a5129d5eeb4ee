// The dispersion matrix D(k) of a homogeneously deformed, infinite particle arrangement
// (paper section 2.3, eq. 9).
//
// A plane-wave perturbation u_J = g exp(i (k.X_J - omega t)) of the lattice under x = F X gives
//   rho0 V0 omega^2 g = D(k) g,   D(k) = sum_J K_0J exp(i k.(X_J - X_0)),   K_0J = d f_int,0 / d
//   x_J,
// with V0 the lumped volume per particle and f_int the internal force of
// src/mfstab/internal_force.hpp. The general path forms K_0J by forward-mode automatic
// differentiation of that very routine on a periodic patch large enough that no quadrature point
// sees two images of one particle: it is the exact linearisation of what the solver integrates. For
// the Lagrangian kernel a closed form (the fast path) holds: with beta_s(k) = sum_J g_J(X_s) exp(i
// k.(X_J - X_s)) for each quadrature point s of one cell,
//   D_ik(k) = sum_s V_s A_iJkL(F_s) conj(beta_sJ) beta_sL,
// F_s the deformation the point carries (F itself for corrected gradients; see LagrangianSymbol),
// which is Hermitian and needs only A(F_s) per state; a test proves it equal to the general path
// for every gradient, quadrature, arrangement and weight.
//
// Units: k in rad/m (reference frame), D in Pa m^(dim-2), mass rho0 V0 in kg m^(dim-3), omega in
// rad/s.
#pragma once

#include "mfstab/discretisation.hpp"

#include <complex>
#include <vector>

namespace mfstab {

template <int dim>
using ComplexMat = Eigen::Matrix<std::complex<double>, dim, dim>;
template <int dim>
using ComplexVec = Eigen::Matrix<std::complex<double>, dim, 1>;

/// One block K_0J with the reference offset X_J - X_0 (m) = h * lattice (one particle per cell).
template <int dim>
struct StiffnessBlock {
  Vec<dim> offset;
  Eigen::Matrix<int, dim, 1> lattice;
  Mat<dim> K; // Pa m^(dim-2)
};

/// Number of lattice cells per direction a patch needs so that no image is seen twice at state F.
template <int dim>
int patch_cells_needed(const DiscretisationSpec& spec, const Mat<dim>& F);

/// K_0J blocks at state F by automatic differentiation of InternalForce on a periodic patch.
/// Throws DegenerateDiscretisation where the discretisation breaks down at that state.
template <int dim>
std::vector<StiffnessBlock<dim>> stiffness_blocks(const DiscretisationSpec& spec,
                                                  const Material& material, const Mat<dim>& F);
/// The same on a periodic patch built beforehand (periodic_patch with patch_cells_needed(spec, F)
/// cells, or more): a state analyser reuses one patch for many states.
template <int dim>
std::vector<StiffnessBlock<dim>> stiffness_blocks(const InternalForce<dim>& patch,
                                                  const Mat<dim>& F);

/// Internal force on particle 0 of the patch at state F (zero at a homogeneous state; a check).
template <int dim>
Vec<dim> base_state_residual(const DiscretisationSpec& spec, const Material& material,
                             const Mat<dim>& F);

/// What one quadrature point of the lattice cell carries in the lattice deformed by F: F_q differs
/// from F where the gradients do not reproduce linear fields (see internal_force.hpp).
template <int dim>
struct CellPointState {
  bool stress_point;
  Vec<dim> X;    // reference position in the cell [0, h)^dim (m)
  double volume; // m^dim
  Mat<dim> F;    // deformation gradient at the point
  Mat<dim> P;    // first Piola-Kirchhoff stress (Pa)
};

/// The quadrature points of one lattice cell at state F, from the force routine itself.
/// Throws DegenerateDiscretisation where the discretisation breaks down.
template <int dim>
std::vector<CellPointState<dim>> cell_point_states(const DiscretisationSpec& spec,
                                                   const Material& material, const Mat<dim>& F);

/// D(k) = sum_J K_0J exp(i k.offset_J), the phases built from powers of exp(i k_a h).
template <int dim>
ComplexMat<dim> dispersion_matrix(const std::vector<StiffnessBlock<dim>>& blocks,
                                  const Vec<dim>& k);

/// The Lagrangian-kernel closed form: state-independent stencil data of one lattice cell.
///
/// Precondition (checked by the caller, StateAnalyser::closed_form): the Lagrangian kernel and a
/// hyperelastic material. Then f_J = sum_s V_s P(F_s) g_sJ with F_s linear in the positions, and
/// D_ik(k) = sum_s V_s A_iJkL(F_s) conj(beta_sJ) beta_sL exactly, where each quadrature point s of
/// the cell carries F_s = F (I - C_s) + C_s (C_s = ReferenceStencil::deformation_offset, zero for
/// corrected gradients: then F_s = F). The points are grouped by C_s: one group for corrected
/// gradients, one group per point otherwise. With B_g(k) = sum_{s in g} V_s conj(beta_s) beta_s^T
/// (Hermitian, state-independent), D_ik(k) = sum_g sum_JL A_iJkL(F_g) B_gJL(k).
///
/// With the non-affine stabilisation (spec.kernel.stabilisation = alpha > 0, stabilisation.hpp)
/// D gains the state-independent sigma(k) I,
///   sigma(k) = (alpha G / R0^2) sum_s V_s sum_J N_J |e^{i k.X_J} - sum_K N_K e^{i k.X_K}
///              - d_J . sum_K g_K e^{i k.X_K}|^2,
/// G the shear modulus of the material given to the constructor; moments() then returns one more
/// entry after the groups' B_g, sigma(k) I, which matrix() adds.
template <int dim>
class LagrangianSymbol {
public:
  explicit LagrangianSymbol(const DiscretisationSpec& spec);
  /// The same with the material whose shear modulus scales the stabilisation (needed when
  /// spec.kernel.stabilisation > 0: the constructor above refuses it then).
  LagrangianSymbol(const DiscretisationSpec& spec, const Material& material);
  /// beta_s(k) for every quadrature point s of the cell (1/m).
  std::vector<ComplexVec<dim>> beta(const Vec<dim>& k) const;
  /// B_g(k) for every group (m^(dim-2)), then sigma(k) I with the stabilisation (Pa m^(dim-2)).
  std::vector<ComplexMat<dim>> moments(const Vec<dim>& k) const;
  /// sigma(k) of the stabilisation (Pa m^(dim-2); 0 without it).
  double stabilisation(const Vec<dim>& k) const;
  std::size_t groups() const { return groups_.size(); }
  /// F_g = F (I - C_g) + C_g: the deformation that group g carries in the lattice at F.
  Mat<dim> group_deformation(std::size_t g, const Mat<dim>& F) const;
  /// A(F_g) for every group (3D storage, row i*3+J).
  std::vector<Tensor4<3>> tangents(const Material& material, const Mat<dim>& F) const;
  /// D(k) = sum_g A_g : B_g (+ sigma(k) I: B's entry after the groups' when there is one).
  static ComplexMat<dim> matrix(const std::vector<Tensor4<3>>& A,
                                const std::vector<ComplexMat<dim>>& B);
  ComplexMat<dim> matrix(const std::vector<Tensor4<3>>& A, const Vec<dim>& k) const {
    return matrix(A, moments(k));
  }

private:
  struct Point {
    double volume;
    std::vector<Vec<dim>> offset; // X_J - X_s
    std::vector<Vec<dim>> grad;   // g_J(X_s)
    std::size_t group;
    Vec<dim> X;                    // X_s
    std::vector<std::size_t> site; // J -> index of X_J in sites_
    std::vector<double> w;         // N_J(X_s) (stabilisation only)
    std::vector<Vec<dim>> d;       // X_J - X^h_s (stabilisation only)
    double stabilisation = 0.0;    // alpha G V_s / R0^2
  };
  void build(const DiscretisationSpec& spec, const Material& material);
  bool stabilised_ = false;
  std::vector<Point> points_;
  std::vector<Vec<dim>> sites_;  // the reference positions X_J the cell's stencils reach
  std::vector<Mat<dim>> groups_; // C_g
};

} // namespace mfstab
