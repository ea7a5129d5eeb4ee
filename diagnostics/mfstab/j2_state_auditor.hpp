// The audit of a J2 run's states: every quadrature point's OWN plastic state, as the frames store it
// (F_n+1 with the committed history h_n+1 = (C^p^-1, eps_p) of the same step), through the run's
// discretisation linearised with the consistent tangent of the solver's return map, history frozen
// (analyse_j2_state, analysis/mfstab/j2_state_analysis.hpp; the solver's own j2_update).
//
// The verdict of a point is that of its solver branch: plastic loading (the consistent tangent)
// when its trial state is on or beyond the yield surface, f = q_tr - sigma_y(eps_p) >= -1e-8
// sigma_y (every point that yielded in the step that wrote the frame), else elastic (Hencky at
// b^e). Beside it the material's own verdict: the acoustic tensor of the same tangent (for plastic
// loading the localisation criterion, min_N N.Q(N).N > 0).
//
// Clustering: the key is F, C^p^-1 and eps_p rounded to multiples of `tolerance`, and whether the
// point is plastically loading. Unlike the elastic audit (state_auditor.hpp) the cluster is
// analysed at its FIRST point (in frame order, then point order) with that point's exact state,
// not at the rounded centre: a rounded history is no longer isochoric (det C^p = 1) and a rounded
// F moves the trial stress off the yield surface by up to ~G tolerance (43 MPa per 1e-3 in copper
// against sigma_y = 400 MPa). Every other point of the cluster is within `tolerance` of it in each
// entry and on the same branch. Not cached on disk (the elastic audit's cache is keyed by F only).
//
// Precondition: every quadrature point of the run's lattice carries F (require_history_carrying:
// Lagrangian or Eulerian kernel with corrected gradients); else InvalidInput, which the CLI turns
// into exit 2.
//
//   J2StateAuditor<3> a(spec, copper, options);
//   std::vector<int> c = a.audit(F, history);    // cluster of each point
//   bool bad = a.state(c[0]).method_only_unstable();
#pragma once

#include "mfstab/j2_plasticity.hpp"
#include "mfstab/state_auditor.hpp"

#include <array>
#include <map>
#include <vector>

namespace mfstab {

/// One cluster's representative: its first point's exact state.
struct J2AuditedPoint {
  Mat3 F = Mat3::Identity(); // embedded in 3D
  J2State history;           // committed h_n+1 at F
};

template <int dim>
class J2StateAuditor {
public:
  /// Throws InvalidInput for a scheme whose points do not all carry F, or a dimension other than 2,
  /// 3.
  J2StateAuditor(const DiscretisationSpec& spec, const J2Plasticity& j2, AuditOptions options);
  /// The cluster of each point (F embedded in 3D, its history), analysing the clusters not met
  /// before. Throws InvalidInput naming the point for a history that does not match F or a
  /// negative plastic strain.
  std::vector<int> audit(const std::vector<Mat3>& F, const std::vector<J2State>& history);
  const AuditedState& state(int cluster) const { return states_[cluster]; }
  const J2AuditedPoint& representative(int cluster) const { return points_[cluster]; }
  int clusters() const { return static_cast<int>(states_.size()); }
  long analysed() const { return long(states_.size()); }
  double analysis_seconds() const { return seconds_; }

private:
  StateAnalyser<dim> analyser_;
  J2Plasticity j2_;
  AuditOptions options_;
  using Key = std::array<long, 17>; // F (9), C^p^-1 (6), eps_p, loading
  std::map<Key, int> index_;
  std::vector<J2AuditedPoint> points_;
  std::vector<AuditedState> states_;
  double seconds_ = 0.0;
};

/// One J2 state through an analyser of the run's discretisation (built with a J2Point of j2):
/// the solver branch's verdict, the material's, the softness of both, the elastic-unloading
/// verdict beside them.
template <int dim>
AuditedState audit_j2_state(const StateAnalyser<dim>& analyser, const J2Plasticity& j2,
                            const J2AuditedPoint& p, double zero_tolerance);

} // namespace mfstab
