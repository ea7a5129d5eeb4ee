// mfstab merge: the tiles of a map (mfstab map --tile i/n) joined into the untiled map.
#include "command.hpp"
#include "map_runs.hpp"
#include "output.hpp"

#include <iostream>
#include <numeric>

namespace mfstab::cli {

namespace {

class MergeCommand : public Command {
public:
  MergeCommand(CLI::App& app, Invocation inv)
      : Command(app.add_subcommand("merge",
                                   "join the tiles of a map (mfstab map --tile i/n) into one map, "
                                   "identical to the untiled one, and locate its boundary"),
                inv) {
    app_->add_option("tiles", tiles_,
                     "the tiles' CSV files (their .json sidecars must sit beside them)")
        ->required();
    app_->add_option("--output", output_, "CSV of the whole map")->required();
    app_->add_option("--threads", threads_, "worker threads, 0 = all cores")->capture_default_str();
  }

  int run() override {
    JoinedTiles t = join_tiles(tiles_, threads_, sidecar_readers());
    nlohmann::json j = t.first_sidecar;
    j.erase("tile");
    const nlohmann::json p = provenance(invocation_.argc, invocation_.argv);
    j["command_line"] = p["command_line"];
    j["created_utc"] = p["created_utc"];
    j["merged_from"] = tiles_;
    j["grid"]["threads"] = threads_;
    // the map's computing time is the tiles' together (tile 0's alone would understate it)
    j.erase("seconds");
    if (!t.tile_seconds.empty()) {
      j["seconds"] = std::accumulate(t.tile_seconds.begin(), t.tile_seconds.end(), 0.0);
      j["tile_seconds"] = t.tile_seconds;
    }
    finish_joined_map(t.map, t.csv, t.spec, t.material, t.options, j, output_);
    std::cout << "merge: " << t.count << " tiles, " << t.map.states.size() << " states, "
              << t.map.boundary.size() << " boundary segments; wrote " << output_ << ", "
              << boundary_path(output_) << "\n";
    return 0;
  }

private:
  std::vector<std::string> tiles_;
  std::string output_;
  int threads_ = 0;
};

} // namespace

std::unique_ptr<Command> add_merge_command(CLI::App& app, Invocation inv) {
  return std::make_unique<MergeCommand>(app, inv);
}

} // namespace mfstab::cli
