// The twin check: the dynamics solver against the dispersion analysis on a periodic patch.
//
// The analysis predicts, for the patch's state and size, the zone verdict and the growth rate of
// the seeded Bloch mode (patch_prediction.hpp); the solver is seeded with that mode and given the
// analysis' largest |omega| as a time-step hint (plain data, PatchSeed), and measures the growth
// of the perturbation. They agree when
//   predicted unstable:  the perturbation grew, >= 3 samples were fitted, and the measured rate
//                        is within 5 % of the predicted Im omega;
//   otherwise:           the perturbation stayed bounded (below 100 x its seed).
// The summary gains "prediction", "measured.relative_error_growth_rate" (predicted unstable) and
// "twin_check" ("agree" | "disagree").
//
// The check rides on the periodic_patch kind (solver_scene_kinds.hpp): checked_solver_kinds()
// are the solver's kinds with the patch seeded and checked so.
//
//   const RunResult r = run_scene(Scene::from_file("periodic_patch.toml"), {},
//                                 checked_solver_kinds());
//   bool ok = r.summary["twin_check"] == "agree";
#pragma once

#include "mfstab/patch_prediction.hpp"
#include "mfstab/solver_scene_kinds.hpp"

#include <nlohmann/json.hpp>

namespace mfstab {

/// The prediction as summary.json records it.
template <int dim>
nlohmann::json to_json(const PatchPrediction<dim>& p);

/// What the solver takes from the prediction.
template <int dim>
PatchSeed patch_seed(const PatchPrediction<dim>& p);

/// Which mode the patch's [perturbation] keys seed.
template <int dim>
PatchSeedChoice seed_choice(const PatchSettings<dim>& s);

/// The verdict on a measured growth; the relative error of the rate when predicted unstable.
TwinVerdict twin_check(bool predicted_unstable, double predicted_growth,
                       const PerturbationGrowth& measured);

/// The twin check of a periodic patch of either dimension: prediction, seed and check.
PatchTwinMakers patch_twin_check();

/// periodic_patch (twin-checked), bar, plate.
SceneKinds checked_solver_kinds();

} // namespace mfstab
