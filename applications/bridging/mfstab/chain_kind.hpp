// The molecular chain as a scene kind (scene_kind.hpp): `mfstab run solver/scenes/chain_*.toml`
// integrates one model of example 4.2 (full MD, bridging domain or handshake: chain_scene.hpp)
// from its initial wave, writes time_series.csv and snapshots.csv (write_chain_outputs) and
// returns a ChainSceneResult: the model's size and the energy measurements of its run.
#pragma once

#include "mfstab/chain_scene.hpp"
#include "mfstab/scene_kind.hpp"

namespace mfstab {

/// What a chain run measured (summary.json's "chain" and "result").
struct ChainSceneResult : SceneResult {
  ChainModelKind kind = ChainModelKind::bridging;
  nlohmann::json model; // the model's kind and size (summary.json's "chain")
  ChainRunRecord record;
  void write_summary(nlohmann::json& summary) const override;
  std::string report(const std::string& dir) const override;
};

/// The kind chain (dimension 1).
SceneKind chain_kind();

} // namespace mfstab
