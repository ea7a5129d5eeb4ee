// The molecular chain of the paper's example 4.2 (issue 13) as a study (mfstab bridging), one
// figure or table per call, the parameters read from the chain scenes
// (solver/scenes/chain_full_md.toml, chain_bridging.toml, chain_handshake.toml):
//   figure7    the initial wave;
//   figure8    snapshots, (a) handshake and (b) bridging against the full MD chain;
//   energy     energy by region against time; the paper's numbers beside ours in
//              <dir>/paper_numbers.json;
//   spectrum   reflection coefficient R(k) of single-wavenumber packets;
//   speed      the coupled models against the full MD chain, time and ratio.
// Figures into <dir> (.png, .svg, .gp: bridging_plots.hpp), their data into <dir>/data.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

namespace mfstab {

struct BridgingStudyOptions {
  std::string what;                                     // figure7, figure8, energy, spectrum, speed
  std::string scenes = "solver/scenes";                 // folder of the three chain scenes
  std::string dir = "figures/bridging";                 // figures and data
  nlohmann::json provenance = nlohmann::json::object(); // recorded in the JSON files
  /// Throws InvalidInput naming `what` unless it is one of the five.
  void validate() const;
};

struct BridgingStudy {
  std::string text; // what it measured and wrote
  std::string report() const { return text; }
};

BridgingStudy run_bridging_study(const BridgingStudyOptions& options);

} // namespace mfstab
