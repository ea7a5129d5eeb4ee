// The discretisation advisor: the cheapest discretisation that stays stable over the deformations
// a run will reach.
//
// For a material and a set of plane-strain states (a box of stretches, a list of F, or the
// distinct states a run's audit met), every candidate discretisation (kernel x gradient x
// quadrature x arrangement x weight x support) is scored by
//   coverage     the fraction of the states where the material is stable (or neutral) at which
//                the discretisation is too: method-only instabilities count against it, the
//                material's own do not;
//   e-foldings   the worst growth of a method-only instability per stable time step,
//                Im(omega) x 2/omega_max at that state (what an explicit run would see per step);
//   soft modes   the smallest min_k Re(mu)/(mu0 V0 |k|^2) over the covered states (a spurious
//                mode the discretisation barely resists: 0 for a zero-energy mode, 1 for a
//                stiffness as the continuum's shear wave);
//   cost         seconds per particle-step of the force assembly the solver runs (the same
//                InternalForce), measured on this machine on a 16 x 16 periodic patch and cached per
//                machine.
// The recommended candidate is the cheapest with full coverage and no spurious soft modes (softest
// >= min_softness), else the cheapest with full coverage, else the one with the best coverage
// (the cheaper of equals).
//
// Search: each candidate is first analysed at the range's decisive states (the corners of the
// box or the extremes of the list, and the states of largest stress); one with a method-only
// instability there cannot cover the range and is scored on every fourth state only (its coverage
// is then an estimate, flagged). The others are analysed at every state. The states analysed are
// counted against the full grid (candidates x states).
#pragma once

#include "mfstab/stability.hpp"

#include <functional>
#include <string>
#include <vector>

namespace mfstab {

struct AdviceRequest {
  Material material = PaperHyperelastic{};
  double density = 1000.0; // kg/m^3
  double spacing = 1e-3;   // h (m)
  std::vector<Mat<2>> states;
  /// Indices into `states` analysed first (the decisive states); empty: chosen by advise().
  std::vector<int> decisive;
  std::vector<KernelFrame> kernels{KernelFrame::lagrangian, KernelFrame::eulerian};
  std::vector<GradientKind> gradients{GradientKind::corrected, GradientKind::shepard,
                                      GradientKind::sph};
  std::vector<Integration> integrations{Integration::nodal, Integration::stress_points};
  std::vector<Arrangement> arrangements{Arrangement::centre, Arrangement::triangles};
  std::vector<WeightKind> weights{WeightKind::quartic, WeightKind::cubic, WeightKind::wendland_c2};
  std::vector<double> supports{1.5, 2.0, 2.5, 3.0};
  StabilityOptions stability = coarse_stability();
  bool prune = true;
  /// A covered state whose softest mode is below this (min Re(mu)/s) has spurious (near-)zero-
  /// energy modes: such candidates rank after those without (hourglassing is not stability).
  double min_softness = 1e-3;
  int threads = 0;        // 0: all hardware threads
  std::string cost_cache; // file of measured costs per machine ("" : measure, do not keep)
  std::function<void(double)> progress;
  /// Throws InvalidInput naming the value: no states, an empty candidate set, a non-positive
  /// stretch (det F <= 0), a support outside (1, 10].
  void validate() const;
  static StabilityOptions coarse_stability() {
    StabilityOptions o;
    o.k_samples = 8;
    return o;
  }
};

struct CandidateScore {
  DiscretisationSpec spec;
  std::string label; // "lagrangian/corrected/stress-points/triangles/quartic/2"
  double coverage = 0.0;
  bool coverage_estimated = false; // pruned: scored on a subsample
  long states_analysed = 0;
  long method_only = 0;          // method-only unstable states among those analysed
  double worst_e_foldings = 0.0; // per stable time step, over the method-only instabilities
  double softest = 0.0;          // smallest min Re(mu)/s over the covered states
  double cost_s = 0.0;           // per particle-step of the force assembly
  bool soft = false;             // softest < min_softness: spurious zero-energy modes
  bool full_coverage() const { return coverage >= 1.0 && !coverage_estimated; }
};

struct Advice {
  std::vector<CandidateScore> ranked; // best first
  int recommended = -1;               // index into ranked
  long material_stable_states = 0;
  long states_analysed = 0, brute_force_states = 0;
  double analysis_s = 0.0, cost_s = 0.0;
  long costs_measured = 0, costs_cached = 0;
};

/// Scores every valid candidate (an Eulerian kernel with SPH gradients is not one) and ranks them.
Advice advise(const AdviceRequest& request);

/// Seconds per particle-step of the force assembly of `spec` with `material` (a 16 x 16 periodic
/// patch at F = I, the median of several timed assemblies), as the solver's leapfrog spends it.
double measure_step_cost(const DiscretisationSpec& spec, const Material& material);

} // namespace mfstab
