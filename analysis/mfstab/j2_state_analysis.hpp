// The stability of a J2 plastic state (j2_point.hpp): the discretisation linearised with the
// consistent tangent of the solver's return (plastic loading) and with the elastic tangent at the
// same b^e (elastic unloading), history frozen; beside each, the material's own verdict from the
// acoustic tensor of that tangent (exact_state; for loading, the localisation criterion
// det Q(n) > 0 of Rice 1976 in its strong-ellipticity form min_n n.Q(n).n > 0).
//
// Precondition (require_history_carrying): every quadrature point of the lattice cell carries F,
// so that the one history given for F is each point's (corrected gradients; the Shepard and SPH ones
// give F_q != F, whose history would differ point by point).
//   const J2StateVerdicts<2> v = analyse_j2_state<2>(spec, copper, F, history, options);
#pragma once

#include "mfstab/j2_point.hpp"
#include "mfstab/stability.hpp"

#include <optional>
#include <string>

namespace mfstab {

template <int dim>
struct J2StateVerdicts {
  J2PointPair pair;                    // the two materials, the solver's update, f / sigma_y
  StateResult<dim> loading, unloading; // the method's verdicts
  StateResult<dim> loading_material, unloading_material; // the material's (acoustic tensor)
};

/// InvalidInput naming the scheme and the point unless every quadrature point of the cell carries
/// F (to 1e-10 relative).
template <int dim>
void require_history_carrying(const DiscretisationSpec& spec, const Material& material,
                              const Mat<dim>& F);

/// The committed history at F (3D) as a user gives it: eps_p with C^p^-1 or b^e = F C^p^-1 F^T
/// (at most one; both: InvalidInput naming them as metric_name and elastic_name spell them), or
/// virgin (C^p^-1 = I). Checked against F (require_j2_history, j2_history_from_elastic).
J2State given_j2_history(const Mat3& F, double eps_p, const std::optional<Mat3>& plastic_metric,
                         const std::optional<Mat3>& elastic_left_cauchy_green,
                         const std::string& metric_name, const std::string& elastic_name);

/// Both verdicts at F (dim x dim, embedded in 3D as the force does) with committed history h.
/// Throws InvalidInput for a history that does not match F (require_j2_history) or a scheme that
/// cannot carry it.
template <int dim>
J2StateVerdicts<dim> analyse_j2_state(const DiscretisationSpec& spec, const J2Plasticity& m,
                                      const Mat<dim>& F, const J2State& h,
                                      const StabilityOptions& options);

/// The same through a prebuilt analyser of the discretisation (the audit's many states: built once
/// with a J2Point of m, whose shear modulus every state shares, so the closed form's moments are
/// reused). Checks the history against F; the scheme's check (require_history_carrying) is the
/// caller's, once per scheme.
template <int dim>
J2StateVerdicts<dim> analyse_j2_state(const StateAnalyser<dim>& analyser, const J2Plasticity& m,
                                      const Mat<dim>& F, const J2State& h, double zero_tolerance);

} // namespace mfstab
