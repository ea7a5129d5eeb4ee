// A stable-domain map as a job: compute (a tile of) the states, compare with the exact domain,
// write the CSV, boundary and JSON sidecar. Shared by mfstab map, mfstab merge and mfstab-mpi.
#pragma once

#include "output.hpp"

#include "mfstab/stability_map.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace mfstab::cli {

nlohmann::json to_json(const MapRequest& r);
/// The grid of a sidecar (mfstab merge); a sidecar without axes is a (lambda1, lambda2) map.
MapRequest request_from_json(const nlohmann::json& grid);
nlohmann::json verdict_counts(const StabilityMap& m);

/// The state functions of a map: the method (2D, or 3D at lambda3 through in_plane) and the exact
/// material. Safe to call from several threads.
struct MapStates {
  StateFunction method, exact;
};
MapStates map_states(const DiscretisationSpec& spec, const Material& material,
                     const StabilityOptions& options, double lambda3);

struct MapRun {
  StabilityMap map, exact;
  double seconds = 0.0, exact_seconds = 0.0, area = 0.0;
};

/// The states of the request's tile; for a whole map also the exact map and the misclassified area.
MapRun run_method_map(const DiscretisationSpec& spec, const Material& material,
                      const StabilityOptions& options, const MapRequest& request);

/// Writes <csv>, <csv stem>_boundary.csv and <csv>.json; the sidecar gains the CSV's column schema
/// (map_columns, unless it has "columns") and the degenerate states with their reasons. `header`
/// replaces map_csv_header (mfstab exact's own names).
void write_map(const std::string& csv, const StabilityMap& map, nlohmann::json sidecar,
               const std::string& header = "");

/// Reads the verdicts of CSV state rows (no header) into map.states from index `row` on; returns
/// the index after the last. Each row must be a row of map_csv for the grid state at its index:
/// 13 columns, numbers but the verdict, a known verdict, the grid's coordinates. Throws
/// InvalidInput naming `file` and the line (`first_line` is the line of the first row) for a row
/// that is not, or for more rows than states.
std::size_t read_verdicts(const std::string& rows, StabilityMap& map, std::size_t row,
                          const std::string& file = "the tile rows", long first_line = 1);

/// A map joined from tiles (their CSV rows in order, header included, and their verdicts in `map`):
/// locates its boundary, compares with the exact domain, writes the CSV, boundary and sidecar,
/// which is `sidecar` with the counts, the area and the outputs added. Returns the misclassified
/// area.
double finish_joined_map(StabilityMap& map, const std::string& csv, const DiscretisationSpec& spec,
                         const Material& material, const StabilityOptions& options,
                         nlohmann::json sidecar, const std::string& output);

/// "i/n" into request.tile_index and tile_count, then request.validate(). Throws InvalidInput
/// ("--tile = '...': expected i/n") for anything else.
void parse_tile(const std::string& text, MapRequest& request);

/// The tiles of one map (mfstab map --tile i/n), read and checked: every tile of the split once,
/// each with a sidecar (<csv>.json) that agrees with tile 0's discretisation, material, analysis,
/// grid and version. Holds the joined CSV (one header), the verdicts and tile 0's records.
struct JoinedTiles {
  std::string csv;
  StabilityMap map; // request and verdicts of every state; no boundary yet
  nlohmann::json first_sidecar;
  DiscretisationSpec spec;
  Material material;
  StabilityOptions options;
  int count = 0;
};

/// Throws InvalidInput naming the tile and what is wrong with it.
JoinedTiles join_tiles(const std::vector<std::string>& paths, int threads);

/// A whole map written by mfstab map (or merge), read back with its sidecar's records: the
/// verdicts of every state (the other columns are not read; no boundary). Throws InvalidInput
/// naming the file for a missing or bad sidecar, a tile, or a row that is not the grid's.
struct LoadedMap {
  std::string csv;
  nlohmann::json sidecar;
  StabilityMap map;
  DiscretisationSpec spec;
  Material material;
  StabilityOptions options;
};
LoadedMap load_map(const std::string& path, int threads = 0);

} // namespace mfstab::cli
