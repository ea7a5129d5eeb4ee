// The right-hand side of the discrete equations of motion (paper eq. 5),
//   m_I u_I'' = f_ext,I - f_int,I,   m_I = rho0 V^0_I,
// with f_int from src/mfstab/internal_force.hpp (the routine the stability analysis linearises),
// boundary conditions and loads. Boundary conditions:
//   prescribed velocity  v_iI(t) = value * ramp(t) on a set of particles and one component
//                        (prescribed displacement rates; value 0 is a fixed or symmetry condition:
//                        a symmetry plane holds the normal component of the particles on it);
//   nodal load           f_ext,iI(t) = value * ramp(t) (a traction times each particle's tributary
//                        length or area);
//   periodic             through the model's periodic cell, whose deformation F_box is held fixed,
//                        or stretched at a constant rate: F_box(t) = F_box(0) + t dF_box/dt
//                        (set_cell_rate; then x_I = F_box(t) X_I with v_I = dF_box/dt X_I is a
//                        force-free motion, a steady homogeneous flow);
//   rigid wall           a frictionless plane x_c = position (RigidWall): penalty contact.
// ramp(t) = min(t / ramp_time, 1) (1 for ramp_time = 0).
// A history-dependent material (history_material.hpp) keeps its history here: committed (the
// last accepted step) and trial (of the last acceleration() call, from the committed one);
// accept_step() commits the trial.
#pragma once

#include "mfstab/internal_force.hpp"
#include "mfstab/second_order_system.hpp"

#include <string>
#include <vector>

namespace mfstab {

struct VelocityCondition {
  std::vector<int> particles;
  int component = 0;
  double value = 0.0;     // m/s
  double ramp_time = 0.0; // s
  double velocity(double t) const;
  double acceleration(double t) const;
};

struct NodalLoad {
  std::vector<int> particles;
  int component = 0;
  double value = 0.0;     // N per particle (N/m in 2D, N/m^2 in 1D: per unit out-of-plane size)
  double ramp_time = 0.0; // s
  double force(double t) const;
};

/// A rigid frictionless plane x_component = position; the body lies on the side where
/// side * (x_component - position) >= 0. Penalty contact: a particle that penetrates by
/// p = side * (position - x_component) > 0 feels the normal force k_I p, k_I = m_I omega^2 (N/m),
/// and nothing else (frictionless, and no force once it has left the wall: no sticking). Its
/// potential 1/2 k_I p^2 is part of the stored energy. With omega dt <= 1 the wall does not
/// lower the critical step noticeably; the penetration is about f_I / k_I.
struct RigidWall {
  int component = 0;
  double position = 0.0;  // m
  int side = 1;           // +1 or -1
  double frequency = 0.0; // omega, rad/s
  /// Penetration (m) of a particle at coordinate x_c (negative: clear of the wall).
  double penetration(double x_c) const { return side * (position - x_c); }
};

template <int dim>
class ParticleSystem : public SecondOrderSystem {
public:
  ParticleSystem(InternalForce<dim> force, double density, Mat<dim> cell_deformation);

  /// Threads for the force assembly (results are bit-identical for any number).
  void set_threads(int threads);
  int threads() const { return threads_; }

  void add_velocity_condition(VelocityCondition c);
  void add_load(NodalLoad l);
  /// Throws InvalidInput for a component outside 0..dim-1, side not +-1, frequency <= 0.
  void add_rigid_wall(RigidWall w);
  const std::vector<RigidWall>& walls() const { return walls_; }

  int size() const override { return static_cast<int>(force_.model().num_particles()) * dim; }
  /// Eq. 5: a_I = (f_ext,I - f_int,I) / (rho0 V^0_I) at positions x (m) and time t (s), in m/s^2,
  /// prescribed unknowns' accelerations following their velocity conditions.
  void acceleration(double t, const Eigen::VectorXd& x, Eigen::VectorXd& a) override;
  void constrain_velocity(double t, Eigen::VectorXd& v) override;
  /// Commits the trial history of the last acceleration() call (no-op without history).
  void accept_step() override;

  const InternalForce<dim>& force() const { return force_; }
  const Eigen::VectorXd& mass() const { return mass_; } // per unknown, kg m^(dim-3)
  const Mat<dim>& cell_deformation() const { return cell_deformation_; }
  /// Stretches the periodic cell at the constant rate dF_box/dt (1/s): F_box(t) = F_box(0) + t rate.
  void set_cell_rate(const Mat<dim>& rate) { cell_rate_ = rate; }
  const Mat<dim>& cell_rate() const { return cell_rate_; }
  /// 1 for each unknown whose velocity is prescribed.
  const std::vector<char>& prescribed() const { return prescribed_; }

  /// Stored energy (J m^(dim-3)) at the state of the last acceleration() call: sum_q V_q psi(F_q)
  /// for a hyperelastic material, sum_q V_q (psi^e + w^p) with history (elastic energy and
  /// plastic work), plus the walls' penalty energy and the stabilisation's energy.
  double stored_energy() const;
  /// Its parts: elastic (the hyperelastic psi, or psi^e), plastic work, walls (J m^(dim-3)).
  double elastic_energy() const;
  double plastic_work() const;
  double wall_energy() const { return wall_energy_; }
  /// The non-affine stabilisation's energy W_s (stabilisation.hpp; 0 when off).
  double stabilisation_energy() const;
  /// Total wall force on the body along each wall's normal (N), of the last acceleration() call.
  const std::vector<double>& wall_forces() const { return wall_force_; }
  /// Power of the external loads and of the reactions at prescribed velocities, (f_ext + R) . v,
  /// and of a stretched cell (cell_power), for the forces of the last acceleration() call.
  double external_power(const Eigen::VectorXd& v) const;
  /// The power of the cell's stretching, dW/dF_box : dF_box/dt at fixed positions (0 when the
  /// cell is held): sum_q V_q P_q : dF/dt - sum_I f_int,I . (dF/dt X_I), W (the Lagrangian kernel's
  /// stored energy) seen as W(w; F_box) with x_I = F_box X_I + w_I.
  double cell_power() const;
  /// F at every quadrature point, of the last acceleration() call (stresses follow from it).
  const std::vector<Mat<dim>>& quadrature_F() const { return F_q_; }
  /// The smallest principal stretch sqrt(min eig F^T F) over the quadrature points, of the last
  /// acceleration() call (1 at rest): the current spacing relative to the reference one.
  double smallest_stretch() const;
  /// P at every quadrature point, of the last acceleration() call.
  const std::vector<Mat<dim>>& quadrature_P() const { return P_q_; }
  /// History of the last acceleration() call (history_size() per quadrature point; empty without
  /// history) and the committed history it started from.
  const std::vector<double>& history() const { return trial_history_; }
  const std::vector<double>& committed_history() const { return committed_history_; }
  /// Replaces the committed history (from a checkpoint); throws InvalidInput on a size mismatch.
  void set_committed_history(const std::vector<double>& h);
  /// Equivalent plastic strain of quadrature point q in the last acceleration() call (0 without
  /// history).
  double equivalent_plastic_strain(std::size_t q) const;
  /// Configuration for flat positions.
  Configuration<dim> configuration(const Eigen::VectorXd& x) const;
  /// Flat positions x_I = F_box X_I.
  Eigen::VectorXd homogeneous_positions() const;

private:
  InternalForce<dim> force_;
  Mat<dim> cell_deformation_;
  Mat<dim> cell_rate_ = Mat<dim>::Zero();
  Eigen::VectorXd mass_;
  std::vector<VelocityCondition> velocity_;
  std::vector<NodalLoad> loads_;
  std::vector<char> prescribed_;
  Configuration<dim> cfg_;
  std::vector<Vec<dim>> f_int_;
  std::vector<Mat<dim>> F_q_, P_q_;
  std::vector<double> committed_history_, trial_history_;
  std::vector<RigidWall> walls_;
  std::vector<double> wall_force_;
  double wall_energy_ = 0.0;
  AssemblyWorkspace<dim> workspace_;
  int threads_ = 1;
  Eigen::VectorXd f_ext_, f_wall_, reaction_;
};

extern template class ParticleSystem<1>;
extern template class ParticleSystem<2>;
extern template class ParticleSystem<3>;

} // namespace mfstab
