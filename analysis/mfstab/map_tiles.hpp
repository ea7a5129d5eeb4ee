// Maps read back: the tiles of one map joined (mfstab merge, mfstab-mpi), a whole map with its
// sidecar (mfstab compare, report), each row checked against the grid. The sidecar's records of
// the discretisation, the material and the analysis options are read by the readers a front end
// gives (SidecarReaders), which throw InvalidInput on a bad record.
#pragma once

#include "mfstab/map_job.hpp"

#include <functional>
#include <string>
#include <vector>

namespace mfstab {

/// The readers of a sidecar's "discretisation", "material" and "analysis" records.
struct SidecarReaders {
  std::function<DiscretisationSpec(const nlohmann::json&)> spec;
  std::function<Material(const nlohmann::json&)> material;
  std::function<StabilityOptions(const nlohmann::json&)> options;
};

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
  std::vector<double>
      tile_seconds; // each tile's "seconds" (s), in tile order; empty if one lacks it
  DiscretisationSpec spec;
  Material material;
  StabilityOptions options;
  int count = 0;
};

/// Throws InvalidInput naming the tile and what is wrong with it.
JoinedTiles join_tiles(const std::vector<std::string>& paths, int threads,
                       const SidecarReaders& read);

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
LoadedMap load_map(const std::string& path, const SidecarReaders& read, int threads = 0);

} // namespace mfstab
