// The two time integrators of first-order (rate-form) systems y' = F(y), specified once: the
// solver runs them (solver/mfstab/rate_integrators.hpp), the analysis forms their amplification
// matrices on the linearised system (analysis/mfstab/amplification.hpp), and a test proves the two
// equal.
//
// EPEC, PySPH's EPECIntegrator with SolidMechStep (pysph/sph/integrator.py; SCHEME.md section 6):
// the explicit midpoint rule, every unknown integrated at both stages,
//   y_{n+1/2} = y_n + dt/2 F(y_n),   y_{n+1} = y_n + dt F(y_{n+1/2})
// (periodic positions wrapped after each stage), amplification G = I + dt J + dt^2 J^2 / 2.
//
// Leapfrog form (kick-drift-kick, velocity Verlet), the unknowns split into the kicked ones
// (velocities v) and the drifted ones (q: positions, and here density and stress), with a velocity
// estimate v* at which the closing kick's rate is evaluated:
//   v_{n+1/2} = v_n + dt/2 a_n,                   a_n = F_v(q_n, v*_n)   (kept from the last step)
//   q_{n+1}   = q_n + dt F_q(q_n, v_{n+1/2})      (drift at the half-step velocity)
//   v*_{n+1}  = v_{n+1/2}                        (half_step: central differences)
//             = v_{n+1/2} + dt/2 a_n              (extrapolated: LAMMPS smd's vest,
//                                                  fix_smd_integrate_ulsph.cpp)
//   a_{n+1}   = F_v(q_{n+1}, v*_{n+1}),   v_{n+1} = v_{n+1/2} + dt/2 a_{n+1}
// with v*_0 = v_0. For an undamped mechanical system this is central differences, stable for
// omega dt <= 2; with the half-step estimate a damping force -2 xi omega v is taken at v_{n+1/2}
// and the limit is (2/omega)(sqrt(1 + xi^2) - xi) (Belytschko, Liu & Moran 2000). LAMMPS's
// ulsph advances its stress inside the force evaluation with v*_{n+1}; this form drifts density
// and stress with x, at the half-step velocity.
#pragma once

#include <string>

namespace mfstab {

enum class RateIntegrator { epec, leapfrog };
enum class VelocityEstimate { half_step, extrapolated };

inline std::string to_string(RateIntegrator i) {
  return i == RateIntegrator::epec ? "epec" : "leapfrog";
}
inline std::string to_string(VelocityEstimate e) {
  return e == VelocityEstimate::half_step ? "half-step" : "extrapolated";
}

} // namespace mfstab
