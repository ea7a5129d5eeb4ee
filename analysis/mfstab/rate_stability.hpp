// Verdict on a first-order system y' = F(y) about a uniform lattice state, from the eigenvalues
// lambda of its Bloch Jacobian J(k) (rate_jacobian.hpp) over the Brillouin zone: a plane wave
// grows like exp(Re(lambda) t). Viscous and other velocity-dependent terms are inside J: the
// first-order problem is solved as such (LAPACK zgeev of the m x m J(k)), no per-branch shortcut.
//
// Sampling: xi_i = i/n on the reduced zone (-1, 1]^dim (k = pi B^-T xi, B the lattice's cell
// vectors), its boundary included; only the half xi_dim >= 0, because J(-k) = conj J(k) has the
// conjugate eigenvalues (the same as stability.hpp's sampling, in reduced coordinates). When some
// sample grows, a compass search from the fastest one (steps from 1/n down to 1e-2/n) refines the
// growth rate and its wave vector.
//
// Tolerance (physical, as stability.hpp's): eigenvalues are measured against the small-strain
// shear frequency at that wave number, s(k) = c_ref |k| (c_ref = reference_speed, m/s; the
// rate-form SPH takes c_T = sqrt(G / rho_ref)). With the default zero_tolerance 1e-6:
//   unstable  some k has Re(lambda) > zero_tolerance s(k): growth rate max Re(lambda) (1/s);
//   neutral   otherwise, if some k != 0 has more roots with |lambda| <= zero_tolerance s(k) than
//             the operator's rest roots (BlochOperator::rest_roots): a zero-energy mode;
//   stable    otherwise (undamped oscillations, Re(lambda) = 0, count as stable here: an
//             integrator's own weak growth is the time step's business, amplification.hpp).
// The verdict vocabulary is stability.hpp's (Verdict); degenerate is the caller's, when the
// operator cannot be formed.
#pragma once

#include "mfstab/rate_jacobian.hpp"
#include "mfstab/stability.hpp"

#include <complex>
#include <vector>

namespace mfstab {

struct RateStabilityOptions {
  int k_samples = 16;           // per half axis of the reduced zone (n above)
  double zero_tolerance = 1e-6; // on lambda / s(k)
  bool refine = true;
  void validate() const;
};

/// The reduced wave vectors sampled: xi_i = i/n, the half xi_dim >= 0 of (-1, 1]^dim, xi != 0.
template <int dim>
std::vector<Vec<dim>> reduced_zone_samples(int n);

/// The reduced wave vectors of a periodic patch of `cells` lattice cells per direction, the half
/// xi_dim >= 0 without 0: xi_i = 2 j / cells. Its modes are exactly these plane waves and their
/// conjugates (and k = 0).
template <int dim>
std::vector<Vec<dim>> patch_zone_samples(int cells);

/// Eigenvalues of J(xi) (1/s), with the eigenvectors as columns of *vectors when asked.
template <int dim>
std::vector<std::complex<double>> rate_roots(const BlochOperator<dim>& op, const Vec<dim>& xi,
                                             ComplexDynMat* vectors = nullptr);

template <int dim>
struct RateStabilityResult {
  Verdict verdict = Verdict::stable;
  double growth_rate = 0.0;                // max Re(lambda) over the sampled and refined zone (1/s)
  double normalised_growth = 0.0;          // max Re(lambda) / s(k)
  Vec<dim> xi_critical = Vec<dim>::Zero(); // where the growth is largest (reduced)
  Vec<dim> k_critical = Vec<dim>::Zero();  // the same (rad/m)
  std::complex<double> lambda_critical;    // its root (1/s)
  Eigen::VectorXcd mode;                   // its eigenvector (m components)
  double max_abs_lambda = 0.0;             // max |lambda| over the samples (1/s)
  Vec<dim> xi_zero_energy = Vec<dim>::Zero(); // a k with a zero-energy mode (neutral)
  int evaluations = 0;
};

/// The verdict over the zone; reference_speed = c_ref of the tolerance (m/s).
template <int dim>
RateStabilityResult<dim> analyse_rates(const BlochOperator<dim>& op, double reference_speed,
                                       const RateStabilityOptions& options = {});

} // namespace mfstab
