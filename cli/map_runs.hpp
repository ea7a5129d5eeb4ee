// The CLI's side of the analysis' map job (map_job.hpp, map_tiles.hpp): a map run with the
// terminal's progress bar, and the readers of a sidecar's records (options.hpp's).
#pragma once

#include "mfstab/map_job.hpp"
#include "mfstab/map_tiles.hpp"

namespace mfstab::cli {

/// run_method_map with a progress bar over the grid's states (on a terminal only).
MapRun run_map_with_progress(const DiscretisationSpec& spec, const Material& material,
                             const StabilityOptions& options, const MapRequest& request);

/// spec_from_json, material_from_json, options_from_json.
SidecarReaders sidecar_readers();

} // namespace mfstab::cli
