// The non-affine stabilisation chosen by a criterion: over a grid of alpha (stabilisation.hpp), the
// smallest alpha at which no audited J2 state of a run (the cluster representatives of its audit,
// j2_state_auditor.hpp) has a method-only instability, and the smallest at which none has either a
// method-only instability or a soft mode below min_softness (AuditedState::soft_mode).
//
// Search: the stabilisation adds alpha sigma_1(k) I to the Lagrangian plane-wave symbol,
// D_alpha(k) = D_0(k) + alpha sigma_1(k) I with sigma_1 >= 0 (dispersion.hpp), so every
// eigenvalue mu(k) grows with alpha and both properties, once reached, hold for every larger alpha
// at that state. Each state is therefore analysed from the largest index reached so far upwards,
// and the answer is the largest of the states' first good indices. The states are taken in chunks
// analysed in parallel from the chunk's starting indices (deterministic). Precondition: Lagrangian
// kernel (the only one with the term); else InvalidInput.
//
//   StabilisationChoice c = choose_stabilisation<3>(spec, copper, audit.j2_points, grid, options);
#pragma once

#include "mfstab/j2_state_auditor.hpp"
#include "mfstab/stability_map.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <vector>

namespace mfstab {

struct StabilisationChoice {
  std::vector<double> alphas; // the grid
  /// Index into alphas of the smallest alpha without a method-only instability at any state (no
  /// value: none of the grid), and the smallest without either that or a soft mode.
  std::optional<int> no_method_only, no_soft_mode;
  /// The state that decided each (the last to need a larger alpha), and its verdict one grid step
  /// below (at the decided index - 1) and at the answer.
  std::optional<J2AuditedPoint> decided_method_only, decided_soft_mode;
  std::optional<AuditedState> method_only_below, soft_mode_below;
  long states = 0, analyses = 0;
  double seconds = 0.0;
};

template <int dim>
StabilisationChoice choose_stabilisation(const DiscretisationSpec& spec, const J2Plasticity& j2,
                                         const std::vector<J2AuditedPoint>& states,
                                         const GridRange& alphas, const AuditOptions& options);

/// The choice as stabilisation_criterion.json records it: the grid, both answers (null: none of the
/// grid), the deciding states (F, C^p^-1, eps_p) with their verdicts one grid step below.
nlohmann::json stabilisation_json(const StabilisationChoice& c, double min_softness);

} // namespace mfstab
