#include "mfstab/solver_scene_kinds.hpp"

#include "mfstab/bar_scene.hpp"
#include "mfstab/loop_scene.hpp"
#include "mfstab/plate_scene.hpp"

namespace mfstab {

namespace {

// A patch run's result with its twin check, when one was made.
struct PatchRunResult final : LoopResult {
  std::optional<TwinVerdict> twin;

  void write_summary(nlohmann::json& s) const override {
    LoopResult::write_summary(s);
    if (!twin) return;
    s["prediction"] = twin->prediction;
    s["twin_check"] = twin->agree ? "agree" : "disagree";
    if (twin->relative_error_growth_rate)
      s["measured"]["relative_error_growth_rate"] = *twin->relative_error_growth_rate;
  }

  std::string detail_lines() const override {
    if (!twin || !growth) return measured_report;
    return std::string("twin check: ") + (twin->agree ? "agree" : "disagree") + " (predicted " +
           twin->predicted_verdict + ", growth " + fmt(twin->predicted_growth) + " 1/s; measured " +
           (growth->grew ? "grew" : "bounded") + ", growth " +
           fmt(growth->grew ? growth->fit_slope : 0.0) + " 1/s)\n" + measured_report;
  }
};

template <int dim>
class PatchScene final : public LoopScene<dim> {
public:
  PatchScene(const PatchSettings<dim>& p, const RunSettings& rs, PatchTwinMaker<dim> maker)
      : LoopScene<dim>(
            rs, [this, rs](nlohmann::json& info) { return setup(rs, info); },
            [this] { return build_patch_system<dim>(settings_); }, p.spec, p.material),
        settings_(p), maker_(std::move(maker)) {}

private:
  PatchSettings<dim> settings_;
  PatchTwinMaker<dim> maker_;
  PatchTwin twin_;

  SceneSetup<dim> setup(const RunSettings& rs, nlohmann::json& info) {
    twin_ = maker_ ? maker_(settings_) : PatchTwin{};
    return setup_patch<dim>(settings_, rs, twin_.seed, info);
  }
  std::unique_ptr<LoopResult> new_result() const override {
    return std::make_unique<PatchRunResult>();
  }
  void after_run(LoopResult& r) const override {
    if (r.growth && twin_.check) static_cast<PatchRunResult&>(r).twin = twin_.check(*r.growth);
  }
};

template <int dim>
std::unique_ptr<PreparedScene> plate_scene(const PlateSettings& p, const RunSettings& rs) {
  return std::make_unique<LoopScene<dim>>(
      rs, [p, rs](nlohmann::json& info) { return setup_plate<dim>(p, rs, info); },
      [p] { return std::move(build_plate<dim>(p).system); }, p.spec, p.material);
}

} // namespace

SceneKind periodic_patch_kind(PatchTwinMakers twin) {
  SceneKind k;
  k.name = "periodic_patch";
  k.dimensions = {1, 2};
  k.default_dimension = 2;
  k.preflight = k.modes = true;
  k.read = [twin](Scene& s, int dim, const RunSettings& rs) -> std::unique_ptr<PreparedScene> {
    if (dim == 1) return std::make_unique<PatchScene<1>>(read_patch_settings<1>(s), rs, twin.one);
    return std::make_unique<PatchScene<2>>(read_patch_settings<2>(s), rs, twin.two);
  };
  return k;
}

SceneKind bar_kind() {
  SceneKind k;
  k.name = "bar";
  k.dimensions = {1};
  k.preflight = true;
  k.read = [](Scene& s, int, const RunSettings& rs) -> std::unique_ptr<PreparedScene> {
    const BarSettings b = read_bar_settings(s);
    return std::make_unique<LoopScene<1>>(
        rs, [b, rs](nlohmann::json& info) { return setup_bar(b, rs, info); },
        [b] { return std::move(build_bar(b).system); }, b.spec, b.material);
  };
  return k;
}

SceneKind plate_kind() {
  SceneKind k;
  k.name = "plate";
  k.dimensions = {2, 3};
  k.dimension_note = " (a block)";
  k.preflight = k.modes = true;
  k.read = [](Scene& s, int dim, const RunSettings& rs) {
    const PlateSettings p = read_plate_settings(s, dim);
    return dim == 2 ? plate_scene<2>(p, rs) : plate_scene<3>(p, rs);
  };
  return k;
}

SceneKinds solver_scene_kinds(PatchTwinMakers twin) {
  return SceneKinds({periodic_patch_kind(std::move(twin)), bar_kind(), plate_kind()});
}

} // namespace mfstab
