#include "mfstab/chain_kind.hpp"

namespace mfstab {

void ChainSceneResult::write_summary(nlohmann::json& summary) const {
  summary["chain"] = model;
  summary["result"] = record.summary();
}

std::string ChainSceneResult::report(const std::string& dir) const {
  const ChainRunRecord& r = record;
  return "chain (" + to_string(kind) + "): " + std::to_string(r.steps) + " steps in " +
         fmt(r.seconds) + " s; at t = " + fmt(r.measure_time) + " tau: reflected " +
         fmt(r.reflected) + ", into the continuum " + fmt(r.transmitted) + ", in the overlap " +
         fmt(r.held) + ", absorbed " + fmt(r.absorbed) + " of E0; max |g| " + fmt(r.max_residual) +
         "\nwrote " + dir + "/summary.json\n";
}

namespace {

class ChainScene final : public PreparedScene {
public:
  ChainScene(ChainSettings settings, ChainRunSettings run, std::string output)
      : settings_(std::move(settings)), run_(std::move(run)), output_(std::move(output)) {}
  std::string output_dir() const override { return output_; }
  void describe(nlohmann::json& info) override {
    info["chain"] = model_json(ChainModel(settings_));
  }
  std::unique_ptr<SceneResult> run(const RunTarget& target, const RunOptions&,
                                   nlohmann::json& info) override {
    ChainModel model(settings_);
    auto result = std::make_unique<ChainSceneResult>();
    result->kind = settings_.kind;
    result->model = info["chain"] = model_json(model);
    target.prepare();
    result->record = run_chain(model, run_);
    write_chain_outputs(result->record, target.dir);
    return result;
  }

private:
  ChainSettings settings_;
  ChainRunSettings run_;
  std::string output_;

  nlohmann::json model_json(const ChainModel& model) const {
    return {{"model", to_string(settings_.kind)},
            {"unknowns", model.num_unknowns()},
            {"constraints", model.num_constraints()},
            {"overlap_start_sigma", model.overlap_start()},
            {"molecular_end_sigma", model.molecular_end()},
            {"wave_speed_sigma_per_tau", model.wave_speed()}};
  }
};

} // namespace

SceneKind chain_kind() {
  SceneKind k;
  k.name = "chain";
  k.dimensions = {1};
  k.files = {"snapshots.csv"};
  k.read = [](Scene& s, int, const RunSettings& rs) -> std::unique_ptr<PreparedScene> {
    ChainSettings cs = read_chain_settings(s);
    ChainRunSettings cr = read_chain_run(s);
    return std::make_unique<ChainScene>(std::move(cs), std::move(cr), rs.output);
  };
  return k;
}

} // namespace mfstab
