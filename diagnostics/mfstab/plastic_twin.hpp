// The twin check in plastic flow: a periodic patch held in steady J2 plastic flow (its cell
// stretched at a constant rate, plastic_flow.hpp), seeded with the mode the analysis predicts,
// its measured growth against the growth the analysis predicts with the frozen consistent tangent
// (j2_point.hpp, plastic loading: the history frozen, branch loading on the yield surface).
//
// The state drifts during the run (F by strain_rate x window, the flow stress by H deps_p), so the
// predicted rate gamma(t) drifts with it. The measured figure is the least-squares slope of
// ln A(t) over the fitted window [t_a, t_b], with ln A = int gamma dt: for a rate that drifts
// linearly, gamma(t) = gamma_m + gamma' (t - t_m), that slope is exactly gamma_m = gamma(t_m) at the
// window's mid-time t_m = (t_a + t_b) / 2 (ln A - gamma_m t is then even in t - t_m at uniform
// samples). So the prediction is made at the background state at t_m: F(t_m) and the solver's
// history there (PlasticFlow::history). Integrating the predicted rate over the window gives the
// same to second order in the drift; the state at t = 0 gives the seed (mode, time step, end).
// Without a fitted window (nothing grew), t_m is the run's mid-time.
// The summary's "prediction" gains "linearised_at_s", "plastic_strain_at_mid", the growth rate at
// the start ("growth_rate_at_start_per_s") and the state's position on the yield surface.
#pragma once

#include "mfstab/patch_prediction.hpp"
#include "mfstab/patch_scene.hpp"

namespace mfstab {

/// The prediction for the plastic patch at time t of its flow (plastic loading, frozen history).
PatchPrediction<2> predict_plastic_patch(const PatchSettings<2>& s, double t);

/// Prediction at t = 0 for the seed, the check at the fitted window's mid-time.
PatchTwin plastic_patch_twin(const PatchSettings<2>& s);

} // namespace mfstab
