// The files of a stable-domain map: the CSV table of its states (13 columns, the verdict third) with
// its column schema, the boundary segments, the degenerate states with their reasons, and the map
// as a VTK image for ParaView.
#pragma once

#include "mfstab/stability_map.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace mfstab {

/// CSV of a map: header row (map_csv_header unless `header` is given), then one row per state of
/// its tile (lambda1 fastest).
std::string map_csv(const StabilityMap& map, const std::string& header = "");
/// The header line of map_csv (without the newline): 13 columns, the verdict third.
std::string map_csv_header(const MapRequest& request);
/// The columns of map_csv in order, each {name, unit, meaning}: the sidecar's "columns" schema.
nlohmann::json map_columns(const MapRequest& request);
/// mfstab exact's own names for the same 13 columns (Q(N) of the acoustic tensor, direction N)
/// and their schema.
std::string exact_csv_header(const MapRequest& request);
nlohmann::json exact_columns(const MapRequest& request);
/// The degenerate states of a map's tile, each {axis values, reason}, at most `limit` of them.
nlohmann::json degenerate_states(const StabilityMap& map, std::size_t limit = 1000);

/// The map as a VTK image (.vti) for ParaView: one point per state on the (axis 1, axis 2) grid,
/// point data verdict_code (0 stable, 1 neutral, 2 unstable, 3 degenerate), in_stable_domain
/// (1 or 0), growth_rate (1/s), min_normalised, min_omega2 (rad^2/s^2), k1, k2 (rad/m).
std::string map_vti(const StabilityMap& map);

/// CSV of boundary segments: lambda1_a,lambda2_a,lambda1_b,lambda2_b.
std::string boundary_csv(const StabilityMap& map);

/// "<stem>_boundary.csv" next to "<stem>.csv".
std::string boundary_path(const std::string& csv_path);

} // namespace mfstab
