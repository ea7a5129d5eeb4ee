// `mfstab point --scheme NAME [--set NAME=VALUE ...] [--dt S] [--viscosity half|always-on]`: one
// state of a production code's rate-form SPH scheme (src/mfstab/ulsph_scheme.hpp), its zone
// verdict, the zone-boundary modes' growth rates and the critical steps of EPEC and leapfrog
// (analysis/mfstab/ulsph_point.hpp). The options are read here, in one place.
#pragma once

#include "command.hpp"

#include "mfstab/stability_map.hpp"
#include "mfstab/types.hpp"

#include <string>
#include <vector>

namespace mfstab::cli {

struct SchemePointOptions {
  std::string scheme;             // empty: mfstab's own discretisation (the point command's)
  std::vector<std::string> sets;  // NAME=VALUE in the scheme's names
  double dt = 0.0;                // s; 0 = none given
  std::string viscosity = "half"; // half | always-on
  std::string output;             // JSON record (optional)
  int k_samples = 16;             // of the zone
  double zero_tolerance = 1e-6;
  bool refine = true; // the compass search from the fastest sample
};

/// --scheme, --set, --viscosity (and --dt, with_dt) on `app`, and the schemes' help in its footer.
void add_scheme_options(CLI::App& app, SchemePointOptions& o, bool with_dt = true);

/// InvalidInput naming the first option of mfstab's own discretisation given with --scheme (the
/// scheme fixes those), a scheme option (--set, --viscosity) given without --scheme, or --dt <= 0
/// (--dt is also the time step of mfstab's own leapfrog).
void check_scheme_options(const CLI::App& app, const SchemePointOptions& o);

/// `mfstab map --scheme`: the scheme's verdict at each state of the request (no exact material
/// domain: the rate form's hypoelastic material has none computed here); writes the map's CSV,
/// boundary and sidecar as mfstab map does. Exit code 0.
int run_scheme_map(const SchemePointOptions& o, const MapRequest& request, const std::string& csv,
                   Invocation invocation);

/// Analyses and prints the state F; writes the JSON record when output is set. Exit code 0.
int run_scheme_point(const SchemePointOptions& o, const Mat<2>& F, Invocation invocation);

} // namespace mfstab::cli
