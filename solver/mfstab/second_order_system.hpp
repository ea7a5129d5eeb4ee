// What the time integrator sees: M u'' = f(t, x), with some velocities prescribed.
//
// The integrator knows nothing of particles, kernels or materials (MFEM's TimeDependentOperator
// habit): it calls acceleration() and constrain_velocity() on flat vectors of size().
#pragma once

#include <Eigen/Dense>

namespace mfstab {

class SecondOrderSystem {
public:
  virtual ~SecondOrderSystem() = default;
  /// Number of unknowns (particles x dimension).
  virtual int size() const = 0;
  /// a = M^-1 (f_ext(t) - f_int(x)) for the free unknowns; prescribed ones get their prescribed
  /// acceleration.
  virtual void acceleration(double t, const Eigen::VectorXd& x, Eigen::VectorXd& a) = 0;
  /// Overwrites prescribed velocity components with their value at time t.
  virtual void constrain_velocity(double t, Eigen::VectorXd& v) = 0;
  /// The state of the last acceleration() call is accepted as the new step: a system with
  /// internal state (history variables) commits it here. The caller (the run loop) calls it once
  /// per accepted step; evaluations between two calls never change the committed state.
  virtual void accept_step() {}
};

} // namespace mfstab
