// The critical time step of an explicit integrator from the analysis' roots, one rule per family.
// Every rule takes plain numbers (rad/s, 1/s, dimensionless), so that any scheme's analysis can
// feed it: the Xiao-Yang dispersion D(k) (stability.hpp: omega = sqrt(mu / (rho0 V0))), the
// rate-form Jacobian J(k) (rate_stability.hpp: its roots lambda), or a preset's own operator.
//
// Leapfrog family (central difference, kick-drift-kick / velocity Verlet, position Verlet) on
// M u'' + K u = 0, per mode u ~ g^n: g^2 - (2 - (omega dt)^2) g + 1 = 0, |g| = 1 iff omega dt <= 2:
//   dt_crit = 2 / omega_max                                                     (s)
// with omega_max (rad/s) the largest omega over the Brillouin zone (textbook; Belytschko, Liu &
// Moran 2000, section 6.3). With a modal damping ratio xi, u'' + 2 xi omega u' + omega^2 u = 0, and
// the damping force taken at the lagged velocity (x_n - x_{n-1}) / dt (v_{n-1/2}, explicit):
//   g^2 + (Omega^2 + 2 xi Omega - 2) g + (1 - 2 xi Omega) = 0,   Omega = omega dt,
// whose root g = -1 at Omega = 2 (sqrt(1 + xi^2) - xi) bounds the stable range:
//   dt_crit = (2 / omega) (sqrt(1 + xi^2) - xi)                                 (s)
// least over the modes. With LAMMPS smd's extrapolated velocity v*_n = v_{n-1/2} + dt/2 a_{n-1}
// = (3 v_{n-1/2} - v_{n-3/2}) / 2 (rate_integration.hpp), the mode x_n = (-1)^n has v*_n = 4 (-1)^n
// / dt instead of 2 (-1)^n / dt, so the damping counts twice: Omega^2 + 8 xi Omega - 4 = 0,
//   dt_crit = (2 / omega) (sqrt(1 + 4 xi^2) - 2 xi)                             (s)
// (24 % below the lagged limit at xi = 0.3). Precondition: modal damping (C and K share their
// eigenvectors, so each mode is one scalar oscillator) and one of these two velocities; where C
// and K do not commute, the amplification matrix of amplification.hpp is the general path.
// A root of lambda^2 + 2 xi omega lambda + omega^2 = 0 gives omega = |lambda|, xi = -Re(lambda)
// / |lambda| (underdamped); an overdamped pair (both roots real) is given as its two real roots.
//
// Explicit Runge-Kutta of order p on y' = J y (EPEC, PySPH's midpoint rule: p = 2; classical RK4:
// p = 4; no RK4 integrator exists in solver/ yet, so p = 4 is the analysis' alone), per root lambda
// of J(k): y^ -> P(z) y^, z = lambda dt, P(z) = sum_{j=0..p} z^j / j!. The mode's critical step is
// the smallest s > 0 on the ray z = s lambda / |lambda| with
//   |P(z)|^2 = (1 + tolerance)^2,   dt_crit(lambda) = s / |lambda|                 (s)
// (a real polynomial of degree 2p in s, solved through its companion matrix); the scheme's is the
// least over the roots. A root with Re(lambda) > 0 grows for every dt (the semi-discrete
// instability), and so, for p = 2, does an undamped one beyond the tolerance, since
// |P(i w)|^2 = 1 + w^4 / 4.
//
//   const double dt = leapfrog_critical_step(result.max_omega);           // stability.hpp
//   const ModeStep e = runge_kutta_critical_step(roots, 2, 1e-8);          // rate_roots
#pragma once

#include "mfstab/rate_integration.hpp"

#include <complex>
#include <vector>

namespace mfstab {

/// 2 / omega_max (s); omega_max (rad/s) > 0 and finite, else InvalidInput naming it.
double leapfrog_critical_step(double omega_max);

/// One scalar damped oscillator, u'' + 2 xi omega u' + omega^2 u = 0.
struct DampedMode {
  double omega = 0.0; // rad/s, > 0
  double xi = 0.0;    // damping ratio, >= 0
};

/// The mode of a root lambda (1/s) of lambda^2 + 2 xi omega lambda + omega^2 = 0: omega = |lambda|,
/// xi = -Re(lambda) / |lambda| (in [0, 1] for an underdamped pair). InvalidInput for lambda = 0 or
/// Re(lambda) > 0 (a growing mode has no stable step).
DampedMode damped_mode(std::complex<double> lambda);

/// The leapfrog's limit of one mode (s): (2 / omega)(sqrt(1 + xi^2) - xi) with the damping at
/// the lagged velocity (VelocityEstimate::half_step), (2 / omega)(sqrt(1 + 4 xi^2) - 2 xi) at the
/// extrapolated one.
double damped_leapfrog_critical_step(const DampedMode& mode,
                                     VelocityEstimate velocity = VelocityEstimate::half_step);
/// The least over the modes (s); InvalidInput when there are none.
double damped_leapfrog_critical_step(const std::vector<DampedMode>& modes,
                                     VelocityEstimate velocity = VelocityEstimate::half_step);

/// P(z) = sum_{j=0..order} z^j / j!, the amplification of one explicit Runge-Kutta step of that
/// order (order 1 to 4: one stage per order).
std::complex<double> runge_kutta_amplification(std::complex<double> z, int order);

struct ModeStep {
  double critical_dt = 0.0;                   // s; 0 when unstable_for_every_dt
  bool unstable_for_every_dt = false;         // a root with no stable step
  std::complex<double> lambda_critical = 0.0; // the root that sets the step (or that grows), 1/s
};

/// The least mode critical step over the roots (1/s) of J(k) for the Runge-Kutta step of `order`
/// (2: EPEC, 4: RK4), |P| <= 1 + tolerance; roots with |lambda| <= rest_fraction max|lambda| are
/// rest roots (zero to round-off) and left out. InvalidInput for no roots, all of them at rest, an
/// order outside 1..4, or a tolerance outside (0, 1).
ModeStep runge_kutta_critical_step(const std::vector<std::complex<double>>& roots, int order,
                                   double tolerance = 1e-8, double rest_fraction = 1e-8);

} // namespace mfstab
