#include "mfstab/twin_check.hpp"

#include "mfstab/plastic_twin.hpp"

#include <cmath>

namespace mfstab {

template <int dim>
nlohmann::json to_json(const PatchPrediction<dim>& p) {
  const StateResult<dim>& zone = p.zone;
  nlohmann::json j = {
      {"zone_verdict", to_string(zone.verdict)},
      {"zone_growth_rate_per_s", zone.growth_rate},
      {"zone_critical_k_rad_m",
       std::vector<double>(zone.k_critical.data(), zone.k_critical.data() + dim)},
      {"zone_max_omega_rad_s", zone.max_omega},
      {"patch_fastest_growth_rate_per_s", p.fastest_patch},
      {"seeded_k_rad_m", std::vector<double>(p.seeded.k.data(), p.seeded.k.data() + dim)},
      {"seeded_omega2_rad2_s2", {p.seeded.mu.real() / p.mass, p.seeded.mu.imag() / p.mass}},
      {"growth_rate_per_s", p.growth_rate},
      {"verdict", p.unstable ? "unstable" : to_string(zone.verdict)}};
  if (zone.verdict == Verdict::degenerate) j["reason"] = zone.reason;
  return j;
}

template <int dim>
PatchSeed patch_seed(const PatchPrediction<dim>& p) {
  PatchSeed s;
  s.k.assign(p.seeded.k.data(), p.seeded.k.data() + dim);
  s.g.assign(p.seeded.g.data(), p.seeded.g.data() + dim);
  s.omega_max = p.zone.max_omega;
  s.growth_rate = p.unstable ? p.growth_rate : 0.0;
  return s;
}

template <int dim>
PatchSeedChoice seed_choice(const PatchSettings<dim>& s) {
  PatchSeedChoice choice;
  choice.noise = s.kind == "noise";
  choice.by_index = s.mode == "index";
  choice.m1 = s.m1, choice.m2 = s.m2;
  return choice;
}

TwinVerdict twin_check(bool predicted_unstable, double predicted_growth,
                       const PerturbationGrowth& measured) {
  TwinVerdict v;
  if (predicted_unstable) {
    const double rel = std::abs(measured.fit_slope - predicted_growth) / predicted_growth;
    v.relative_error_growth_rate = rel;
    v.agree = measured.grew && measured.fit_samples >= 3 && rel <= 0.05;
  } else {
    v.agree = !measured.grew;
  }
  return v;
}

namespace {

// The prediction for the patch's state and size, the seed it gives the run, and the check of
// what the run measured against it.
template <int dim>
PatchTwin predicted_twin(const PatchSettings<dim>& s) {
  if constexpr (dim == 2)
    if (s.plastic) return plastic_patch_twin(s); // in steady plastic flow: plastic_twin.hpp
  const PatchPrediction<dim> p =
      predict_patch<dim>(s.spec, s.material, s.F, s.cells, seed_choice<dim>(s));
  PatchTwin twin;
  twin.seed = patch_seed<dim>(p);
  const nlohmann::json prediction = to_json<dim>(p);
  twin.check = [p, prediction](const PerturbationGrowth& measured) {
    TwinVerdict v = twin_check(p.unstable, p.growth_rate, measured);
    v.prediction = prediction;
    v.predicted_verdict = prediction["verdict"].get<std::string>();
    v.predicted_growth = p.growth_rate;
    return v;
  };
  return twin;
}

} // namespace

PatchTwinMakers patch_twin_check() {
  return {predicted_twin<1>, predicted_twin<2>};
}

SceneKinds checked_solver_kinds() {
  return solver_scene_kinds(patch_twin_check());
}

template nlohmann::json to_json<1>(const PatchPrediction<1>&);
template nlohmann::json to_json<2>(const PatchPrediction<2>&);
template PatchSeed patch_seed<1>(const PatchPrediction<1>&);
template PatchSeed patch_seed<2>(const PatchPrediction<2>&);
template PatchSeedChoice seed_choice<1>(const PatchSettings<1>&);
template PatchSeedChoice seed_choice<2>(const PatchSettings<2>&);

} // namespace mfstab
