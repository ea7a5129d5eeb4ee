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
// "twin_check" ("agree" | "disagree"), and summary.json is rewritten with them.
//
//   const RunResult r = run_scene_with_twin_check(Scene::from_file("periodic_patch.toml"), {});
//   bool ok = r.summary["twin_check"] == "agree";
#pragma once

#include "mfstab/patch_prediction.hpp"
#include "mfstab/run.hpp"

#include <nlohmann/json.hpp>

namespace mfstab {

/// Runs the scene like run_scene; a periodic_patch scene is seeded from the dispersion prediction
/// and its finished (or faulted) run is checked against it.
RunResult run_scene_with_twin_check(Scene scene, const RunOptions& options);

/// The prediction as summary.json records it.
template <int dim>
nlohmann::json to_json(const PatchPrediction<dim>& p);

/// What the solver takes from the prediction.
template <int dim>
PatchSeed patch_seed(const PatchPrediction<dim>& p);

/// "agree" or "disagree"; fills measured.relative_error_growth_rate when predicted unstable.
std::string twin_check(bool predicted_unstable, double predicted_growth,
                       const PerturbationGrowth& measured, nlohmann::json& summary);

} // namespace mfstab
