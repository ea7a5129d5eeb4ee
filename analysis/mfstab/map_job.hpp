// A stable-domain map as a job: compute (a tile of) the states, compare with the exact domain,
// write the CSV, boundary and JSON sidecar. Shared by mfstab map, exact, figure1, lattice-map,
// audit --plot, mfstab-mpi and the Python module's map(); the tiles and maps read back in
// map_tiles.hpp.
#pragma once

#include "mfstab/map_csv.hpp"
#include "mfstab/stability_map.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>

namespace mfstab {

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

/// What a front end is told while a map runs: `tick` after every state of the grid (from several
/// threads at once), `grid_done` once the grid is done (before the exact map).
struct MapProgress {
  std::function<void()> tick, grid_done;
};

/// The states of the request's tile; for a whole map also the exact map and the misclassified area.
MapRun run_method_map(const DiscretisationSpec& spec, const Material& material,
                      const StabilityOptions& options, const MapRequest& request,
                      const MapProgress& progress = {});

/// Writes <csv>, <csv stem>_boundary.csv and <csv>.json; the sidecar gains the CSV's column schema
/// (map_columns, unless it has "columns") and the degenerate states with their reasons. `header`
/// replaces map_csv_header (mfstab exact's own names).
void write_map(const std::string& csv, const StabilityMap& map, nlohmann::json sidecar,
               const std::string& header = "");

} // namespace mfstab
