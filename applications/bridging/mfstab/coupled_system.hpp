// Systems coupled by linear displacement constraints, behind the same integrator interface
// (second_order_system.hpp): the bridging-domain method of Xiao & Belytschko 2004 (paper section
// 3.2, eq. 16-18) and the handshake comparator are both this class with different parts, weights
// and constraint rows.
//
// Unknowns: the parts' flat positions one after the other, x = [x_1; x_2; ...], with their
// (weighted) masses M (eq. 16: beta m_a for atoms, (1 - beta) M_J for particles, each floored).
// Constraints, one row per constrained component (eq. 17, displacement form, u = x - X):
//   g = G (x - X) = 0,     e.g. g_a = sum_J w_J(X_a) u_J - d_a for an atom a in the overlap.
// Equations of motion from the Lagrangian H_L = H + lambda^T g (eq. 18):
//   M x'' = f(x) - G^T lambda.
// The explicit algorithm (Xiao & Belytschko 2004): the parts' leapfrog gives trial velocities v*
// without constraint forces; the multipliers (times the step) follow from
//   A mu = G v* - r,    A = G M^-1 G^T        (consistent), or
//   A_aa = sum_b A_ab                          (row-sum lumped: a pointwise, explicit solve),
// and the velocities are corrected, v = v* - M^-1 G^T mu. With the consistent matrix G v = r
// exactly afterwards. r = 0 is the velocity-level constraint; the displacement-level correction
// (an option) sets, at the half step before the leapfrog's drift, r = -g(x_n)/dt, so that the
// drift x_{n+1} = x_n + dt v lands on g(x_{n+1}) = 0 (the same as projecting the displacements
// after the drift). For linear constraints and the consistent matrix this is RATTLE: the coupled
// leapfrog stays a symplectic, second-order leapfrog on the constraint manifold.
//
// The leapfrog (leapfrog.hpp) calls constrain_velocity(t_n + dt/2) after the first half kick and
// constrain_velocity(t_{n+1}) after acceleration(t_{n+1}); a call at the time of the last
// acceleration() is the end-of-step (velocity-level) correction, any other is the half step, whose
// drift is dt = 2 (t - t_last).
//
// Constraint rows must not touch unknowns a part holds fixed. Units: those of the parts.
//
// Example:
//   CoupledSystem c({&particles, &atoms}, {particles.mass(), atom_masses}, rows, X, options);
//   Leapfrog(dt).advance(c, state);   // c.displacement_residual(state.x) stays at round-off
#pragma once

#include "mfstab/enum_names.hpp"
#include "mfstab/second_order_system.hpp"

#include <Eigen/Sparse>

#include <array>
#include <string>
#include <vector>

namespace mfstab {

/// One constraint: sum_k coefficient[k] u(index[k]) = 0 over the coupled unknowns.
struct ConstraintRow {
  std::vector<int> index;
  std::vector<double> coefficient;
};

enum class MultiplierMatrix { consistent, lumped };
constexpr std::array<EnumName<MultiplierMatrix>, 2> names_of(MultiplierMatrix) {
  return {{{MultiplierMatrix::consistent, "consistent"}, {MultiplierMatrix::lumped, "lumped"}}};
}

struct CouplingOptions {
  MultiplierMatrix matrix = MultiplierMatrix::lumped;
  bool displacement_correction = false;
};

class CoupledSystem : public SecondOrderSystem {
public:
  /// parts: the systems (not owned, must outlive this); masses: each part's mass per unknown;
  /// reference: X of all unknowns (for u = x - X). Throws InvalidInput for indices out of range
  /// or a singular multiplier matrix.
  CoupledSystem(std::vector<SecondOrderSystem*> parts, std::vector<Eigen::VectorXd> masses,
                std::vector<ConstraintRow> rows, Eigen::VectorXd reference,
                CouplingOptions options);

  int size() const override { return size_; }
  /// Each part's acceleration on its segment; no constraint forces (those enter as velocity
  /// corrections).
  void acceleration(double t, const Eigen::VectorXd& x, Eigen::VectorXd& a) override;
  /// The parts' own velocity conditions, then the multiplier correction above.
  void constrain_velocity(double t, Eigen::VectorXd& v) override;

  /// First unknown of part p in the coupled vector.
  int offset(int p) const { return offset_[p]; }
  int num_constraints() const { return static_cast<int>(rows_.size()); }
  const Eigen::VectorXd& mass() const { return mass_; }
  /// g = G (x - X), and G v.
  Eigen::VectorXd displacement_residual(const Eigen::VectorXd& x) const;
  Eigen::VectorXd velocity_residual(const Eigen::VectorXd& v) const;
  /// The multipliers mu (= dt/2 lambda, momentum) of the last correction.
  const Eigen::VectorXd& multipliers() const { return mu_; }
  const CouplingOptions& options() const { return options_; }

private:
  std::vector<SecondOrderSystem*> parts_;
  std::vector<int> offset_;
  int size_ = 0;
  Eigen::VectorXd mass_, reference_;
  std::vector<ConstraintRow> rows_;
  CouplingOptions options_;
  // G restricted to the columns it touches: G_c (rows x columns), the columns' unknowns.
  std::vector<int> column_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> Gc_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> GcT_;
  Eigen::VectorXd minv_c_;
  Eigen::LLT<Eigen::MatrixXd> consistent_;
  Eigen::VectorXd lumped_;
  Eigen::VectorXd mu_, x_last_, seg_x_, seg_a_, seg_v_;
  double t_last_ = 0.0;
  bool have_x_ = false;
};

} // namespace mfstab
