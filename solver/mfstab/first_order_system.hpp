// What the rate integrators see: y' = F(t, y) on a flat vector, beside second_order_system.hpp.
//
// The integrators (rate_integrators.hpp) know nothing of particles or materials: they call rate(),
// after_stage() (PySPH's update_domain: periodic positions wrapped into the box) and, for the
// leapfrog form, kicked() (which unknowns are velocities).
#pragma once

#include <Eigen/Dense>

#include <vector>

namespace mfstab {

class FirstOrderSystem {
public:
  virtual ~FirstOrderSystem() = default;
  /// Number of unknowns.
  virtual int size() const = 0;
  /// dy/dt at (t, y).
  virtual void rate(double t, const Eigen::VectorXd& y, Eigen::VectorXd& dydt) = 0;
  /// Called on every state an integrator stage produces (a no-op by default).
  virtual void after_stage(Eigen::VectorXd& y) { (void)y; }
  /// Per unknown: kicked by the leapfrog form (a velocity), or drifted.
  virtual std::vector<bool> kicked() const = 0;
};

} // namespace mfstab
