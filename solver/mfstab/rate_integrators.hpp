// The integrators of src/mfstab/rate_integration.hpp (which states their equations) on a
// FirstOrderSystem: PySPH's EPEC midpoint rule and the kick-drift-kick leapfrog form.
#pragma once

#include "mfstab/first_order_system.hpp"
#include "mfstab/rate_integration.hpp"

namespace mfstab {

struct RateState {
  long step = 0;
  double t = 0.0;           // s
  Eigen::VectorXd y;        // the unknowns
  Eigen::VectorXd kick;     // leapfrog: a_n, the last kick rate (all unknowns; kicked ones used)
  Eigen::VectorXd estimate; // leapfrog: v*_n (all unknowns; kicked ones used)
};

/// y_{n+1/2} = y_n + dt/2 F(y_n), y_{n+1} = y_n + dt F(y_{n+1/2}), after_stage after each stage.
class Epec {
public:
  explicit Epec(double dt);
  double dt() const { return dt_; }
  void advance(FirstOrderSystem& system, RateState& s) const;

private:
  double dt_;
};

/// Kick-drift-kick with the velocity estimate v* (rate_integration.hpp).
class RateLeapfrog {
public:
  RateLeapfrog(double dt, VelocityEstimate estimate);
  double dt() const { return dt_; }
  /// v*_0 = v_0 and a_0 = F_v(y_0), for a state holding y_0.
  void start(FirstOrderSystem& system, RateState& s) const;
  void advance(FirstOrderSystem& system, RateState& s) const;

private:
  double dt_;
  VelocityEstimate estimate_;
};

} // namespace mfstab
