// Explicit central-difference (leapfrog) integration, in its kick-drift-kick form:
//   v_{n+1/2} = v_n + dt/2 a_n,   x_{n+1} = x_n + dt v_{n+1/2},
//   a_{n+1} = a(t_{n+1}, x_{n+1}),  v_{n+1} = v_{n+1/2} + dt/2 a_{n+1}
// which is the same trajectory as the central difference m (x_{n+1} - 2 x_n + x_{n-1})/dt^2 = f_n.
// Second order; stable for omega_max dt <= 2 (omega_max the largest frequency of the linearised
// system).
#pragma once

#include "mfstab/second_order_system.hpp"

namespace mfstab {

struct LeapfrogState {
  long step = 0;
  double t = 0.0;          // s
  Eigen::VectorXd x, v, a; // m, m/s, m/s^2
};

class Leapfrog {
public:
  explicit Leapfrog(double dt);
  double dt() const { return dt_; }
  /// Applies the velocity constraints and computes a_0 for a state holding x_0 and v_0.
  void start(SecondOrderSystem& system, LeapfrogState& s) const;
  /// One step n -> n + 1.
  void advance(SecondOrderSystem& system, LeapfrogState& s) const;
  /// One step of length dt (s) instead of dt(): t_{n+1} = t_n + dt (a variable step).
  void advance(SecondOrderSystem& system, LeapfrogState& s, double dt) const;

private:
  double dt_;
};

} // namespace mfstab
