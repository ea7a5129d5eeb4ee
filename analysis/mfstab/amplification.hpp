// The time integrators of src/mfstab/rate_integration.hpp on the linearised system, per plane
// wave: y^_{n+1} = G(k) y^_n, and the critical time step.
//
//   EPEC       G = I + dt J + dt^2 J^2 / 2 (J = J(k), rate_jacobian.hpp): its eigenvalues are
//              g = 1 + z + z^2/2 at z = lambda dt, so rho(G) comes from the roots of J. An undamped
//              mode (z = i omega dt) has |g|^2 = 1 + (omega dt)^4 / 4 > 1: EPEC grows it for every
//              dt, and only damping makes a state stable under it.
//   leapfrog   the kick-drift-kick form with its velocity estimate; G acts on the extended state
//              (y^, v*^) of m + (number of kicked unknowns) components, since the closing kick of
//              step n is evaluated at v*_n; formed here by composing the step's linear maps.
//
// The critical time step is the largest dt below which the spectral radius rho(G) <= 1 + tolerance
// at every sampled wave vector (tolerance 1e-8 per step by default: round-off, and growth below
// e^0.01 over a million steps). It is found by a geometric scan in dt (factor 2 up to
// 1e-2 / max|lambda|, then 1.02, from 1e-6 / max|lambda|) and bisection of the first crossing to a
// relative 1e-7. No step exists (unstable_for_every_dt) when a root grows (Re(lambda) > 1e-8
// |lambda|: the semi-discrete instability, rate_stability.hpp), or for EPEC when a root is an
// undamped oscillation (Re(lambda) >= -1e-8 |lambda|, Im(lambda) != 0); roots below 1e-8
// max|lambda| are the rest roots, zero to round-off, and left out of both tests.
#pragma once

#include "mfstab/rate_integration.hpp"
#include "mfstab/rate_jacobian.hpp"

#include <vector>

namespace mfstab {

/// G of one EPEC step, I + dt J + dt^2 J^2 / 2.
ComplexDynMat epec_amplification(const ComplexDynMat& J, double dt);
/// G of one leapfrog step on the extended state (y, v*): rows and columns 0..m-1 are y, then v*
/// for each kicked unknown in order. kicked.size() = J.rows().
ComplexDynMat leapfrog_amplification(const ComplexDynMat& J, const std::vector<bool>& kicked,
                                     double dt, VelocityEstimate estimate);
/// max |eigenvalue|.
double spectral_radius(const ComplexDynMat& G);
/// rho(G) of one step of `integrator` at J (EPEC from the roots of J).
double step_spectral_radius(const ComplexDynMat& J, const std::vector<bool>& kicked, double dt,
                            RateIntegrator integrator, VelocityEstimate estimate);

struct TimeStepOptions {
  RateIntegrator integrator = RateIntegrator::epec;
  VelocityEstimate estimate = VelocityEstimate::extrapolated; // leapfrog only
  double tolerance = 1e-8;                                    // on rho(G) - 1 per step
};

template <int dim>
struct TimeStepLimit {
  double critical_dt = 0.0;                // s; 0 when unstable_for_every_dt
  bool unstable_for_every_dt = false;      // no dt gives rho(G) <= 1 + tolerance everywhere
  double max_abs_lambda = 0.0;             // max |lambda| over the samples (1/s)
  Vec<dim> xi_critical = Vec<dim>::Zero(); // the sample that first exceeds 1 + tolerance
  double smallest_dt_tried = 0.0;          // s: for unstable_for_every_dt, rho(G) > 1 there already
};

/// The critical time step over the samples (reduced wave vectors) of the Bloch operator.
template <int dim>
TimeStepLimit<dim> critical_time_step(const BlochOperator<dim>& op,
                                      const std::vector<Vec<dim>>& samples,
                                      const TimeStepOptions& options = {});

} // namespace mfstab
