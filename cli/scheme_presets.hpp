// `mfstab point|map --scheme lammps-smd-tlsph|sphinxsys-tl`: the total-Lagrangian presets
// (src/mfstab/tl_scheme.hpp) run as mfstab's own discretisation; called from scheme_point.cpp.
#pragma once

#include "command.hpp"
#include "scheme_point.hpp"

#include "mfstab/stability_map.hpp"
#include "mfstab/tl_scheme.hpp"

#include <string>

namespace mfstab::cli {

/// The verdict of state F, the zone-boundary modes and the material's verdict; the JSON record
/// when o.output is set. Exit code 0 (InvalidInput for a bad --set, before any file).
int run_preset_point(const SchemePointOptions& o, const TotalLagrangianScheme& scheme,
                     const Mat<2>& F, Invocation invocation);

/// The map of the request with the exact material's, written as mfstab map writes it.
int run_preset_map(const SchemePointOptions& o, const TotalLagrangianScheme& scheme,
                   const MapRequest& request, const std::string& csv, Invocation invocation);

/// The presets' help, for the --scheme footer.
std::string preset_footer();

} // namespace mfstab::cli
