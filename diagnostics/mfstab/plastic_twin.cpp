#include "mfstab/plastic_twin.hpp"

#include "mfstab/j2_state_analysis.hpp"
#include "mfstab/twin_check.hpp"

namespace mfstab {

namespace {

// The J2 state of the background at t: F(t) with the history the solver has committed there.
J2PointPair background_state(const PlasticFlow& flow, double t) {
  return j2_point_pair(flow.material, flow.F(t), flow.history(t));
}

} // namespace

PatchPrediction<2> predict_plastic_patch(const PatchSettings<2>& s, double t) {
  const PlasticFlow& flow = s.plastic.value();
  const J2PointPair pair = background_state(flow, t);
  const Mat<2> F = flow.F(t).topLeftCorner<2, 2>();
  require_history_carrying<2>(s.spec, pair.loading, F);
  return predict_patch<2>(s.spec, pair.loading, F, s.cells, seed_choice<2>(s));
}

PatchTwin plastic_patch_twin(const PatchSettings<2>& s) {
  const PatchPrediction<2> start = predict_plastic_patch(s, 0.0);
  PatchTwin twin;
  twin.seed = patch_seed<2>(start);
  twin.check = [s, start](const PerturbationGrowth& measured) {
    const double t_mid = 0.5 * (measured.window_start + measured.window_end);
    const PatchPrediction<2> mid = predict_plastic_patch(s, t_mid);
    const J2PointPair pair = background_state(*s.plastic, t_mid);
    TwinVerdict v = twin_check(mid.unstable, mid.growth_rate, measured);
    v.prediction = to_json<2>(mid);
    v.prediction["linearised_at_s"] = t_mid;
    v.prediction["linearisation"] = "plastic loading, frozen history, at the window's mid-time";
    v.prediction["plastic_strain_at_mid"] = pair.update.state.eps_p;
    v.prediction["yield_position_at_mid"] = pair.position();
    v.prediction["growth_rate_at_start_per_s"] = start.growth_rate;
    v.predicted_verdict = v.prediction["verdict"].get<std::string>();
    v.predicted_growth = mid.growth_rate;
    return v;
  };
  return twin;
}

} // namespace mfstab
