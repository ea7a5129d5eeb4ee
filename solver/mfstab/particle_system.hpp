// The right-hand side of the discrete equations of motion (paper eq. 5),
//   m_I u_I'' = f_ext,I - f_int,I,   m_I = rho0 V^0_I,
// with f_int from src/mfstab/internal_force.hpp (the routine the stability analysis linearises),
// boundary conditions and loads. Boundary conditions:
//   prescribed velocity  v_iI(t) = value * ramp(t) on a set of particles and one component
//                        (prescribed displacement rates; value 0 is a fixed or symmetry condition:
//                        a symmetry plane holds the normal component of the particles on it);
//   nodal load           f_ext,iI(t) = value * ramp(t) (a traction times each particle's tributary
//                        length or area);
//   periodic             through the model's periodic cell, whose deformation F_box is held fixed.
// ramp(t) = min(t / ramp_time, 1) (1 for ramp_time = 0).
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

template <int dim>
class ParticleSystem : public SecondOrderSystem {
public:
  ParticleSystem(InternalForce<dim> force, double density, Mat<dim> cell_deformation);

  /// Threads for the force assembly (results are bit-identical for any number).
  void set_threads(int threads);
  int threads() const { return threads_; }

  void add_velocity_condition(VelocityCondition c);
  void add_load(NodalLoad l);

  int size() const override { return static_cast<int>(force_.model().num_particles()) * dim; }
  /// Eq. 5: a_I = (f_ext,I - f_int,I) / (rho0 V^0_I) at positions x (m) and time t (s), in m/s^2,
  /// prescribed unknowns' accelerations following their velocity conditions.
  void acceleration(double t, const Eigen::VectorXd& x, Eigen::VectorXd& a) override;
  void constrain_velocity(double t, Eigen::VectorXd& v) override;

  const InternalForce<dim>& force() const { return force_; }
  const Eigen::VectorXd& mass() const { return mass_; } // per unknown, kg m^(dim-3)
  const Mat<dim>& cell_deformation() const { return cell_deformation_; }
  /// 1 for each unknown whose velocity is prescribed.
  const std::vector<char>& prescribed() const { return prescribed_; }

  /// Stored energy sum_q V_q psi(F_q) (J m^(dim-3)) at the state of the last acceleration() call.
  double stored_energy() const;
  /// Power of the external loads and of the reactions at prescribed velocities, (f_ext + R) . v,
  /// for the forces of the last acceleration() call.
  double external_power(const Eigen::VectorXd& v) const;
  /// F at every quadrature point, of the last acceleration() call (stresses follow from it).
  const std::vector<Mat<dim>>& quadrature_F() const { return F_q_; }
  /// Configuration for flat positions.
  Configuration<dim> configuration(const Eigen::VectorXd& x) const;
  /// Flat positions x_I = F_box X_I.
  Eigen::VectorXd homogeneous_positions() const;

private:
  InternalForce<dim> force_;
  Mat<dim> cell_deformation_;
  Eigen::VectorXd mass_;
  std::vector<VelocityCondition> velocity_;
  std::vector<NodalLoad> loads_;
  std::vector<char> prescribed_;
  Configuration<dim> cfg_;
  std::vector<Vec<dim>> f_int_;
  std::vector<Mat<dim>> F_q_;
  AssemblyWorkspace<dim> workspace_;
  int threads_ = 1;
  Eigen::VectorXd f_ext_, reaction_;
};

extern template class ParticleSystem<1>;
extern template class ParticleSystem<2>;
extern template class ParticleSystem<3>;

} // namespace mfstab
