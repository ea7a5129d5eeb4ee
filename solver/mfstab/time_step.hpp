// The critical time step of the central-difference scheme, dt_crit = 2 / omega_max.
//
// omega_max^2 is the largest |eigenvalue| of M^-1 K, K = d f_int / d x, found by power iteration on
// the assembled operator, whose products are central differences of the accelerations,
// M^-1 K w ~ -(a(x + e w) - a(x - e w)) / (2 e). Prescribed unknowns are held (their rows are
// zero). A CFL estimate dt_cfl = h / c_p with the small-strain P-wave speed c_p = sqrt((lambda + 2
// mu)/rho0) is reported beside it.
#pragma once

#include "mfstab/particle_system.hpp"

namespace mfstab {

struct TimeStepEstimate {
  double omega_max = 0.0;   // rad/s
  double dt_critical = 0.0; // 2 / omega_max, s
  double dt_cfl = 0.0;      // h / c_p, s
  int iterations = 0;
};

/// Power iteration at positions x (seeded start vector, at most `max_iterations`, relative change
/// of the estimate below 1e-6 ends it).
template <int dim>
TimeStepEstimate estimate_time_step(ParticleSystem<dim>& system, const Eigen::VectorXd& x,
                                    double density, int max_iterations = 300);

} // namespace mfstab
