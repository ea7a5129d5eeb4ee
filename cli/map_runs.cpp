#include "map_runs.hpp"

#include "options.hpp"
#include "progress.hpp"

namespace mfstab::cli {

MapRun run_map_with_progress(const DiscretisationSpec& spec, const Material& material,
                             const StabilityOptions& options, const MapRequest& request) {
  // a terminal bar over the grid's states; the boundary's bisections follow as a count
  const std::pair<int, int> rows = request.tile_rows();
  Progress bar(to_string(spec.kernel.frame) + " map",
               long(rows.second - rows.first) * request.lambda1.n);
  MapProgress progress;
  progress.tick = [&bar] { bar.tick(); };
  progress.grid_done = [&bar] { bar.finish(); };
  return run_method_map(spec, material, options, request, progress);
}

SidecarReaders sidecar_readers() {
  return {spec_from_json, material_from_json, options_from_json};
}

} // namespace mfstab::cli
